// model/box_masks_avx2.cpp — the AVX2 path of fcv::box_masks (see box_masks.hpp). Compiled with -mavx2; as in
// float/findints_simd.cpp, it calls nothing but intrinsics, so no inline function of another translation unit is
// emitted here in an AVX2 copy.
#include <immintrin.h>

#include "model/box_masks.hpp"

namespace fcv::detail {

template <bool Upper>
void box_masks_avx2(const double* a, const double* b, std::uint32_t m, std::uint64_t base, const double* bound_a,
               const double* bound_b, std::uint32_t nq, std::uint64_t* out) {
  constexpr int kCmp = Upper ? _CMP_LT_OQ : _CMP_GT_OQ;
  for (std::uint32_t i = 0; i < nq; ++i) {
    const __m256d ba = _mm256_set1_pd(bound_a[i]), bb = _mm256_set1_pd(bound_b[i]);
    std::uint64_t mask = 0;
    for (std::uint32_t x = 0; x < m; x += 4) {
      const __m256d in = _mm256_and_pd(_mm256_cmp_pd(_mm256_loadu_pd(a + x), ba, kCmp),
                                       _mm256_cmp_pd(_mm256_loadu_pd(b + x), bb, kCmp));
      mask |= static_cast<std::uint64_t>(_mm256_movemask_pd(in)) << x;
    }
    out[i] = mask & base;
  }
}

template void box_masks_avx2<true>(const double*, const double*, std::uint32_t, std::uint64_t, const double*,
                              const double*, std::uint32_t, std::uint64_t*);
template void box_masks_avx2<false>(const double*, const double*, std::uint32_t, std::uint64_t, const double*,
                               const double*, std::uint32_t, std::uint64_t*);

}  // namespace fcv::detail
