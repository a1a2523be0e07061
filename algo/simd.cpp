// algo/simd.cpp — which vector paths (algo/box_masks_avx2.cpp, float/findints_simd*.cpp) may run, and the
// size of the range-search leaves (algo/box_masks.hpp). Compiled
// with the default flags: this is the test that guards the AVX2 and AVX-512 code.
#include "algo/box_masks.hpp"

namespace fcv {

namespace {
Simd g_cap = Simd::avx512;
std::uint32_t g_leaf = kBoxLeaf;
}

std::uint32_t box_leaf() { return g_leaf; }
void set_box_leaf(std::uint32_t m) { g_leaf = m < kBoxLeaf ? m : kBoxLeaf; }

Simd simd_level() {
  static const Simd cpu = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2") ? Simd::avx512
                          : __builtin_cpu_supports("avx2")                                   ? Simd::avx2
                                                                                              : Simd::none;
  return cpu < g_cap ? cpu : g_cap;
}

void set_simd_cap(Simd cap) { g_cap = cap; }

}  // namespace fcv
