// float/naive.cpp — method `naive`: thesis ch. IV §4.4.1 direct test (see naive_algorithm.hpp).
// Contract: decides FC, planar frictionless, four contacts. Scalar: double.
// Compiled with -ffp-contract=off (faithful, reproducible IEEE double/long double).
#include <CGAL/Mpzf.h>

#include <vector>

#include "float/planar_float_method.hpp"

namespace {
#include "float/naive_algorithm.hpp"
#define FCV_SCALAR double
#define FCV_CORRECTED 0
#include "float/naive_variant.inc"
bool available() { return true; }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod naive{run_all, decide, float_wrenches, decide_exactly, available, ""};
}  // namespace fcv::flt
