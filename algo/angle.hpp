// algo/angle.hpp — fcv's own double atan2, used where a float method turns a vector into an angle (the α/β
// angles of FINDINTS, thesis ch. IV §4.3). Not a method; no contract of its own.
//
// Why not std::atan2: glibc picks its atan2 at run time by CPU (an FMA and a non-FMA code path), so the faithful
// float methods' answers could depend on the machine; this one is plain IEEE double arithmetic, compiled with
// -ffp-contract=off like the rest of float/, and gives the same bits everywhere. It is also three times cheaper.
//
// Method (a table-driven reduction, then a short series):
//   t = min(|y|,|x|) / max(|y|,|x|) ∈ [0, 1]; k = ⌊32 t⌋, c = k/32;
//   atan t = atan c + atan u,  u = (t − c)/(1 + t c) ∈ [0, 1/32)  (t − c is exact: Sterbenz);
//   atan u = u − u³/3 + u⁵/5 − u⁷/7 + u⁹/9 − u¹¹/11 (truncation < 2e-21); u ≥ 0, so nothing cancels;
//   the octant (swap of |y|,|x|, sign of x) selects the constant S = atan c, π/2 − atan c, π − atan c or
//   π/2 + atan c, held as a double pair hi + lo, and the sign of the series: result = S_hi + (S_lo ± atan u),
//   then the sign of y.
// y = ±0 with finite x ≠ 0 gives ±0 or ±π (rounded) directly; the other zeros, infinities and NaN are passed to
// std::atan2 (their results are exact there: 0, ±π/2, ±π, ±π/4, ±3π/4, NaN).
// Accuracy: tests/test_findints.cpp compares it with MPFR's correctly rounded atan2 on 10⁶ arguments and asserts
// at most 2 ulp (the measured maximum is printed there); the table entries are checked to be correctly rounded.
#pragma once
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fcv::flt {

namespace angle_detail {
// The four octant constants for c = k/32, k = 0 … 32: [0] atan c, [1] π/2 − atan c, [2] π − atan c,
// [3] π/2 + atan c, each as hi (rounded to nearest) and lo (the rest, rounded to nearest); algo/angle.cpp,
// written by scripts/gen_angle_table.py (mpmath, 200 bits).
struct OctantTable {
  double hi[4][33], lo[4][33];
};
extern const OctantTable kOctants;
inline constexpr double kPi = 3.141592653589793;  // π rounded to nearest, 0x1.921fb54442d18p+1
}  // namespace angle_detail

inline double fatan2(double y, double x) {
  const double ay = std::fabs(y), ax = std::fabs(x);
  if (!(ay > 0 && ax > 0 && ay < HUGE_VAL && ax < HUGE_VAL)) {
    // y = ±0 with a finite non-zero x (FINDINTS meets it often: a dual point straight above or below A): ±0 or
    // ±π exactly as C's atan2 (Annex F) gives it, here so that the four-lane kernel can give it too
    if (ay == 0 && ax > 0 && ax < HUGE_VAL) return std::copysign(x < 0 ? angle_detail::kPi : 0.0, y);
    return std::atan2(y, x);
  }
  // branch-free from here on: the octant is an index, not a jump (the signs of x and y are data, not patterns)
  const int swap = ay > ax;
  const double t = (ay < ax ? ay : ax) / (ax < ay ? ay : ax);  // minsd / maxsd
  const int k = static_cast<int>(t * 32.0);
  const double c = k * (1.0 / 32.0);
  const double u = (t - c) / (1.0 + t * c);
  const double u2 = u * u;
  const double p =
      u + u * u2 * (-1.0 / 3.0 + u2 * (1.0 / 5.0 + u2 * (-1.0 / 7.0 + u2 * (1.0 / 9.0 + u2 * (-1.0 / 11.0)))));
  const int oct = 2 * (x < 0) + swap;
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const double r = angle_detail::kOctants.hi[oct][k] + (angle_detail::kOctants.lo[oct][k] + kSign[oct] * p);
  return std::copysign(r, y);
}

// Two angles at once, bit for bit fatan2(y0, x0) and fatan2(y1, x1): the same operations in the same order in the
// two lanes of an SSE2 register (IEEE operations round lane by lane as they do one at a time), so one chain of
// divisions and products serves both. Any lane with a zero, infinite or NaN argument sends both to fatan2.
inline void fatan2_pair(double y0, double x0, double y1, double x1, double& r0, double& r1) {
#if defined(__SSE2__)
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d y = _mm_set_pd(y1, y0), x = _mm_set_pd(x1, x0);
  const __m128d ay = _mm_andnot_pd(sign, y), ax = _mm_andnot_pd(sign, x);
  const __m128d zero = _mm_setzero_pd(), inf = _mm_set1_pd(HUGE_VAL);
  const __m128d ok = _mm_and_pd(_mm_and_pd(_mm_cmpgt_pd(ay, zero), _mm_cmpgt_pd(ax, zero)),
                                _mm_and_pd(_mm_cmplt_pd(ay, inf), _mm_cmplt_pd(ax, inf)));
  if (_mm_movemask_pd(ok) != 3) {
    r0 = fatan2(y0, x0);
    r1 = fatan2(y1, x1);
    return;
  }
  const int swap = _mm_movemask_pd(_mm_cmpgt_pd(ay, ax)), neg = _mm_movemask_pd(_mm_cmplt_pd(x, zero));
  const __m128d t = _mm_div_pd(_mm_min_pd(ay, ax), _mm_max_pd(ay, ax));
  const __m128i k = _mm_cvttpd_epi32(_mm_mul_pd(t, _mm_set1_pd(32.0)));
  const __m128d c = _mm_mul_pd(_mm_cvtepi32_pd(k), _mm_set1_pd(1.0 / 32.0));
  const __m128d u = _mm_div_pd(_mm_sub_pd(t, c), _mm_add_pd(_mm_set1_pd(1.0), _mm_mul_pd(t, c)));
  const __m128d u2 = _mm_mul_pd(u, u);
  __m128d h = _mm_add_pd(_mm_set1_pd(1.0 / 9.0), _mm_mul_pd(u2, _mm_set1_pd(-1.0 / 11.0)));
  h = _mm_add_pd(_mm_set1_pd(-1.0 / 7.0), _mm_mul_pd(u2, h));
  h = _mm_add_pd(_mm_set1_pd(1.0 / 5.0), _mm_mul_pd(u2, h));
  h = _mm_add_pd(_mm_set1_pd(-1.0 / 3.0), _mm_mul_pd(u2, h));
  const __m128d p = _mm_add_pd(u, _mm_mul_pd(_mm_mul_pd(u, u2), h));
  const int k0 = _mm_cvtsi128_si32(k), k1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 1));
  const int o0 = 2 * (neg & 1) + (swap & 1), o1 = 2 * (neg >> 1) + (swap >> 1);
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const auto& tab = angle_detail::kOctants;
  const __m128d hi = _mm_set_pd(tab.hi[o1][k1], tab.hi[o0][k0]), lo = _mm_set_pd(tab.lo[o1][k1], tab.lo[o0][k0]);
  const __m128d sg = _mm_set_pd(kSign[o1], kSign[o0]);
  const __m128d r = _mm_add_pd(hi, _mm_add_pd(lo, _mm_mul_pd(sg, p)));
  const __m128d out = _mm_or_pd(_mm_andnot_pd(sign, r), _mm_and_pd(sign, y));
  r0 = _mm_cvtsd_f64(out);
  r1 = _mm_cvtsd_f64(_mm_unpackhi_pd(out, out));
#else
  r0 = fatan2(y0, x0);
  r1 = fatan2(y1, x1);
#endif
}

// The angle function of a float method templated on the scalar: fcv's own for double, std::atan2 otherwise.
template <class T>
inline T angle_atan2(const T& y, const T& x) {
  using std::atan2;
  return atan2(y, x);
}
template <>
inline double angle_atan2<double>(const double& y, const double& x) {
  return fatan2(y, x);
}

}  // namespace fcv::flt
