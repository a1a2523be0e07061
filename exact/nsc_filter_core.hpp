// exact/nsc_filter_core.hpp — Sign<CORE::Expr> for algo/nsc_filter_algorithm.hpp: the exact sign, CORE's
// floating-point filter as the cheap "quick" sign, and node identity as "identical". Include it in every translation
// unit that instantiates the algorithm with CORE::Expr (one definition of the specialisation).
#pragma once
#include <CGAL/CORE_Expr.h>

#include "algo/nsc_filter_algorithm.hpp"

namespace fcv::flt::nsc {
template <>
struct Sign<CORE::Expr> {
  static int of(const CORE::Expr& x) { return x.sign(); }
  static bool quick(const CORE::Expr& x, int& s) {  // CORE's floating-point filter (what Expr::sign tries first)
    const auto& f = x.Rep()->ffVal;
    if (!f.isOK()) return false;
    s = f.sign();
    return true;
  }
  static bool identical(const CORE::Expr& a, const CORE::Expr& b) { return a.Rep() == b.Rep(); }
};
}  // namespace fcv::flt::nsc
