// float/nsc_filter_exact.cpp — `nsc-filter` evaluated exactly: the same template code as the double filter with
// T = CORE::Expr (CGAL's header-only CORE: +, −, ×, ÷ and square roots exact, every sign decided exactly). It lives
// beside the float code, as naive's exact evaluation does, because it is the float algorithm run without rounding
// (its soundness violations are then the algorithm's own). The algorithm: float/nsc_filter_algorithm.hpp.
#include <CGAL/CORE_Expr.h>

#include "float/nsc_filter.hpp"
#include "float/nsc_filter_algorithm.hpp"
#include "float/nsc_filter_core.hpp"

namespace fcv::flt {

NscOutcome nsc_filter_exact(const ContactSet& cs, const Quad& q, NscVariant v, int* ties, bool fix_521) {
  return nsc::nsc_filter<CORE::Expr>(cs, q, v, ties, fix_521);
}

NscOutcome nsc_filter_exact(const ContactSet& cs, const Quad& q, NscVariant v) {
  return nsc_filter_exact(cs, q, v, nullptr);
}

NscIdeal nsc_ideal_exact(const ContactSet& cs, const Quad& q) { return nsc::ideal_condition<CORE::Expr>(cs, q); }

}  // namespace fcv::flt
