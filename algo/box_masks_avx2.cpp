// algo/box_masks_avx2.cpp — the AVX2 path of fcv::box_masks (see box_masks.hpp): algo/box_masks_kernel.inc at
// 4 lanes, compiled with -mavx2. Intrinsics and this file's own functions only, so no inline function of another
// translation unit is emitted here in an AVX2 copy.
#include <immintrin.h>

#include "algo/box_masks.hpp"

namespace fcv::detail {

namespace {
typedef double vd __attribute__((vector_size(32)));
typedef __typeof__(vd{} < vd{}) vi;
int lane_bits(vi m) { return _mm256_movemask_pd((__m256d)m); }
}  // namespace

#define FCV_LANES 4
#define FCV_BOX_MASKS box_masks_avx2
#include "algo/box_masks_kernel.inc"

}  // namespace fcv::detail
