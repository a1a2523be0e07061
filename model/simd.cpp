// model/simd.cpp — whether the AVX2 paths (model/box_masks_avx2.cpp, float/findints_simd.cpp) may run. Compiled
// with the default flags: this is the test that guards the AVX2 code.
#include "model/box_masks.hpp"

namespace fcv {

namespace {
bool g_avx2_enabled = true;
}

bool avx2_available() {
  static const bool cpu = __builtin_cpu_supports("avx2");
  return cpu && g_avx2_enabled;
}

void set_avx2_enabled(bool on) { g_avx2_enabled = on; }

}  // namespace fcv
