// float/findints.cpp — method `findints`: thesis ch. IV Algorithm 1 with FINDINTS (§4.2–§4.3), IEEE double,
// -ffp-contract=off. Contract: decides FC (enumerates all FC quadruples). See findints_algorithm.hpp for the
// algorithm and our reading of the chapter.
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
constexpr bool kCorrected = false;

#include "float/findints_variant.inc"
}  // namespace

namespace fcv::flt {
Method make_findints() {
  Method m = make_variant("findints", "thesis ch. IV Algorithm 1 + FINDINTS §4.3 (NSC-AL), double");
  m.info.tags.insert(m.info.tags.end(), {"report", "family:findints", "thesis"});
  return m;
}
}  // namespace fcv::flt
