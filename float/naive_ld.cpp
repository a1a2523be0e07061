// float/naive_ld.cpp — method `naive-ld`: thesis ch. IV §4.4.1 direct test (see naive_algorithm.hpp).
// Contract: decides FC, planar frictionless, four contacts. Scalar: long double.
// Compiled with -ffp-contract=off (faithful, reproducible IEEE double/long double).
#include <vector>

#include "float/planar_methods.hpp"

namespace {
#include "algo/naive_algorithm.hpp"
#define FCV_SCALAR long double
#define FCV_CORRECTED 0
#include "float/naive_variant.inc"
}  // namespace

namespace fcv::flt {
Method make_naive_ld() {
  Method m = make_variant("naive-ld", "thesis ch. IV §4.4.1, long double");
  m.info.tags.push_back("long-double");
  return m;
}
}  // namespace fcv::flt
