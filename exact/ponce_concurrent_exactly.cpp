// exact/ponce_concurrent_exactly.cpp — methods `ponce-concurrent-closed-exact` and `ponce-concurrent-open-exact`:
// seed 004 Prop. 3 with constraints (2) (algo/ponce_concurrent.hpp) evaluated exactly: the pyramids' double edges
// taken as exact rationals, face normals and right-hand sides over GMP rationals, each of the 16 linear programs
// solved by CGAL's exact solver over Q (closed: feasibility; open: max t with t ≤ 1, strict when t* > 0 exactly).
// A claim of FC comes with a certificate in the format of `complete`'s (docs/formats.md §Certificates): the focus
// point x₀ of the solver's optimal vertex, forces f_i = σ_i (x₀ − p_i) scaled by the positive cofactors ξ_i of the
// four directions, so Σ ξ_i f_i = 0 and every moment about x₀ is 0. scripts/check_certificates.py checks it against
// the round cones; a closed-reading claim may fail there (a force on the boundary, or zero). Contract: sufficient.
#include <sstream>
#include <stdexcept>

#include "algo/ponce_concurrent.hpp"
#include "exact/ponce.hpp"
#include "exact/ponce_lp_exact.hpp"
#include "model/exact_number.hpp"

namespace fcv::ex {

namespace {
using Q = mpq_class;

bool solve_exact(const std::vector<ponce::FocusRow<Q>>& rows, bool open, ponce::V3<Q>* x0) {
  using ponce_lp::gq;
  CGAL::Quadratic_program<CGAL::Gmpq> lp(CGAL::LARGER, false, CGAL::Gmpq(0), false, CGAL::Gmpq(0));
  for (int d = 0; d < (open ? 4 : 3); ++d) lp.set_l(d, false), lp.set_c(d, CGAL::Gmpq(0));  // every variable exists
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int d = 0; d < 3; ++d)
      if (sgn(rows[r].g[d]) != 0) lp.set_a(d, static_cast<int>(r), gq(rows[r].g[d]));
    if (open) lp.set_a(3, static_cast<int>(r), CGAL::Gmpq(-1));
    lp.set_b(static_cast<int>(r), gq(rows[r].r));
  }
  if (open) {
    lp.set_u(3, true, CGAL::Gmpq(1));
    lp.set_c(3, CGAL::Gmpq(-1));
  }
  const auto sol = CGAL::solve_linear_program(lp, CGAL::Gmpq());
  if (sol.is_infeasible()) return false;
  if (open && !(ponce_lp::q_of_quotient(sol.objective_value()) < 0)) return false;
  if (x0) {
    auto it = sol.variable_values_begin();
    for (int d = 0; d < 3; ++d, ++it) (*x0)[d] = ponce_lp::q_of_quotient(*it);
  }
  return true;
}

std::string certificate_of(const ContactSet& cs, const Quad& q, const ponce::V3<Q>& x0, int pattern, bool open) {
  ponce::V3<Q> f[4];
  for (int i = 0; i < 4; ++i) {
    const Q s = (pattern >> i) & 1 ? Q(-1) : Q(1);
    for (int d = 0; d < 3; ++d) f[i][d] = s * (x0[d] - exact_q(cs.contacts[q[i]].p[d]));
  }
  Q xi[4] = {ponce::det3(f[1], f[2], f[3]), -ponce::det3(f[0], f[2], f[3]), ponce::det3(f[0], f[1], f[3]),
             -ponce::det3(f[0], f[1], f[2])};
  if (sgn(xi[0]) < 0)
    for (auto& x : xi) x = -x;
  std::ostringstream o;
  o << "{\"quad\":[" << q[0] << "," << q[1] << "," << q[2] << "," << q[3] << "],\"verdict\":\"fc\",\"stage\":\"ponce-concurrent-"
    << (open ? "open" : "closed") << "/pattern-";
  for (int i = 0; i < 4; ++i) o << ((pattern >> i) & 1 ? '-' : '+');
  o << "\",\"forces\":[";
  for (int i = 0; i < 4; ++i) {
    o << (i ? "," : "") << "[";
    for (int d = 0; d < 3; ++d) o << (d ? "," : "") << "\"" << rational_string(Q(xi[i] * f[i][d])) << "\"";
    o << "]";
  }
  o << "]}";
  return o.str();
}
}  // namespace

ConcurrentExact ponce_concurrent_exactly(const ponce::PyramidSpec& spec, bool open, const ContactSet& cs,
                                         const Quad& q) {
  ponce::V3<Q> x0;
  ponce::ConcurrentOutcome o;
  try {
    o = ponce::concurrent_test<Q>(cs, q, spec, open, solve_exact, &x0);
  } catch (const std::domain_error&) {  // a pyramid with an infinite edge (μ near the largest double): no claim
    return {};
  }
  ConcurrentExact r{o.fc, o.theta_span, o.pattern, ""};
  if (o.fc) r.certificate = certificate_of(cs, q, x0, o.pattern, open);
  return r;
}

Method make_ponce_concurrent_exact(const ponce::PyramidSpec& spec, bool open) {
  const std::string reading = open ? "open" : "closed";
  const bool dflt = spec.m == 4 && !spec.circumscribed && !spec.half_step;
  const std::string lab = ponce::pyramid_label(spec);
  Method m;
  m.info = {"ponce-concurrent-" + reading + (dflt ? "" : "-" + lab) + "-exact", Tier::Exact, Contract::Sufficient,
            Domain::SpatialFrictional,
            "seed 004 Prop. 3 + constraints (2), " + reading + ", " + lab +
                " pyramids (double edges as rationals), CGAL exact LP over Q, with certificates",
            {"ponce", "concurrent"}};
  m.decide = batch_of_verdicts([spec, open](const ContactSet& cs, const Quad& q) {
    return ponce_concurrent_exactly(spec, open, cs, q).fc ? Verdict::FC : Verdict::NotFC;
  });
  m.certify_claims = claims_certifier([spec, open](const ContactSet& cs, const Quad& q, std::string* cert, std::string& stage) {
    ConcurrentExact r = ponce_concurrent_exactly(spec, open, cs, q);
    if (!r.fc) return false;
    stage = "pattern-" + std::to_string(r.pattern);
    if (cert) *cert = std::move(r.certificate);
    return true;
  });
  m.concurrent = true;
  m.batch = 256;
  return m;
}

}  // namespace fcv::ex
