// float/naive_corrected.cpp — method `naive-corrected`: thesis ch. IV §4.4.1 direct test (see naive_algorithm.hpp).
// Contract: decides FC, planar frictionless, four contacts. Scalar: double; flat cones rejected (corrected variant).
// Compiled with -ffp-contract=off (faithful, reproducible IEEE double/long double).
#include <vector>

#include "float/planar_methods.hpp"

namespace {
#include "algo/naive_algorithm.hpp"
#define FCV_SCALAR double
#define FCV_CORRECTED 1
#include "float/naive_variant.inc"
}  // namespace

namespace fcv::flt {
Method make_naive_corrected() {
  Method m = make_variant("naive-corrected", "thesis ch. IV §4.4.1, flat cones rejected (fcv's correction)");
  m.info.tags.insert(m.info.tags.end(), {"report", "family:naive", "corrected"});
  return m;
}
}  // namespace fcv::flt
