// float/nsc_filter.hpp — seed 000's necessary condition of four-finger force closure with true quadratic friction
// cones ("nsc-filter": Niparnan, Sudsang & Chongstitvatana, §3.1–§5.2), as the paper gives it (Faithful) and with
// fcv's corrections (Corrected). The algorithm, its readings and its corrections: algo/nsc_filter_algorithm.hpp.
// Contract: necessary — a grasp the filter rejects is not force closure (claimed by the paper; the corrected variant
// makes it true, see the algorithm header). A grasp that passes is undecided.
//
// Three evaluations of the same template code, each in its own translation unit:
//   nsc_filter_double  IEEE double, -ffp-contract=off                                    (float/nsc_filter.cpp)
//   nsc_filter_mpfr    MPFR: boost's at 113 or 256 decimal digits, or exactly 64…256 bits  (float/nsc_filter_mpfr.cpp)
//   nsc_filter_exact   exact: an interval-arithmetic run (CGAL::Interval_nt) whose every sign must be certain, and
//                      when one is not, CORE::Expr (+, −, ×, ÷ and square roots exact, every comparison exact); the
//                      answer is the exact evaluation's either way (exact/nsc_filter_exact.cpp)
// Inputs: a dim-3 ContactSet (normals inward, any length, μ = cs.mu taken as the rational it is) and four distinct
// valid indices q (precondition, not checked).
#pragma once
#include <array>
#include <vector>

#include "algo/nsc_filter.hpp"
#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv::flt {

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
NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits /* 113, 256 (decimal digits); -64 … -256 (bits) */);
NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits, int* ties);

// The descriptors (their exact evaluation, exact/nsc_filter_exact.hpp, is joined in harness/registry.cpp).
Method make_nsc_filter(NscVariant v);     // nsc-filter, nsc-filter-corrected (float/nsc_filter.cpp)
Method make_nsc_filter_mpfr(int bits);    // nsc-filter-mpfr (113), nsc-filter-mpfr256, nsc-filter-p64 … (-64 …)

}  // namespace fcv::flt
