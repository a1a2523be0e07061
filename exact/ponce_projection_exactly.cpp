// exact/ponce_projection_exactly.cpp — `ponce-projection-gauss-exact`, `-gauss-corrected-exact`, `-contour-exact`,
// `-contour-corrected-exact` and `-contour-perturbed-exact`: seed 004 §3.2's two projection algorithms
// (algo/ponce_projection.hpp, algo/ponce_contour_perturbed.hpp) evaluated over GMP
// rationals on the exact polytope (model/grasp_polytope.hpp from the mesh's doubles and the double pyramid), every
// zero test exact. Every linear program is decided over Q: GLPK in double proposes a basis that is certified exactly,
// CGAL's exact solver otherwise (exact/ponce_lp_filtered.cpp); the final step of the elimination is the same
// predicate decided by Clarkson's method (exact/ponce_irredundant.cpp).
#include "exact/ponce.hpp"
#include "algo/ponce_contour_perturbed.hpp"
#include <chrono>
#include <cstdio>
#include "exact/ponce_lp_exact.hpp"

namespace fcv::ex {

namespace {
CGAL::Gmpz gz(const mpz_class& z) { return CGAL::Gmpz(z.get_mpz_t()); }
mpz_class zg(const CGAL::Gmpz& g) { return mpz_class(g.mpz()); }
template <class Quot>
mpq_class qz(const Quot& v) {
  mpq_class q(zg(v.numerator()), zg(v.denominator()));
  q.canonicalize();  // GMP's operations need canonical operands (CGAL's quotients are not reduced)
  return q;
}
}  // namespace

ponce::LpAnswer<mpq_class> ponce_lp_exact(const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                          const std::vector<mpq_class>& c, bool bland) {
  const int n = static_cast<int>(c.size());
  // integer data (CGAL's solver is fastest with CGAL::Gmpz): the objective scaled to a primitive integer vector too
  CGAL::Quadratic_program<CGAL::Gmpz> lp(CGAL::SMALLER, false, CGAL::Gmpz(0), false, CGAL::Gmpz(0));
  mpz_class Lc = 1;
  for (const auto& x : c) mpz_lcm(Lc.get_mpz_t(), Lc.get_mpz_t(), x.get_den_mpz_t());
  std::vector<mpz_class> cz;
  for (const auto& x : c) cz.push_back(mpz_class(x.get_num() * (Lc / x.get_den())));
  for (int j = 0; j < n; ++j) lp.set_l(j, false), lp.set_c(j, gz(mpz_class(-cz[static_cast<std::size_t>(j)])));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    // each row scaled by a positive rational to a primitive integer vector (the same half-space, far smaller
    // numbers for the solver)
    mpz_class L = 1, G = 0;
    for (const auto& x : rows[r].a) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
    mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), rows[r].b.get_den_mpz_t());
    std::vector<mpz_class> z;
    for (const auto& x : rows[r].a) z.push_back(mpz_class(x.get_num() * (L / x.get_den())));
    z.push_back(mpz_class(rows[r].b.get_num() * (L / rows[r].b.get_den())));
    for (const auto& x : z) mpz_gcd(G.get_mpz_t(), G.get_mpz_t(), x.get_mpz_t());
    if (G == 0) G = 1;
    for (auto& x : z) x /= G;
    for (int j = 0; j < n; ++j)
      if (sgn(z[static_cast<std::size_t>(j)]) != 0) lp.set_a(j, static_cast<int>(r), gz(z[static_cast<std::size_t>(j)]));
    lp.set_b(static_cast<int>(r), gz(mpz_class(-z.back())));
  }
  CGAL::Quadratic_program_options qopt;
  if (bland) qopt.set_pricing_strategy(CGAL::QP_BLAND);  // Bland's rule: the default pricing stalls for minutes on the projections' degenerate programs
  const auto sol = CGAL::solve_linear_program(lp, CGAL::Gmpz(), qopt);
  ponce::LpAnswer<mpq_class> a;
  if (sol.is_infeasible()) return a;
  if (sol.is_unbounded()) {
    a.status = ponce::LpAnswer<mpq_class>::Unbounded;
    return a;
  }
  a.status = ponce::LpAnswer<mpq_class>::Optimal;
  a.value = mpq_class(-qz(sol.objective_value()) / Lc);
  for (auto it = sol.variable_values_begin(); it != sol.variable_values_end(); ++it) a.x.push_back(qz(*it));
  a.x.resize(static_cast<std::size_t>(n));
  return a;
}

ponce::ProjectionResult<mpq_class> ponce_projection_exactly(const ponce::GraspPolytope<mpq_class>& P,
                                                            ponce::ProjectionAlgorithm a) {
  const ponce::LpSolve<mpq_class> lp = [](const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                          const std::vector<mpq_class>& c) { return ponce_lp_filtered(rows, c); };
  if (a == ponce::ProjectionAlgorithm::ContourPerturbed) return ponce::project_contour_perturbed<mpq_class>(P, lp);
  if (a == ponce::ProjectionAlgorithm::Contour || a == ponce::ProjectionAlgorithm::ContourCorrected)
    return ponce::project_contour<mpq_class>(P, lp, a == ponce::ProjectionAlgorithm::ContourCorrected);
  const ponce::FinalStep<mpq_class> final_step = [](const std::vector<ponce::Halfspace<mpq_class>>& cand) {
    return irredundant_exactly(cand);
  };
  return ponce::project_gaussian<mpq_class>(P, a == ponce::ProjectionAlgorithm::GaussCorrected, lp, lp, final_step);
}

}  // namespace fcv::ex
