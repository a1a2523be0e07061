// exact/ponce_prop1_exactly.cpp — method `ponce-prop1-inscribed-4-exact`: seed 004 §2.3 Prop. 1 on the pyramids
// (algo/ponce_concurrent.hpp) evaluated exactly: edge wrenches of the double edges over GMP rationals (torques
// exact), max t over Σ λ w = 0, Σ λ = 1, λ ≥ t ≥ 0 by CGAL's exact solver over Q; FC when t* > 0. Contract:
// sufficient for force closure (and, by Prop. 1 and its converse, FC of these edge wrenches when the contacts are
// not collinear: the same answer as `linearized-4`, which tests docs/ponce.md's claim).
#include <stdexcept>

#include "algo/ponce_concurrent.hpp"
#include "exact/ponce.hpp"
#include "exact/ponce_lp_exact.hpp"

namespace fcv::ex {

bool ponce_prop1_exactly(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q) {
  using ponce_lp::gq;
  std::vector<std::array<mpq_class, 6>> w;
  try {
    w = ponce::edge_wrenches<mpq_class>(cs, q, spec);
  } catch (const std::domain_error&) {  // a pyramid with an infinite edge (μ near the largest double): no claim
    return false;
  }
  const int k = static_cast<int>(w.size());
  // variables λ_0..λ_{k−1} ≥ 0, t ≥ 0 (index k); rows 0..5: Σ λ w_d = 0; row 6: Σ λ = 1; rows 7..: λ_j − t ≥ 0
  CGAL::Quadratic_program<CGAL::Gmpq> lp(CGAL::EQUAL, true, CGAL::Gmpq(0), false, CGAL::Gmpq(0));
  for (int j = 0; j < k; ++j) {
    for (int d = 0; d < 6; ++d)
      if (sgn(w[j][d]) != 0) lp.set_a(j, d, gq(w[j][d]));
    lp.set_a(j, 6, CGAL::Gmpq(1));
    lp.set_a(j, 7 + j, CGAL::Gmpq(1));
    lp.set_a(k, 7 + j, CGAL::Gmpq(-1));
    lp.set_r(7 + j, CGAL::LARGER);
    lp.set_b(7 + j, CGAL::Gmpq(0));
  }
  for (int d = 0; d < 6; ++d) lp.set_b(d, CGAL::Gmpq(0));
  lp.set_b(6, CGAL::Gmpq(1));
  lp.set_c(k, CGAL::Gmpq(-1));
  const auto sol = CGAL::solve_linear_program(lp, CGAL::Gmpq());
  if (!sol.is_optimal()) return false;
  return ponce_lp::q_of_quotient(sol.objective_value()) < 0;
}

Method make_ponce_prop1_exact(const ponce::PyramidSpec& spec) {
  const std::string lab = ponce::pyramid_label(spec);
  Method m;
  m.info = {"ponce-prop1-" + lab + "-exact", Tier::Exact, Contract::Sufficient, Domain::SpatialFrictional,
            "seed 004 §2.3 Prop. 1 on the " + lab + " pyramids' edge wrenches, CGAL exact LP over Q",
            {"ponce", "prop1"}};
  m.decide = batch_of_verdicts([spec](const ContactSet& cs, const Quad& q) {
    return ponce_prop1_exactly(spec, cs, q) ? Verdict::FC : Verdict::NotFC;
  });
  m.concurrent = true;
  m.batch = 256;
  return m;
}

}  // namespace fcv::ex
