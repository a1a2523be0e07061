// exact/ponce_theta_span_exactly.cpp — methods `ponce-thetaspan-inscribed-4-exact`,
// `ponce-thetaspan-circumscribed-4-exact` and `ponce-thetaspan-round-exact`: seed 004 §2.6 Def. 6
// (algo/ponce_theta_span.hpp) evaluated exactly. Pyramids: the literal reading on the double edges taken as exact
// (CGAL::Mpzf: the determinants use +, −, × only, so nothing is rounded). Round cones: fcv's band procedure with each
// normal first scaled by a power of two (exact; the property does not change under positive scaling), evaluated
// with CGAL::Interval_nt, and when a sign is uncertain with CORE::Expr (square roots exact) in an isolated child
// process (exact/isolated_worker.hpp; a child that dies gives `failed`). Contract: decides the θ-span property.
#include <CGAL/CORE_Expr.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <cmath>

#include "algo/ponce_theta_span.hpp"
#include "exact/isolated_worker.hpp"
#include "exact/ponce.hpp"

namespace fcv::ex {

namespace {
// Each normal scaled by 2^-e, e the exponent of its largest component (exact; the sign of every comparison of the
// procedure is invariant under positive scaling of a normal).
std::array<std::array<double, 3>, 4> scaled_normals(const ContactSet& cs, const Quad& q) {
  std::array<std::array<double, 3>, 4> n;
  for (int i = 0; i < 4; ++i) {
    const auto& c = cs.contacts[q[i]].n;
    const double mx = std::max({std::fabs(c[0]), std::fabs(c[1]), std::fabs(c[2])});
    int e = 0;
    std::frexp(mx, &e);
    for (int d = 0; d < 3; ++d) n[i][d] = std::ldexp(c[d], -e);
  }
  return n;
}

template <class T>
bool round_in(const std::array<std::array<double, 3>, 4>& nd, double mu) {
  std::array<ponce::V3<T>, 4> n;
  for (int i = 0; i < 4; ++i) n[i] = {T(nd[i][0]), T(nd[i][1]), T(nd[i][2])};
  return ponce::theta_span_round(n, T(mu));
}

struct CoreRequest {
  double n[4][3];
  double mu;
};
struct CoreReply {
  int spans;
};
void core_serve(const unsigned char* in, unsigned char* out) {
  CoreRequest rq;
  std::copy(in, in + sizeof rq, reinterpret_cast<unsigned char*>(&rq));
  std::array<std::array<double, 3>, 4> n;
  for (int i = 0; i < 4; ++i) n[i] = {rq.n[i][0], rq.n[i][1], rq.n[i][2]};
  const CoreReply rp{round_in<CORE::Expr>(n, rq.mu) ? 1 : 0};
  const auto* b = reinterpret_cast<const unsigned char*>(&rp);
  std::copy(b, b + sizeof rp, out);
}
}  // namespace

Verdict ponce_theta_span_pyramid_exactly(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q) {
  using E = CGAL::Mpzf;
  std::array<std::vector<ponce::V3<E>>, 4> e;
  for (int i = 0; i < 4; ++i) {
    const ponce::Pyramid p = ponce::pyramid_of(cs.contacts[q[i]], cs.mu, spec);
    if (!ponce::finite_pyramid(p)) return Verdict::Failed;  // μ near the largest double
    for (const auto& x : p.edges) e[i].push_back({E(x[0]), E(x[1]), E(x[2])});
  }
  return ponce::theta_span_pyramid(e) ? Verdict::FC : Verdict::NotFC;
}

Verdict ponce_theta_span_round_exactly(const ContactSet& cs, const Quad& q) {
  const auto n = scaled_normals(cs, q);
  try {
    CGAL::Protect_FPU_rounding<true> guard;
    return round_in<CGAL::Interval_nt<false>>(n, cs.mu) ? Verdict::FC : Verdict::NotFC;
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  thread_local flt::IsolatedWorker worker(core_serve, sizeof(CoreRequest), sizeof(CoreReply));
  CoreRequest rq{};
  for (int i = 0; i < 4; ++i)
    for (int d = 0; d < 3; ++d) rq.n[i][d] = n[i][d];
  rq.mu = cs.mu;
  CoreReply rp{};
  if (!worker.call(&rq, &rp)) return Verdict::Failed;
  return rp.spans ? Verdict::FC : Verdict::NotFC;
}

namespace {
Method theta_exact(const std::string& reading, const std::string& source,
                   std::function<Verdict(const ContactSet&, const Quad&)> one) {
  Method m;
  m.info = {"ponce-thetaspan-" + reading + "-exact", Tier::Exact, Contract::DecidesFC, Domain::SpatialFrictional,
            source, {"ponce", "theta-span"}};
  m.info.property = "theta-span:" + reading;
  m.decide = batch_of_verdicts(std::move(one));
  m.concurrent = true;
  return m;
}
}  // namespace

Method make_ponce_theta_span_pyramid_exact(const ponce::PyramidSpec& spec) {
  return theta_exact(ponce::pyramid_label(spec), "seed 004 §2.6 Def. 6, literal reading on the " + ponce::pyramid_label(spec) +
                                      " pyramids' double edges, exact (CGAL::Mpzf)",
                     [spec](const ContactSet& cs, const Quad& q) { return ponce_theta_span_pyramid_exactly(spec, cs, q); });
}


Method make_ponce_theta_span_round_exact() {
  Method m = theta_exact("round", "seed 004 §2.6 Def. 6 on round cones, fcv's band procedure, intervals then CORE::Expr",
                         ponce_theta_span_round_exactly);
  m.can_fail = true;
  return m;
}

}  // namespace fcv::ex
