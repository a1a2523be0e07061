// float/naive_fma.cpp — method `naive-fma`: thesis ch. IV §4.4.1 direct test (see naive_algorithm.hpp).
// Contract: decides FC, planar frictionless, four contacts. Scalar: double.
// Compiled with FMA contraction allowed (-ffp-contract=fast -mfma): the same code, a separate measured variant.
#include <CGAL/Mpzf.h>

#include <vector>

#include "float/planar_float_method.hpp"

namespace {
#include "float/naive_algorithm.hpp"
#define FCV_SCALAR double
#define FCV_CORRECTED 0
#include "float/naive_variant.inc"
bool available() { return __builtin_cpu_supports("fma"); }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod naive_fma{run_all, decide, float_wrenches, decide_exactly, available, "this CPU has no FMA instructions"};
}  // namespace fcv::flt
