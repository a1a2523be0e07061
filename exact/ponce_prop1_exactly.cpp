// exact/ponce_prop1_exactly.cpp — method `ponce-prop1-inscribed-4-exact`: seed 004 §2.3 Prop. 1 on the pyramids
// (algo/ponce_concurrent.hpp) evaluated exactly: edge wrenches of the double edges over GMP rationals (torques
// exact), max t over Σ λ w = 0, Σ λ = 1, λ ≥ t ≥ 0 by CGAL's exact solver over Q; FC when t* > 0. Contract:
// sufficient for force closure (and, by Prop. 1 and its converse, FC of these edge wrenches when the contacts are
// not collinear: the same answer as `linearized-4`, which tests docs/ponce.md's claim). Every claim of FC comes with
// a certificate in `complete`'s format (the forces of the optimal edge combination).
#include <sstream>
#include <stdexcept>

#include "algo/ponce_concurrent.hpp"
#include "exact/ponce.hpp"
#include "exact/ponce_lp_exact.hpp"
#include "model/exact_number.hpp"

namespace fcv::ex {

namespace {
// The certificate of a claim (docs/formats.md §Certificates, complete's format): contact i's force is the optimal
// combination Σ λ_j e_j of its pyramid's edges. Σ λ w = 0 makes the forces balance and their moments vanish
// exactly; every λ_j ≥ t* > 0 puts each force strictly inside the pyramid, so inside the round cone when the
// double edges lie on or in it (scripts/check_certificates.py decides that over Q).
template <class Solution>
std::string prop1_certificate(const ponce::PyramidSpec& spec, const Quad& q, const std::vector<std::array<mpq_class, 6>>& w,
                              const Solution& sol) {
  const std::size_t per = w.size() / 4;
  std::vector<mpq_class> lambda;
  for (auto it = sol.variable_values_begin(); lambda.size() < w.size(); ++it) lambda.push_back(ponce_lp::q_of_quotient(*it));
  std::ostringstream o;
  o << "{\"quad\":[" << q[0] << "," << q[1] << "," << q[2] << "," << q[3] << "],\"verdict\":\"fc\",\"stage\":\"ponce-prop1-"
    << ponce::pyramid_label(spec) << "\",\"forces\":[";
  for (std::size_t i = 0; i < 4; ++i) {
    o << (i ? "," : "") << "[";
    for (int d = 0; d < 3; ++d) {
      mpq_class f = 0;
      for (std::size_t j = i * per; j < (i + 1) * per; ++j) f += lambda[j] * w[j][static_cast<std::size_t>(d)];
      o << (d ? "," : "") << "\"" << rational_string(f) << "\"";
    }
    o << "]";
  }
  o << "]}";
  return o.str();
}
}  // namespace

bool ponce_prop1_exactly(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q, std::string* certificate) {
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
  if (!(ponce_lp::q_of_quotient(sol.objective_value()) < 0)) return false;
  if (certificate) *certificate = prop1_certificate(spec, q, w, sol);
  return true;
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
  m.certify_claims = claims_certifier([spec](const ContactSet& cs, const Quad& q, std::string* cert, std::string& stage) {
    if (!ponce_prop1_exactly(spec, cs, q, cert)) return false;
    stage = "ponce-prop1";
    return true;
  });
  m.concurrent = true;
  m.batch = 256;
  return m;
}

}  // namespace fcv::ex
