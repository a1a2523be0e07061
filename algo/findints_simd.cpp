// algo/findints_simd.cpp — the AVX2 instance (4 lanes) of the float FINDINTS dual-point kernel
// (algo/findints_kernel.inc; see findints_simd.hpp). Compiled with -mavx2 and -ffp-contract=off (no FMA: a
// product and a sum stay two roundings, as in the scalar code).
//
// One-definition rule: this file must not emit any inline function or template that other translation units also
// emit (the linker could keep this AVX2 copy for a processor without AVX2), so it calls nothing but intrinsics and
// its own functions in an unnamed namespace; fatan2's remaining special cases are handed back to the caller.
#include "algo/findints_simd.hpp"

#include "algo/angle.hpp"

#include <immintrin.h>

namespace fcv::flt::simd {

namespace {
typedef double vd __attribute__((vector_size(32)));
typedef __typeof__(vd{} < vd{}) vi;
typedef int vi32 __attribute__((vector_size(16)));
typedef signed char vi8 __attribute__((vector_size(4)));
int lane_bits(vi m) { return _mm256_movemask_pd((__m256d)m); }
vd gather(const double* base, vi32 row) {  // (the masked form: GCC 12 warns about the plain one's undefined source)
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  return (vd)_mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, (__m128i)row, all, 8);
}
}  // namespace

#define FCV_LANES 4
#define FCV_KERNEL dual_angles_avx2
#include "algo/findints_kernel.inc"

}  // namespace fcv::flt::simd
