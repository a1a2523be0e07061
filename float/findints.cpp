// float/findints.cpp — method `findints`: thesis ch. IV Algorithm 1 with FINDINTS (§4.2–§4.3), IEEE double,
// -ffp-contract=off. Contract: decides FC (enumerates all FC quadruples). See findints_algorithm.hpp for the
// algorithm and our reading of the chapter.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "float/angle.hpp"
#include "float/findints_simd.hpp"
#include "model/box_masks.hpp"
#include "model/box_search.hpp"
#include "float/planar_float_method.hpp"
#include "model/range_tree_2d.hpp"

namespace {
#include "float/findints_algorithm.hpp"
constexpr bool kCorrected = false;

#include "float/findints_variant.inc"
bool available() { return true; }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod findints{run_all, decide, float_wrenches, nullptr, available, "", enumerate};
}  // namespace fcv::flt
