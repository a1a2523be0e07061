// float/findints_simd.cpp — AVX2 kernels of the float FINDINTS (see findints_simd.hpp). Compiled with -mavx2 and
// -ffp-contract=off (no FMA: a product and a sum stay two roundings, as in the scalar code).
//
// One-definition rule: this file must not emit any inline function or template that other translation units also
// emit (the linker could keep this AVX2 copy for a processor without AVX2), so it calls nothing but intrinsics and
// its own functions in an unnamed namespace; fatan2's special cases are handed back to the caller.
#include "float/findints_simd.hpp"

#include <immintrin.h>

#include "float/angle.hpp"

namespace fcv::flt::simd {

namespace {

// fatan2 of four lanes, operation for operation as float/angle.hpp's fatan2 (and fatan2_pair). `ok` gets the
// lanes whose arguments are all finite and non-zero; the others are the caller's.
inline __m256d atan2_4(__m256d y, __m256d x, int& ok) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d ay = _mm256_andnot_pd(sign, y), ax = _mm256_andnot_pd(sign, x);
  const __m256d zero = _mm256_setzero_pd(), inf = _mm256_set1_pd(HUGE_VAL);
  const __m256d okv = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(ay, zero, _CMP_GT_OQ), _mm256_cmp_pd(ax, zero, _CMP_GT_OQ)),
                                    _mm256_and_pd(_mm256_cmp_pd(ay, inf, _CMP_LT_OQ), _mm256_cmp_pd(ax, inf, _CMP_LT_OQ)));
  ok = _mm256_movemask_pd(okv);
  const __m256d swap = _mm256_cmp_pd(ay, ax, _CMP_GT_OQ), neg = _mm256_cmp_pd(x, zero, _CMP_LT_OQ);
  const __m256d t = _mm256_div_pd(_mm256_min_pd(ay, ax), _mm256_max_pd(ay, ax));
  const __m128i k = _mm256_cvttpd_epi32(_mm256_mul_pd(t, _mm256_set1_pd(32.0)));
  const __m256d kd = _mm256_cvtepi32_pd(k);
  const __m256d c = _mm256_mul_pd(kd, _mm256_set1_pd(1.0 / 32.0));
  const __m256d u = _mm256_div_pd(_mm256_sub_pd(t, c), _mm256_add_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(t, c)));
  const __m256d u2 = _mm256_mul_pd(u, u);
  __m256d h = _mm256_add_pd(_mm256_set1_pd(1.0 / 9.0), _mm256_mul_pd(u2, _mm256_set1_pd(-1.0 / 11.0)));
  h = _mm256_add_pd(_mm256_set1_pd(-1.0 / 7.0), _mm256_mul_pd(u2, h));
  h = _mm256_add_pd(_mm256_set1_pd(1.0 / 5.0), _mm256_mul_pd(u2, h));
  h = _mm256_add_pd(_mm256_set1_pd(-1.0 / 3.0), _mm256_mul_pd(u2, h));
  const __m256d p = _mm256_add_pd(u, _mm256_mul_pd(_mm256_mul_pd(u, u2), h));
  // octant 2·(x < 0) + (|y| > |x|) as a table row; the series' sign is − in octants 1 and 2 (a sign flip is exact,
  // as the scalar code's multiplication by ±1 is)
  const __m256d oct = _mm256_add_pd(_mm256_and_pd(neg, _mm256_set1_pd(2.0)), _mm256_and_pd(swap, _mm256_set1_pd(1.0)));
  const __m128i row = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(oct, _mm256_set1_pd(33.0)), kd));
  const __m256d sp = _mm256_xor_pd(p, _mm256_and_pd(_mm256_xor_pd(neg, swap), sign));
  const auto& tab = angle_detail::kOctants;
  // the table is read only in the lanes that are ok (elsewhere t may be NaN and the row meaningless)
  const __m256d hi = _mm256_mask_i32gather_pd(zero, &tab.hi[0][0], row, okv, 8);
  const __m256d lo = _mm256_mask_i32gather_pd(zero, &tab.lo[0][0], row, okv, 8);
  const __m256d r = _mm256_add_pd(hi, _mm256_add_pd(lo, sp));
  return _mm256_or_pd(_mm256_andnot_pd(sign, r), _mm256_and_pd(sign, y));  // copysign(r, y)
}

