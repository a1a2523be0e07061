// algo/findints_simd512.cpp — the dual-point kernel of the float FINDINTS for AVX-512 (8 lanes): the same
// source as the AVX2 kernel (algo/findints_kernel.inc). Compiled with -mavx512f and -ffp-contract=off (no FMA);
// the same one-definition rule as algo/findints_simd.cpp holds here.
#include <immintrin.h>

#include "algo/angle.hpp"
#include "algo/findints_simd.hpp"

namespace fcv::flt::simd {

namespace {
typedef double vd __attribute__((vector_size(64)));
typedef __typeof__(vd{} < vd{}) vi;
typedef int vi32 __attribute__((vector_size(32)));
typedef signed char vi8 __attribute__((vector_size(8)));
int lane_bits(vi m) { return _mm512_cmpneq_epi64_mask((__m512i)m, _mm512_setzero_si512()); }
vd gather(const double* base, vi32 row) { return (vd)_mm512_i32gather_pd((__m256i)row, base, 8); }
}  // namespace

#define FCV_LANES 8
#define FCV_KERNEL dual_angles_avx512
#include "algo/findints_kernel.inc"

}  // namespace fcv::flt::simd
