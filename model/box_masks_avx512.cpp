// model/box_masks_avx512.cpp — the AVX-512 path of fcv::box_masks (see box_masks.hpp): eight points per
// comparison, whose result is already a bit mask. Compiled with -mavx512f; intrinsics only (see
// box_masks_avx2.cpp).
#include <immintrin.h>

#include "model/box_masks.hpp"

namespace fcv::detail {

template <bool Upper>
void box_masks_avx512(const double* a, const double* b, std::uint32_t m, std::uint64_t base, const double* bound_a,
                      const double* bound_b, std::uint32_t nq, std::uint64_t* out) {
  constexpr int kCmp = Upper ? _CMP_LT_OQ : _CMP_GT_OQ;
  for (std::uint32_t i = 0; i < nq; ++i) {
    const __m512d ba = _mm512_set1_pd(bound_a[i]), bb = _mm512_set1_pd(bound_b[i]);
    std::uint64_t mask = 0;
    for (std::uint32_t x = 0; x < m; x += 8) {
      const __mmask8 in = _mm512_mask_cmp_pd_mask(_mm512_cmp_pd_mask(_mm512_loadu_pd(a + x), ba, kCmp),
                                                  _mm512_loadu_pd(b + x), bb, kCmp);
      mask |= static_cast<std::uint64_t>(in) << x;
    }
    out[i] = mask & base;
  }
}

template void box_masks_avx512<true>(const double*, const double*, std::uint32_t, std::uint64_t, const double*,
                                     const double*, std::uint32_t, std::uint64_t*);
template void box_masks_avx512<false>(const double*, const double*, std::uint32_t, std::uint64_t, const double*,
                                      const double*, std::uint32_t, std::uint64_t*);

}  // namespace fcv::detail
