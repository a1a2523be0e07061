// float/ponce_projection.cpp — `ponce-projection-gauss`, `ponce-projection-gauss-corrected`,
// `ponce-projection-contour`, `ponce-projection-contour-corrected` and `ponce-projection-contour-perturbed` in IEEE
// double: seed 004 §3.2's two projection algorithms (algo/ponce_projection.hpp, algo/ponce_contour_perturbed.hpp) on
// the concurrent-grasp polytope (model/grasp_polytope.hpp, built in double), every linear program solved by the
// paper's routine (algo/dantzig_simplex.hpp, EPS = 1e-6). Contract: the projection of the polytope onto the face
// parameters (its canonical facet set), judged against the exact projection and the cddlib/PPL oracles.
#include "algo/dantzig_simplex.hpp"
#include "algo/ponce_contour_perturbed.hpp"
#include "float/ponce.hpp"

namespace fcv::flt {

namespace {
// maximise c·x over A x + b ≤ 0, x free: x = x⁺ − x⁻ for the routine's x ≥ 0.
ponce::LpAnswer<double> lp_nr(const std::vector<ponce::Halfspace<double>>& rows, const std::vector<double>& c) {
  using namespace ponce;
  const std::size_t n = c.size();
  std::vector<LpRow> lp;
  for (const auto& h : rows) {
    LpRow r{std::vector<double>(2 * n), RowKind::LE, -h.b};
    for (std::size_t j = 0; j < n; ++j) r.a[j] = h.a[j], r.a[n + j] = -h.a[j];
    lp.push_back(r);
  }
  std::vector<double> cc(2 * n);
  for (std::size_t j = 0; j < n; ++j) cc[j] = c[j], cc[n + j] = -c[j];
  const LpResult r = dantzig_simplex(cc, lp);
  LpAnswer<double> a;
  if (r.status == LpStatus::Infeasible) return a;
  if (r.status == LpStatus::Unbounded) {
    a.status = LpAnswer<double>::Unbounded;
    return a;
  }
  a.status = LpAnswer<double>::Optimal;
  a.x.resize(n);
  for (std::size_t j = 0; j < n; ++j) a.x[j] = r.x[j] - r.x[n + j];
  a.value = r.value;
  return a;
}
}  // namespace

ponce::ProjectionResult<double> ponce_projection(const ponce::GraspPolytope<double>& P, ponce::ProjectionAlgorithm a) {
  const ponce::LpSolve<double> lp = lp_nr;
  if (a == ponce::ProjectionAlgorithm::ContourPerturbed) return ponce::project_contour_perturbed<double>(P, lp);
  if (a == ponce::ProjectionAlgorithm::Contour || a == ponce::ProjectionAlgorithm::ContourCorrected)
    return ponce::project_contour<double>(P, lp, a == ponce::ProjectionAlgorithm::ContourCorrected);
  return ponce::project_gaussian<double>(P, a == ponce::ProjectionAlgorithm::GaussCorrected, lp, lp);
}

ponce::LpAnswer<double> ponce_lp(const std::vector<ponce::Halfspace<double>>& rows, const std::vector<double>& c) {
  return lp_nr(rows, c);
}

}  // namespace fcv::flt
