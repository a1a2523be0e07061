// algo/box_masks.hpp — open-box membership of up to 64 points at once, as one 64-bit mask per query box: the leaf
// of the FINDINTS range searches (thesis ch. IV §4.3.1, §4.3.3). Shared infrastructure with no arithmetic of its
// own, only strict comparisons: the float FINDINTS compares its double angles, findints-exact the integer ranks
// of its exact angular orders (held as doubles, which they are exactly).
//
// For each query i < nq, bit x of out[i] is set iff bit x of `base` is and
//   a[x] < bound_a[i] and b[x] < bound_b[i]   (Upper),   or   a[x] > bound_a[i] and b[x] > bound_b[i]   (!Upper),
// x < m ≤ 64. `base` carries bounds every query shares. a and b must be readable up to index m rounded up to a
// multiple of 8, the padding NaN (a NaN is inside no box). With AVX-512 or AVX2 (algo/box_masks_avx512.cpp,
// box_masks_avx2.cpp, chosen at run time) eight or four points are compared per instruction; the result is the same mask (tests/test_findints.cpp).
#pragma once
#include <cstdint>
#include <type_traits>

namespace fcv {

// The largest range search FINDINTS answers by comparing every point with the box (masks of 64 points); above it,
// fcv::RangeTree2D. Measured on the n = 200 corpus: 64 → 128 made the float findints 5–20 % faster. Measured on
// shards of the n = 1000 and n = 2000 corpus objects (one thread, same run): 128 → 1024 made the float findints
// 1.2–2.6× faster and findints-exact 1.1–1.6× (2048 gains nothing more). The bound O(lg² m + K) per query is
// unchanged: a leaf of at most 1024 points costs a constant number (≤ 128) of 8-lane comparisons.
inline constexpr std::uint32_t kBoxLeaf = 1024;
std::uint32_t box_leaf();            // kBoxLeaf, unless set_box_leaf changed it
void set_box_leaf(std::uint32_t m);  // tests: 0 sends every search to the range tree (at most kBoxLeaf)

// The widest vector instructions fcv's kernels may use: what the processor has, capped by set_simd_cap (tests
// and benchmarks run every path on one machine). Every path gives the same results.
enum class Simd { none, avx2, avx512 };
Simd simd_level();
void set_simd_cap(Simd cap);
inline bool avx2_available() { return simd_level() != Simd::none; }

namespace detail {
template <bool Upper>
void box_masks_avx512(const double* a, const double* b, std::uint32_t m, std::uint64_t base, const double* bound_a,
                      const double* bound_b, std::uint32_t nq, std::uint64_t* out);
template <bool Upper>
void box_masks_avx2(const double* a, const double* b, std::uint32_t m, std::uint64_t base, const double* bound_a,
                    const double* bound_b, std::uint32_t nq, std::uint64_t* out);
}  // namespace detail

template <bool Upper, class T>
void box_masks_scalar(const T* a, const T* b, std::uint32_t m, std::uint64_t base, const T* bound_a,
                      const T* bound_b, std::uint32_t nq, std::uint64_t* out) {
  for (std::uint32_t i = 0; i < nq; ++i) {
    const T ua = bound_a[i], ub = bound_b[i];
    std::uint64_t mask = 0;
    for (std::uint32_t x = 0; x < m; ++x)
      mask |= std::uint64_t{Upper ? (a[x] < ua && b[x] < ub) : (a[x] > ua && b[x] > ub)} << x;
    out[i] = mask & base;
  }
}

template <bool Upper, class T>
void box_masks(const T* a, const T* b, std::uint32_t m, std::uint64_t base, const T* bound_a, const T* bound_b,
               std::uint32_t nq, std::uint64_t* out) {
  if constexpr (std::is_same_v<T, double>) {
    const Simd level = simd_level();
    if (level == Simd::avx512) return detail::box_masks_avx512<Upper>(a, b, m, base, bound_a, bound_b, nq, out);
    if (level == Simd::avx2) return detail::box_masks_avx2<Upper>(a, b, m, base, bound_a, bound_b, nq, out);
  }
  box_masks_scalar<Upper>(a, b, m, base, bound_a, bound_b, nq, out);
}

}  // namespace fcv