inline __m256d dot3(const double* t, __m256d x, __m256d y, __m256d z) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(t[0]), x), _mm256_mul_pd(_mm256_set1_pd(t[1]), y)),
                       _mm256_mul_pd(_mm256_set1_pd(t[2]), z));
}

}  // namespace

std::uint32_t dual_angles(const Frame& f, const double* wx, const double* wy, const double* wz, std::uint32_t begin,
                          std::uint32_t end, double* alpha, double* beta, std::int8_t* code, std::uint32_t* redo) {
  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  const __m256d ax = _mm256_set1_pd(f.ax), ay = _mm256_set1_pd(f.ay), bx = _mm256_set1_pd(f.bx),
                by = _mm256_set1_pd(f.by);
  std::uint32_t nredo = 0;
  for (std::uint32_t q = begin; q < end; q += 4) {
    const __m256d x = _mm256_loadu_pd(wx + q), y = _mm256_loadu_pd(wy + q), z = _mm256_loadu_pd(wz + q);
    const __m256d vx = dot3(f.tx, x, y, z), vy = dot3(f.ty, x, y, z), vz = dot3(f.tz, x, y, z);
    const __m256d dual = _mm256_cmp_pd(vz, zero, _CMP_NEQ_OQ);  // v_z > 0 || v_z < 0
    const __m256d zx = f.corrected ? _mm256_xor_pd(vx, sign) : vx, zy = f.corrected ? _mm256_xor_pd(vy, sign) : vy;
    const __m256d dx = _mm256_blendv_pd(zx, _mm256_div_pd(vx, vz), dual);
    const __m256d dy = _mm256_blendv_pd(zy, _mm256_div_pd(vy, vz), dual);
    const __m256d oax = _mm256_and_pd(dual, ax), oay = _mm256_and_pd(dual, ay), obx = _mm256_and_pd(dual, bx),
                  oby = _mm256_and_pd(dual, by);
    int ok_a, ok_b;
    const __m256d al = atan2_4(_mm256_andnot_pd(sign, _mm256_sub_pd(dx, oax)),
                               _mm256_xor_pd(_mm256_sub_pd(dy, oay), sign), ok_a);
    const __m256d be = atan2_4(_mm256_andnot_pd(sign, _mm256_sub_pd(dx, obx)), _mm256_sub_pd(dy, oby), ok_b);
    _mm256_storeu_pd(alpha + q, al);
    _mm256_storeu_pd(beta + q, be);
    const int left = _mm256_movemask_pd(_mm256_cmp_pd(dx, zero, _CMP_LT_OQ));
    const int right = _mm256_movemask_pd(_mm256_cmp_pd(dx, zero, _CMP_GT_OQ));
    const int pos = _mm256_movemask_pd(_mm256_cmp_pd(vz, zero, _CMP_GT_OQ));
    const int negz = _mm256_movemask_pd(_mm256_cmp_pd(vz, zero, _CMP_LT_OQ));
    const int nan = _mm256_movemask_pd(_mm256_cmp_pd(vz, vz, _CMP_UNORD_Q));
    const int ok = ok_a & ok_b;
    for (int lane = 0; lane < 4 && q + static_cast<std::uint32_t>(lane) < end; ++lane) {
      const int bit = 1 << lane;
      const bool off = (nan & bit) || !((left | right) & bit);  // NaN, or on the f'_y axis
      const int base = (negz & bit) ? 0 : (pos & bit) ? 2 : 4;
      code[q + lane] = static_cast<std::int8_t>(off ? -1 : base + ((right & bit) ? 1 : 0));
      if (!(ok & bit)) redo[nredo++] = q + static_cast<std::uint32_t>(lane);
    }
  }
  return nredo;
}

}  // namespace fcv::flt::simd
