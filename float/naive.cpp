// float/naive.cpp — method `naive`: thesis ch. IV §4.4.1 direct test (see naive_algorithm.hpp).
// Contract: decides FC, planar frictionless, four contacts. Scalar: double.
// Compiled with -ffp-contract=off (faithful, reproducible IEEE double/long double).
#include <vector>

#include "float/planar_methods.hpp"

namespace {
#include "algo/naive_algorithm.hpp"
#define FCV_SCALAR double
#define FCV_CORRECTED 0
#include "float/naive_variant.inc"
}  // namespace

namespace fcv::flt {
Method make_naive() {
  Method m = make_variant("naive", "thesis ch. IV §4.4.1 (direct test, Prop. 2.9), double");
  m.info.tags.insert(m.info.tags.end(), {"report", "family:naive", "thesis", "wrench-reference"});
  return m;
}
}  // namespace fcv::flt
