// oracle/positive_span_lp.cpp — see positive_span_lp.hpp.
#include "oracle/positive_span_lp.hpp"

#include <CGAL/Gmpq.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include "model/exact_number.hpp"

namespace fcv::orc {

namespace {
CGAL::Gmpq to_gmpq(const mpq_class& q) { return CGAL::Gmpq(q.get_mpq_t()); }
}  // namespace

std::size_t exact_rank(std::vector<std::vector<mpq_class>> m) {
  std::size_t rank = 0;
  if (m.empty()) return 0;
  const std::size_t cols = m[0].size();
  for (std::size_t c = 0; c < cols && rank < m.size(); ++c) {
    std::size_t piv = rank;
    while (piv < m.size() && sgn(m[piv][c]) == 0) ++piv;
    if (piv == m.size()) continue;
    std::swap(m[piv], m[rank]);
    for (std::size_t r = 0; r < m.size(); ++r) {
      if (r == rank || sgn(m[r][c]) == 0) continue;
      const mpq_class f = m[r][c] / m[rank][c];
      for (std::size_t k = c; k < cols; ++k) m[r][k] -= f * m[rank][k];
    }
    ++rank;
  }
  return rank;
}

bool positively_spans(const std::vector<std::vector<mpq_class>>& v, std::size_t d) {
  if (v.size() < d + 1) return false;  // fewer than d+1 vectors never positively span R^d
  if (exact_rank(v) < d) return false;
  // Feasibility: A λ = 0 with A = [v_1 ... v_m] (d × m), λ_i >= 1.
  CGAL::Quadratic_program<CGAL::Gmpq> lp(CGAL::EQUAL, true, CGAL::Gmpq(1), false, CGAL::Gmpq(0));
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t r = 0; r < d; ++r)
      if (sgn(v[i][r]) != 0) lp.set_a(static_cast<int>(i), static_cast<int>(r), to_gmpq(v[i][r]));
  for (std::size_t r = 0; r < d; ++r) lp.set_b(static_cast<int>(r), CGAL::Gmpq(0));
  for (std::size_t i = 0; i < v.size(); ++i) lp.set_c(static_cast<int>(i), CGAL::Gmpq(0));
  const auto sol = CGAL::solve_linear_program(lp, CGAL::Gmpq());
  return !sol.is_infeasible();
}

namespace {
std::vector<mpq_class> planar_wrench_q(const Contact& c) {
  const mpq_class px = exact_q(c.p[0]), py = exact_q(c.p[1]), nx = exact_q(c.n[0]), ny = exact_q(c.n[1]);
  return {nx, ny, mpq_class(px * ny - py * nx)};
}
}  // namespace

bool lp_planar_fc(const ContactSet& cs, const Quad& q) {
  std::vector<std::vector<mpq_class>> v;
  for (auto i : q) v.push_back(planar_wrench_q(cs.contacts[i]));
  return positively_spans(v, 3);
}

void lp_planar_fc_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  std::vector<std::vector<mpq_class>> w;
  for (const auto& c : cs.contacts) w.push_back(planar_wrench_q(c));
  for_each_quad_colex(static_cast<std::uint32_t>(w.size()), out, progress,
                      [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                        return positively_spans({w[i], w[j], w[k], w[l]}, 3);
                      });
}

Method make_lp() {
  return planar_method({"lp", Tier::Oracle, Contract::DecidesFC, Domain::PlanarFrictionless,
                        "exact LP positive span (CGAL QP solver over Gmpq)", {"planar-oracle"}},
                       lp_planar_fc, lp_planar_fc_all);
}
bool lp_normals_span(const ContactSet& cs, const Quad& q) {
  std::vector<std::vector<mpq_class>> v;
  for (auto i : q) v.push_back({exact_q(cs.contacts[i].n[0]), exact_q(cs.contacts[i].n[1]), exact_q(cs.contacts[i].n[2])});
  return positively_spans(v, 3);
}

Method make_lp_normals() {
  Method m;
  m.info = {"lp-normals", Tier::Oracle, Contract::DecidesFC, Domain::SpatialFrictional,
            "exact LP positive span of the four contact normals (CGAL QP solver over Gmpq): seed 004 Lemma 1's "
            "property on a solid",
            {"spatial-oracle", "lemma1"}};
  m.info.property = "positive-span:normals";
  m.decide = batch_of_verdicts(
      [](const ContactSet& cs, const Quad& q) { return lp_normals_span(cs, q) ? Verdict::FC : Verdict::NotFC; });
  return m;
}
}  // namespace fcv::orc
