// algo/box_masks_avx512.cpp — the AVX-512 path of fcv::box_masks (see box_masks.hpp): algo/box_masks_kernel.inc
// at 8 lanes, compiled with -mavx512f; intrinsics only, as in box_masks_avx2.cpp.
#include <immintrin.h>

#include "algo/box_masks.hpp"

namespace fcv::detail {

namespace {
typedef double vd __attribute__((vector_size(64)));
typedef __typeof__(vd{} < vd{}) vi;
int lane_bits(vi m) { return _mm512_cmpneq_epi64_mask((__m512i)m, _mm512_setzero_si512()); }
}  // namespace

#define FCV_LANES 8
#define FCV_BOX_MASKS box_masks_avx512
#include "algo/box_masks_kernel.inc"

}  // namespace fcv::detail
