// float/findints_corrected.cpp — method `findints-corrected`: thesis ch. IV Algorithm 1 with FINDINTS (§4.2–§4.3), IEEE double,
// -ffp-contract=off. Contract: decides FC (enumerates all FC quadruples). See findints_algorithm.hpp for the
// algorithm and our reading of the chapter; this variant takes a zero dual point's ray along −(v_x, v_y), the direction the negative fan actually runs (the faithful reading takes +(v_x, v_y)).
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "algo/angle.hpp"
#include "algo/findints_simd.hpp"
#include "algo/box_masks.hpp"
#include "algo/box_search.hpp"
#include "float/planar_methods.hpp"
#include "algo/range_tree_2d.hpp"

namespace {
#include "algo/findints_algorithm.hpp"
constexpr bool kCorrected = true;

#include "float/findints_variant.inc"
}  // namespace

namespace fcv::flt {
Method make_findints_corrected() {
  Method m = make_variant("findints-corrected", "thesis ch. IV FINDINTS, zero dual points along -(v_x, v_y) (fcv's correction), double");
  m.info.tags.insert(m.info.tags.end(), {"report", "family:findints", "corrected"});
  return m;
}
}  // namespace fcv::flt
