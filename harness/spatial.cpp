// harness/spatial.cpp — see spatial.hpp.
#include "harness/spatial.hpp"

#include <mpfr.h>

#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "float/linearized_cone.hpp"
#include "float/nsc_filter.hpp"
#include "float/qhull6_8.hpp"
#include "float/qhull_peer.hpp"
#include "harness/socp_peer.hpp"
#include "model/exact_number.hpp"
#include "oracle/complete.hpp"
#include "oracle/positive_span_lp.hpp"

namespace fcv {

namespace {
using Mp256 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<256>,
                                            boost::multiprecision::et_off>;

mpq_class q_of(double x) { return exact_q(x); }
mpq_class q_of(const Mp256& x) {
  mpq_class q;
  mpfr_get_q(q.get_mpq_t(), x.backend().data());
  return q;
}

// The peer: edges and torques in double, the double wrenches taken as exact rationals, decided by the exact LP.
// The reference (high precision): edges at 256 bits, converted to rationals, torques p × e computed exactly — so
// every edge wrench is exactly a force on the line through its contact (only the edge directions carry a 2^-256
// rounding). What persists there is the linearization itself. Status 0 / 1 (not FC / FC), or 2 when a double edge
// is not finite (|n|² overflowing, or underflowing to 0, in the normalisation of a normal of magnitude beyond
// 2^±511): the peer fails ("not FC", counted apart) rather than handing NaN to GMP (mpq_set_d raises SIGFPE).
template <class T>
std::uint8_t linearized_status(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool exact_torque) {
  std::vector<std::vector<mpq_class>> v;
  for (auto i : idx) {
    std::vector<flt::Wrench6<T>> w;
    flt::friction_edge_wrenches<T>(cs.contacts[i], cs.mu, m, w);
    const mpq_class p[3] = {exact_q(cs.contacts[i].p[0]), exact_q(cs.contacts[i].p[1]), exact_q(cs.contacts[i].p[2])};
    for (const auto& x : w) {
      std::vector<mpq_class> r;
      for (const auto& c : x) {
        if constexpr (std::is_same_v<T, double>)
          if (!std::isfinite(c)) return 2;
        r.push_back(q_of(c));
      }
      if (exact_torque) {
        r[3] = p[1] * r[2] - p[2] * r[1];
        r[4] = p[2] * r[0] - p[0] * r[2];
        r[5] = p[0] * r[1] - p[1] * r[0];
      }
      v.push_back(std::move(r));
    }
  }
  return orc::positively_spans(v, 6) ? 1 : 0;
}
template <class T>
bool linearized_at(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool exact_torque) {
  return linearized_status<T>(cs, idx, m, exact_torque) == 1;
}

std::vector<std::uint32_t> as_vec(const Quad& q) { return {q[0], q[1], q[2], q[3]}; }

// Runs f(i) for every index on two threads (the methods here are pure functions of their input).
template <class F>
void parallel_for(std::size_t n, F&& f) {
  if (n < 32) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::thread other([&] {
    for (std::size_t i = 1; i < n; i += 2) f(i);
  });
  for (std::size_t i = 0; i < n; i += 2) f(i);
  other.join();
}

template <int M>
void linearized_batch(const ContactSet& cs, const std::vector<Quad>& qs, std::vector<std::uint8_t>& st) {
  st.assign(qs.size(), 0);
  parallel_for(qs.size(), [&](std::size_t i) { st[i] = linearized_status<double>(cs, as_vec(qs[i]), M, false); });
}
template <int M>
bool linearized_exactly(const ContactSet& cs, const Quad& q) {
  return linearized_at<Mp256>(cs, as_vec(q), M, true);
}

void qhull_batch(const ContactSet& cs, const std::vector<Quad>& qs, std::vector<std::uint8_t>& st) {
  st.assign(qs.size(), 0);
  parallel_for(qs.size(), [&](std::size_t i) { st[i] = flt::qhull6_8_status(cs, as_vec(qs[i])); });
}

void complete_batch(const ContactSet& cs, const std::vector<Quad>& qs, std::vector<std::uint8_t>& st) {
  orc::complete_status_batch(cs, qs, st, nullptr);
}

void socp_batch(const ContactSet& cs, const std::vector<Quad>& qs, std::vector<std::uint8_t>& st) {
  std::vector<std::vector<std::uint32_t>> g;
  for (const auto& q : qs) g.push_back(as_vec(q));
  std::vector<SocpAnswer> a;
  socp_float_status(cs, g, a);
  st.clear();
  for (const auto& x : a) st.push_back(x.status);
}
bool socp_avail() { return socp_available(); }

// Seed 000's filter: the faithful double code, MPFR at 113 / 256 bits, exact (interval filter, then CORE::Expr), and the corrected one.
template <int Kind, flt::NscVariant V>
flt::NscOutcome nsc(const ContactSet& cs, const Quad& q) {
  if constexpr (Kind == 0) return flt::nsc_filter_double(cs, q, V);
  else if constexpr (Kind == 1) return flt::nsc_filter_mpfr(cs, q, V, 113);
  else if constexpr (Kind == 2) return flt::nsc_filter_mpfr(cs, q, V, 256);
  else return flt::nsc_filter_exact(cs, q, V);
}
template <int Kind, flt::NscVariant V>
void nsc_batch(const ContactSet& cs, const std::vector<Quad>& qs, std::vector<std::uint8_t>& st) {
  st.assign(qs.size(), 0);
  if constexpr (Kind == 0) {  // the double filter prepares the contact set once
    const flt::NscFilterDouble filter(cs);
    parallel_for(qs.size(), [&](std::size_t i) { st[i] = filter(qs[i], V).pass ? 1 : 0; });
  } else {
    parallel_for(qs.size(), [&](std::size_t i) { st[i] = nsc<Kind, V>(cs, qs[i]).pass ? 1 : 0; });
  }
}
template <int Kind, flt::NscVariant V>
bool nsc_pass(const ContactSet& cs, const Quad& q) {
  return nsc<Kind, V>(cs, q).pass;
}
template <int Kind, flt::NscVariant V>
std::string nsc_explain(const ContactSet& cs, const Quad& q) {
  const flt::NscOutcome o = nsc<Kind, V>(cs, q);
  if (o.pass) return "passed";
  return (o.test == 0 ? std::string("test 1 (forces)") : "test " + std::to_string(o.test + 1) + " (torques at p" +
                                                            std::to_string(o.test) + ")") +
         " / " + o.branch;
}

Method spatial(std::string name, Tier tier, std::string source,
               void (*batch)(const ContactSet&, const std::vector<Quad>&, std::vector<std::uint8_t>&),
               bool (*exactly)(const ContactSet&, const Quad&), const char* label) {
  Method m{std::move(name), tier, std::move(source), Contract::DecidesFC, "spatial-frictional-4", nullptr, nullptr,
           nullptr, nullptr, ""};
  m.status_batch = batch;
  m.exact_eval = exactly;
  m.algorithmic_label = label;
  return m;
}
}  // namespace

bool linearized_fc(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool high_precision) {
  return high_precision ? linearized_at<Mp256>(cs, idx, m, true) : linearized_at<double>(cs, idx, m, false);
}

void append_spatial_methods(std::vector<Method>& r) {
  r.push_back(spatial("complete", Tier::Oracle,
                      "seed 000 §7.1 (Han et al.), seed 004 Prop. 1: certified quadratic-cone FC (exact checks)",
                      complete_batch, nullptr, "algorithmic"));
  const char* lin = "linearization";
  r.push_back(spatial("linearized-4", Tier::Float,
                      "inscribed 4-edge pyramid (GraspIt!/Dex-Net/OpenRAVE), double edges, exact LP", linearized_batch<4>,
                      linearized_exactly<4>, lin));
  r.push_back(spatial("linearized-8", Tier::Float, "inscribed 8-edge pyramid, double edges, exact LP",
                      linearized_batch<8>, linearized_exactly<8>, lin));
  r.push_back(spatial("linearized-16", Tier::Float, "inscribed 16-edge pyramid, double edges, exact LP",
                      linearized_batch<16>, linearized_exactly<16>, lin));
  r.push_back(spatial("qhull6-8", Tier::Float,
                      "GraspIt! src/gws.cpp: 8-edge wrenches, qhull 'Pp n Qx C-0.0001' in R^6, no offset > 0",
                      qhull_batch, linearized_exactly<8>, lin));
  r.back().hull_flag = true;
  using flt::NscVariant;
  auto filter = [&](std::string name, Tier tier, std::string source,
                    void (*batch)(const ContactSet&, const std::vector<Quad>&, std::vector<std::uint8_t>&),
                    bool (*exactly)(const ContactSet&, const Quad&), std::string (*explain)(const ContactSet&, const Quad&),
                    std::string (*explain_exact)(const ContactSet&, const Quad&)) {
    Method m = spatial(std::move(name), tier, std::move(source), batch, exactly, "algorithmic");
    m.contract = Contract::Necessary;
    m.explain = explain;
    m.explain_exact = explain_exact;
    r.push_back(m);
  };
  constexpr auto F = NscVariant::Faithful;
  constexpr auto C = NscVariant::Corrected;
  filter("nsc-filter", Tier::Float, "seed 000 §3.1–§5.2 (Niparnan et al.): force and torque positive span, double",
         nsc_batch<0, F>, nsc_pass<3, F>, nsc_explain<0, F>, nsc_explain<3, F>);
  filter("nsc-filter-mpfr", Tier::Float, "seed 000's filter at MPFR 113 bits", nsc_batch<1, F>, nsc_pass<3, F>,
         nsc_explain<1, F>, nsc_explain<3, F>);
  filter("nsc-filter-mpfr256", Tier::Float, "seed 000's filter at MPFR 256 bits", nsc_batch<2, F>, nsc_pass<3, F>,
         nsc_explain<2, F>, nsc_explain<3, F>);
  filter("nsc-filter-exact", Tier::Exact, "seed 000's filter evaluated exactly (intervals, then CORE::Expr: square roots and all)",
         nsc_batch<3, F>, nullptr, nsc_explain<3, F>, nullptr);
  filter("nsc-filter-corrected", Tier::Float, "seed 000's filter with fcv's corrections (see float/nsc_filter_algorithm.hpp), double",
         nsc_batch<0, C>, nsc_pass<3, C>, nsc_explain<0, C>, nsc_explain<3, C>);
  filter("nsc-filter-corrected-exact", Tier::Exact, "fcv's corrected filter evaluated exactly (intervals, then CORE::Expr)",
         nsc_batch<3, C>, nullptr, nsc_explain<3, C>, nullptr);
  Method s = spatial("socp-float", Tier::Float,
                     "seed 000 §7.1, Han, Trinkle & Li 2000 as a float SOCP (cvxpy + Clarabel, default tolerances)",
                     socp_batch, nullptr, "algorithmic");
  s.available = socp_avail;
  s.why_unavailable = socp_why_unavailable();
  r.push_back(s);
}

}  // namespace fcv
