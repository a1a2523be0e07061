// exact/nsc_filter_exact.cpp — `nsc-filter` evaluated exactly: the same template code as the double filter, run
// first with T = CGAL::Interval_nt (every sign must be certain, else the run is abandoned) and, when an interval sign
// is uncertain, again with T = CORE::Expr (CGAL's header-only CORE: +, −, ×, ÷ and square roots exact, every sign
// decided exactly). A certain interval sign is the exact sign (the interval encloses the exact value of the same
// expression), so both stages take the same branches and the answer is the exact evaluation's: one exact path with a
// filter in front, as CGAL's Filtered_predicate is. It lives beside the float code, as naive's exact evaluation does,
// because it is the float algorithm run without rounding (its soundness violations are then the algorithm's own).
// The algorithm: algo/nsc_filter_algorithm.hpp.
#include <CGAL/CORE_Expr.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "model/filtered.hpp"
#include "model/stage_tally.hpp"
#include "exact/isolated_worker.hpp"
#include "exact/nsc_filter_exact.hpp"
#include "algo/nsc_filter_algorithm.hpp"
#include "exact/nsc_filter_core.hpp"
#include "support/parallel.hpp"

namespace fcv::flt {

namespace nsc {
// The interval stage's scalar: CGAL::Interval_nt (unprotected: the caller holds Protect_FPU_rounding) with an
// identity, so that Sign<T>::identical can do what it does for CORE::Expr (the same node): every value made by an
// operation or a conversion gets a fresh id, copies keep it. cross(a, a) and the shared Axis of contacts with
// bit-identical normals are then exact zeros here too, instead of intervals around 0 that would send the grasp to
// CORE (on the cube, one pair of contacts in six shares a face).
struct Ti {
  CGAL::Interval_nt<false> v;
  std::uint64_t id;
  static std::uint64_t fresh() {
    thread_local std::uint64_t next = 0;
    return ++next;
  }
  Ti() : v(0), id(fresh()) {}
  Ti(int x) : v(x), id(fresh()) {}     // NOLINT: implicit, as for the other scalars
  Ti(double x) : v(x), id(fresh()) {}  // NOLINT
  explicit Ti(CGAL::Interval_nt<false> x) : v(x), id(fresh()) {}
};
inline Ti operator+(const Ti& a, const Ti& b) { return Ti(a.v + b.v); }
inline Ti operator-(const Ti& a, const Ti& b) { return Ti(a.v - b.v); }
inline Ti operator*(const Ti& a, const Ti& b) { return Ti(a.v * b.v); }
inline Ti operator/(const Ti& a, const Ti& b) { return Ti(a.v / b.v); }
inline Ti operator-(const Ti& a) { return Ti(-a.v); }
inline Ti sqrt(const Ti& a) { return Ti(CGAL::sqrt(a.v)); }

struct UncertainSign {};
template <>
struct Sign<Ti> {
  static int of(const Ti& t) {
    const auto& x = t.v;
    if (x.inf() > 0) return 1;
    if (x.sup() < 0) return -1;
    if (x.inf() == 0 && x.sup() == 0) return 0;  // an exact zero stays [0, 0] in interval arithmetic
    throw UncertainSign{};                       // also NaN bounds (overflow of ±∞ − ±∞)
  }
  static bool quick(const Ti& x, int& s) {
    try {
      s = of(x);
    } catch (const UncertainSign&) {
      return false;
    }
    return true;
  }
  static bool identical(const Ti& a, const Ti& b) { return a.id == b.id; }
};
}  // namespace nsc

namespace {
// The four contacts with each normal scaled by a power of two so that its largest component lies in [1, 2), and the
// four positions by one common power of two likewise — each when that scaling is exact for every component (none
// pushed into the subnormal range); otherwise left as they are. Every sign the algorithm computes is invariant under
// a positive scaling of a normal (the cones depend only on its direction; the raw normal enters homogeneously:
// n1 × n2, C4's τ±, |n|²) and under a common positive scaling of the positions (every torque, dot and cross product
// is homogeneous in them; φ, û are ratios), so the exact evaluation's decisions are unchanged (tests/test_nsc_filter.cpp: NormalScalingLeavesExactDecisionsUnchanged). It keeps the exact stages in
// range: CORE::Expr aborts the process ("BigFloat error: possible zero divisor") when it divides by the norm of a
// normal of magnitude 2^35 that is nearly parallel to another (found by fcv fuzz --dim 3), and the interval stage
// would overflow on normals of magnitude 2^600. Scaling cannot help when one normal's own components span the
// exponent range (a subnormal beside 1): CORE then still fails on some grasps, and core_stage below contains that.
ContactSet scaled_four(const ContactSet& cs, const Quad& q) {
  ContactSet f;
  f.dim = 3;
  f.mu = cs.mu;
  f.object = cs.object;
  for (auto i : q) {
    Contact c = cs.contacts[i];
    double m = 0;
    for (double x : c.n) m = std::max(m, std::fabs(x));
    if (m > 0 && std::isfinite(m)) {
      const int k = std::ilogb(m);
      bool exact = true;
      std::array<double, 3> s{};
      for (int d = 0; d < 3; ++d) {
        s[d] = std::ldexp(c.n[d], -k);
        exact = exact && std::ldexp(s[d], k) == c.n[d];
      }
      if (exact) c.n = s;
    }
    f.contacts.push_back(c);
  }
  // the positions by one common power of two (every sign is homogeneous in the positions), when exact for all
  double m = 0;
  for (const auto& c : f.contacts)
    for (double x : c.p) m = std::max(m, std::fabs(x));
  if (m > 0 && std::isfinite(m)) {
    const int k = std::ilogb(m);
    bool exact = true;
    for (const auto& c : f.contacts)
      for (double x : c.p) exact = exact && std::ldexp(std::ldexp(x, -k), k) == x;
    if (exact)
      for (auto& c : f.contacts)
        for (double& x : c.p) x = std::ldexp(x, -k);
  }
  return f;
}
const Quad kFirstFour{0, 1, 2, 3};

// The CORE::Expr stage runs in a child process (exact/isolated_worker.hpp): CORE ends its process on some inputs
// ("BigFloat error: possible zero divisor" on coordinates spanning 2^-1043 … 2^985 with subnormal normal components,
// which scaled_four cannot rescale). A grasp whose child dies is undecided: a pass, counted apart.
struct CoreRequest {
  double c[4][6];
  double mu;
  int variant, fix_521;
};
struct CoreReply {
  int pass, test, ties;
  const char* branch;  // a string literal of the algorithm: the same address in the forked child
};
void core_serve(const unsigned char* in, unsigned char* out) {
  CoreRequest rq;
  std::copy(in, in + sizeof rq, reinterpret_cast<unsigned char*>(&rq));
  ContactSet f;
  f.dim = 3;
  f.mu = rq.mu;
  for (const auto& r : rq.c) {
    Contact c;
    c.p = {r[0], r[1], r[2]};
    c.n = {r[3], r[4], r[5]};
    f.contacts.push_back(c);
  }
  int ties = 0;
  const NscOutcome o = nsc::nsc_filter<CORE::Expr>(f, kFirstFour, rq.variant ? NscVariant::Corrected : NscVariant::Faithful,
                                                   &ties, rq.fix_521 != 0);
  const CoreReply rp{o.pass ? 1 : 0, o.test, ties, o.branch};
  const auto* b = reinterpret_cast<const unsigned char*>(&rp);
  std::copy(b, b + sizeof rp, out);
}
NscOutcome core_stage(const ContactSet& cs, const Quad& q, NscVariant v, int* ties, bool fix_521) {
  thread_local IsolatedWorker worker(core_serve, sizeof(CoreRequest), sizeof(CoreReply));
  CoreRequest rq{};
  for (int k = 0; k < 4; ++k) {
    const Contact& c = cs.contacts[q[static_cast<std::size_t>(k)]];
    for (int d = 0; d < 3; ++d) rq.c[k][d] = c.p[static_cast<std::size_t>(d)], rq.c[k][3 + d] = c.n[static_cast<std::size_t>(d)];
  }
  rq.mu = cs.mu;
  rq.variant = v == NscVariant::Corrected ? 1 : 0;
  rq.fix_521 = fix_521 ? 1 : 0;
  CoreReply rp{};
  if (!worker.call(&rq, &rp)) {
    stage_add(&StageTally::undecided);
    if (ties) *ties = 0;
    return NscOutcome{true, -1, "exact evaluation undecided (CORE::Expr failed)", true};
  }
  if (ties) *ties = rp.ties;
  stage_add(&StageTally::core);
  return NscOutcome{rp.pass != 0, static_cast<std::int8_t>(rp.test), rp.branch};
}
}  // namespace

NscOutcome nsc_filter_exact_core(const ContactSet& cs, const Quad& q, NscVariant v, int* ties, bool fix_521) {
  return core_stage(scaled_four(cs, q), kFirstFour, v, ties, fix_521);
}

NscOutcome nsc_filter_exact_unscaled_core(const ContactSet& cs, const Quad& q, NscVariant v) {
  return core_stage(cs, q, v, nullptr, false);
}

NscOutcome nsc_filter_exact(const ContactSet& cs, const Quad& q, NscVariant v, int* ties, bool fix_521,
                            bool* used_core) {
  const ContactSet four = scaled_four(cs, q);
  if (used_core) *used_core = false;
  return filtered(  // the interval run throws UncertainSign at its first uncertain comparison
      [&]() -> std::optional<NscOutcome> {
        try {
          return nsc::nsc_filter<nsc::Ti>(four, kFirstFour, v, ties, fix_521);
        } catch (const nsc::UncertainSign&) {
          return std::nullopt;
        }
      },
      [&] {
        if (used_core) *used_core = true;
        return core_stage(four, kFirstFour, v, ties, fix_521);  // tallies core, or undecided
      },
      nullptr);
}

NscOutcome nsc_filter_exact(const ContactSet& cs, const Quad& q, NscVariant v) {
  return nsc_filter_exact(cs, q, v, nullptr);
}

NscIdeal nsc_ideal_exact(const ContactSet& cs, const Quad& q) { return nsc::ideal_condition<CORE::Expr>(cs, q); }

Method make_nsc_filter_exact(NscVariant v) {
  const bool faithful = v == NscVariant::Faithful;
  Method m;
  m.info = {faithful ? "nsc-filter-exact" : "nsc-filter-corrected-exact", Tier::Exact, Contract::Necessary,
            Domain::SpatialFrictional,
            faithful ? "seed 000's filter evaluated exactly (intervals, then CORE::Expr: square roots and all)"
                     : "fcv's corrected filter evaluated exactly (intervals, then CORE::Expr)",
            {"spatial-exact", "filter"}};
  m.decide = [v](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    out.assign(qs.size(), Verdict::NotFC);
    parallel_for(qs.size(), [&](std::size_t i) {
      out[i] = nsc_filter_exact(cs, qs[i], v).pass ? Verdict::FC : Verdict::NotFC;
    });
  };
  m.explain = [v](const ContactSet& cs, const Quad& q) { return nsc_outcome_text(nsc_filter_exact(cs, q, v)); };
  return m;
}

}  // namespace fcv::flt
