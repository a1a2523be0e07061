// float/findints_simd.cpp — AVX2 kernels of the float FINDINTS (see findints_simd.hpp). Compiled with -mavx2 and
// -ffp-contract=off (no FMA: a product and a sum stay two roundings, as in the scalar code).
//
// One-definition rule: this file must not emit any inline function or template that other translation units also
// emit (the linker could keep this AVX2 copy for a processor without AVX2), so it calls nothing but intrinsics and
// its own functions in an unnamed namespace; fatan2's special cases are handed back to the caller.
#include "float/findints_simd.hpp"

#include "float/angle.hpp"

#include <immintrin.h>

namespace fcv::flt::simd {

namespace {
typedef double vd __attribute__((vector_size(32)));
typedef __typeof__(vd{} < vd{}) vi;
typedef int vi32 __attribute__((vector_size(16)));
typedef signed char vi8 __attribute__((vector_size(4)));
int lane_bits(vi m) { return _mm256_movemask_pd((__m256d)m); }
vd gather(const double* base, vi32 row) { return (vd)_mm256_i32gather_pd(base, (__m128i)row, 8); }
}  // namespace

#define FCV_LANES 4
#define FCV_KERNEL dual_angles_avx2
#include "float/findints_kernel.inc"

}  // namespace fcv::flt::simd
