// float/nsc_filter.hpp — seed 000's necessary condition of four-finger force closure with true quadratic friction
// cones ("nsc-filter": Niparnan, Sudsang & Chongstitvatana, §3.1–§5.2), as the paper gives it (Faithful) and with
// fcv's corrections (Corrected). The algorithm, its readings and its corrections: float/nsc_filter_algorithm.hpp.
// Contract: necessary — a grasp the filter rejects is not force closure (claimed by the paper; the corrected variant
// makes it true, see the algorithm header). A grasp that passes is undecided.
//
// Three evaluations of the same template code, each in its own translation unit:
//   nsc_filter_double  IEEE double, -ffp-contract=off                                    (float/nsc_filter.cpp)
//   nsc_filter_mpfr    boost::multiprecision MPFR at 113 or 256 bits                      (float/nsc_filter_mpfr.cpp)
//   nsc_filter_exact   exact: an interval-arithmetic run (CGAL::Interval_nt) whose every sign must be certain, and
//                      when one is not, CORE::Expr (+, −, ×, ÷ and square roots exact, every comparison exact); the
//                      answer is the exact evaluation's either way (float/nsc_filter_exact.cpp)
// Inputs: a dim-3 ContactSet (normals inward, any length, μ = cs.mu taken as the rational it is) and four distinct
// valid indices q (precondition, not checked).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::flt {

enum class NscVariant { Faithful, Corrected };

struct NscOutcome {
  bool pass;         // true: all five tests passed (undecided); false: rejected (not FC, if the filter is sound)
  std::int8_t test;  // -1 all five passed; 0 the force test; 1..4 the torque test with the origin at contact q[test-1]
  const char* branch;  // static string: the sub-case that decided (see the algorithm header); for a pass, the
                       // sub-case that passed the last test
  // exact evaluation only: CORE::Expr failed on this grasp (its process ended: float/isolated_worker.hpp), so the
  // exact evaluation has no answer. It is reported as a pass — the filter rejects nothing it has not decided, which
  // keeps a necessary condition sound — and counted apart (model/stage_tally.hpp: stage `undecided`).
  bool undecided = false;
};


NscOutcome nsc_filter_double(const ContactSet& cs, const Quad& q, NscVariant v);

// nsc_filter_double on one contact set: the friction constants and each contact's position and normalised normal
// are computed once (the values nsc_filter_double computes per grasp, bit for bit), then each call runs the five
// tests. Same outcomes (tests/test_nsc_filter.cpp); what the benchmark and the spatial runner call.
class NscFilterDouble {
 public:
  explicit NscFilterDouble(const ContactSet& cs);
  NscOutcome operator()(const Quad& q, NscVariant v) const;

 private:
  std::array<double, 7> friction_;                 // μ, μ², cos θ, sin θ, cos 2θ, sin 2θ, cos 4θ
  std::vector<std::array<double, 9>> contacts_;  // p, n as given, n / ‖n‖
};
NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits /* 113 or 256 */);
NscOutcome nsc_filter_exact(const ContactSet& cs, const Quad& q, NscVariant v);

// For tests and attribution: the same, and the number of comparisons whose exact sign was 0 (ties; "exact-degenerate"
// input when > 0). MPFR and exact may disagree only on such inputs. The count is of the comparisons on the path taken:
// a conjunction of strict signs stops at the first non-positive term known cheaply, and the interval and CORE stages
// of the exact evaluation know different terms first, so the two stages can count differently on a degenerate input.
// fix_521 (tests only): the Faithful variant with only correction C7 (§5.2.1's ordering rule) applied.
// used_core (optional): set to whether the interval stage was uncertain and CORE::Expr decided.
NscOutcome nsc_filter_exact(const ContactSet& cs, const Quad& q, NscVariant v, int* ties, bool fix_521 = false,
                            bool* used_core = nullptr);
// For tests: the CORE::Expr stage alone (no interval filter in front); and CORE::Expr on the normals as given (the
// exact stages scale each normal by a power of two first, which changes no exact sign; see nsc_filter_exact.cpp).
NscOutcome nsc_filter_exact_core(const ContactSet& cs, const Quad& q, NscVariant v, int* ties = nullptr,
                                 bool fix_521 = false);
NscOutcome nsc_filter_exact_unscaled_core(const ContactSet& cs, const Quad& q, NscVariant v);
NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits, int* ties);

// For tests: the ideal necessary condition of §3.1, decided exactly (CORE::Expr) without the paper's machinery:
// force = the four closed quadratic cones positively span R³ (decided in the dual: the four closed caps of half angle
// 90° − θ around the normals have no common point; needs μ > 0); torque[j] = the exact torque sets of the other three
// contacts, origin at contact q[j], positively span R³ (generic test on their generators). A grasp that is FC passes
// all five; the corrected filter must pass every grasp this passes.
struct NscIdeal {
  bool force;
  bool torque[4];
};
NscIdeal nsc_ideal_exact(const ContactSet& cs, const Quad& q);

}  // namespace fcv::flt
