// exact/nsc_filter_exact.hpp — seed 000's filter (algo/nsc_filter_algorithm.hpp) evaluated exactly: an
// interval-arithmetic run (CGAL::Interval_nt) whose every sign must be certain, and when one is not, CORE::Expr (+, −,
// ×, ÷ and square roots exact, every comparison exact) in an isolated child process (exact/isolated_worker.hpp); the
// answer is the exact evaluation's either way. Contract: as the filter's (necessary), decided exactly.
#pragma once
#include "algo/nsc_filter.hpp"
#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv::flt {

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

// For tests: the ideal necessary condition of §3.1 (algo/nsc_filter.hpp), decided exactly (CORE::Expr).
NscIdeal nsc_ideal_exact(const ContactSet& cs, const Quad& q);

// nsc-filter-exact, nsc-filter-corrected-exact: the exact evaluation as a method of its own.
Method make_nsc_filter_exact(NscVariant v);

}  // namespace fcv::flt
