// float/naive_fma.cpp — method `naive-fma`: thesis ch. IV §4.4.1 direct test (see naive_algorithm.hpp).
// Contract: decides FC, planar frictionless, four contacts. Scalar: double.
// Compiled with FMA contraction allowed (-ffp-contract=fast -mfma): the same code, a separate measured variant.
#include <vector>

#include "float/planar_methods.hpp"

namespace {
#include "algo/naive_algorithm.hpp"
#define FCV_SCALAR double
#define FCV_CORRECTED 0
#include "float/naive_variant.inc"
}  // namespace

namespace fcv::flt {
Method make_naive_fma() {
  Method m = make_variant("naive-fma", "thesis ch. IV §4.4.1, double, FMA contraction");
  m.info.tags.insert(m.info.tags.end(), {"report", "family:naive", "fma"});
  m.available = [] { return __builtin_cpu_supports("fma") != 0; };
  m.why_unavailable = "this CPU has no FMA instructions";
  return m;
}
}  // namespace fcv::flt
