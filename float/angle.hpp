// float/angle.hpp — fcv's own double atan2, used where a float method turns a vector into an angle (the α/β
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
// Zeros, infinities and NaN are passed to std::atan2 (their results are exact there: 0, ±π/2, ±π, ±π/4, ±3π/4, NaN).
// Accuracy: tests/test_findints.cpp compares it with MPFR's correctly rounded atan2 on 10⁶ arguments and asserts
// at most 2 ulp (the measured maximum is printed there); the table entries are checked to be correctly rounded.
#pragma once
#include <cmath>

namespace fcv::flt {

namespace angle_detail {
// The four octant constants for c = k/32, k = 0 … 32: [0] atan c, [1] π/2 − atan c, [2] π − atan c,
// [3] π/2 + atan c, each as hi (rounded to nearest) and lo (the rest, rounded to nearest); float/angle.cpp,
// written by scripts/gen_angle_table.py (mpmath, 200 bits).
struct OctantTable {
  double hi[4][33], lo[4][33];
};
extern const OctantTable kOctants;
}  // namespace angle_detail

inline double fatan2(double y, double x) {
  const double ay = std::fabs(y), ax = std::fabs(x);
  if (!(ay > 0 && ax > 0 && ay < HUGE_VAL && ax < HUGE_VAL)) return std::atan2(y, x);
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
