// model/simd.cpp — which vector paths (model/box_masks_avx2.cpp, float/findints_simd*.cpp) may run. Compiled
// with the default flags: this is the test that guards the AVX2 and AVX-512 code.
#include "model/box_masks.hpp"

namespace fcv {

namespace {
Simd g_cap = Simd::avx512;
}

Simd simd_level() {
  static const Simd cpu = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2") ? Simd::avx512
                          : __builtin_cpu_supports("avx2")                                   ? Simd::avx2
                                                                                              : Simd::none;
  return cpu < g_cap ? cpu : g_cap;
}

void set_simd_cap(Simd cap) { g_cap = cap; }

}  // namespace fcv
