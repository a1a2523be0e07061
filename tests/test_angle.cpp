// tests/test_angle.cpp — fcv's own atan2 (algo/angle.hpp) against MPFR's correctly rounded atan2: every octant
// constant is correctly rounded (hi) with its remainder (lo); on 10⁶ arguments spread over all octants, over
// exponents and near the reduction's breakpoints, the error is at most 2 ulp (the maximum is printed);
// zeros, infinities and NaN give std::atan2's results; the two-lane version equals two single calls bit for bit.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "algo/angle.hpp"
#include "model/sample.hpp"

using fcv::flt::fatan2;

namespace {
struct Mp {
  mpfr_t v;
  Mp() { mpfr_init2(v, 256); }
  ~Mp() { mpfr_clear(v); }
};

// |got − atan2(y, x)| in units of the last place of the correctly rounded result
double ulp_error(double y, double x, double got) {
  Mp my, mx, r, d;
  mpfr_set_d(my.v, y, MPFR_RNDN);
  mpfr_set_d(mx.v, x, MPFR_RNDN);
  mpfr_atan2(r.v, my.v, mx.v, MPFR_RNDN);
  const double rounded = mpfr_get_d(r.v, MPFR_RNDN);
  mpfr_sub_d(d.v, r.v, got, MPFR_RNDN);
  const double ulp = std::nextafter(std::fabs(rounded), HUGE_VAL) - std::fabs(rounded);
  return std::fabs(mpfr_get_d(d.v, MPFR_RNDN)) / ulp;
}
}  // namespace

TEST(Angle, OctantConstantsAreCorrectlyRounded) {
  Mp pi, c, a, v, rest;
  mpfr_const_pi(pi.v, MPFR_RNDN);
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k <= 32; ++k) {
      mpfr_set_si(c.v, k, MPFR_RNDN);
      mpfr_div_si(c.v, c.v, 32, MPFR_RNDN);
      mpfr_atan(a.v, c.v, MPFR_RNDN);
      if (row == 0) mpfr_set(v.v, a.v, MPFR_RNDN);
      if (row == 1 || row == 3) mpfr_div_si(v.v, pi.v, 2, MPFR_RNDN);
      if (row == 2) mpfr_set(v.v, pi.v, MPFR_RNDN);
      if (row == 1 || row == 2) mpfr_sub(v.v, v.v, a.v, MPFR_RNDN);
      if (row == 3) mpfr_add(v.v, v.v, a.v, MPFR_RNDN);
      const double hi = fcv::flt::angle_detail::kOctants.hi[row][k], lo = fcv::flt::angle_detail::kOctants.lo[row][k];
      EXPECT_EQ(hi, mpfr_get_d(v.v, MPFR_RNDN)) << "row " << row << " k " << k;
      mpfr_sub_d(rest.v, v.v, hi, MPFR_RNDN);
      EXPECT_EQ(lo, mpfr_get_d(rest.v, MPFR_RNDN)) << "row " << row << " k " << k;
    }
}

TEST(Angle, WithinTwoUlpOfCorrectlyRounded) {
  fcv::SplitMix64 rng(20261213);
  double worst = 0, wy = 0, wx = 0;
  int over_half = 0;
  const int count = 1000000;
  for (int i = 0; i < count; ++i) {
    double y, x;
    const unsigned kind = rng.below(4);
    if (kind == 0) {  // uniform in the square
      y = rng.unit() * 2 - 1;
      x = rng.unit() * 2 - 1;
    } else if (kind == 1) {  // spread exponents
      y = std::ldexp(rng.unit(), static_cast<int>(rng.below(120)) - 60) * (rng.below(2) ? 1 : -1);
      x = std::ldexp(rng.unit(), static_cast<int>(rng.below(120)) - 60) * (rng.below(2) ? 1 : -1);
    } else if (kind == 2) {  // ratios next to the breakpoints (k ± 1/2)/32 and the ends 0, 1
      const double t = (static_cast<double>(rng.below(65)) / 64) * (1 + (rng.unit() - 0.5) * 1e-9);
      x = (rng.unit() + 0.5) * (rng.below(2) ? 1 : -1);
      y = x * t * (rng.below(2) ? 1 : -1);
      if (rng.below(2)) std::swap(x, y);
    } else {  // tiny angles and angles next to ±π/2, ±π
      x = (rng.unit() + 0.5) * (rng.below(2) ? 1 : -1);
      y = x * std::ldexp(rng.unit(), -static_cast<int>(rng.below(60))) * (rng.below(2) ? 1 : -1);
      if (rng.below(2)) std::swap(x, y);
    }
    const double got = fatan2(y, x);
    const double e = ulp_error(y, x, got);
    if (e > 0.5) ++over_half;
    if (e > worst) worst = e, wy = y, wx = x;
  }
  std::printf("fatan2: max error %.3f ulp at atan2(%a, %a); %d of %d results not correctly rounded\n", worst, wy, wx,
              over_half, count);
  EXPECT_LE(worst, 2.0) << "at atan2(" << wy << ", " << wx << ")";
}

TEST(Angle, PairEqualsTwoSingleCallsBitForBit) {
  fcv::SplitMix64 rng(7);
  const double special[] = {0.0, -0.0, 1.0, -1.0, 0x1p-1074, HUGE_VAL, -HUGE_VAL, std::numeric_limits<double>::quiet_NaN()};
  auto arg = [&]() {
    const unsigned kind = rng.below(8);
    if (kind == 0) return special[rng.below(8)];
    if (kind == 1) return std::ldexp(rng.unit(), static_cast<int>(rng.below(200)) - 100) * (rng.below(2) ? 1 : -1);
    return rng.unit() * 2 - 1;
  };
  for (int i = 0; i < 1000000; ++i) {
    const double y0 = arg(), x0 = arg(), y1 = arg(), x1 = arg();
    double r0, r1;
    fcv::flt::fatan2_pair(y0, x0, y1, x1, r0, r1);
    const double s0 = fatan2(y0, x0), s1 = fatan2(y1, x1);
    ASSERT_TRUE(std::memcmp(&r0, &s0, 8) == 0 || (std::isnan(r0) && std::isnan(s0))) << y0 << " " << x0;
    ASSERT_TRUE(std::memcmp(&r1, &s1, 8) == 0 || (std::isnan(r1) && std::isnan(s1))) << y1 << " " << x1;
  }
}

TEST(Angle, SpecialArgumentsAsStdAtan2) {
  const double inf = HUGE_VAL, nan = std::numeric_limits<double>::quiet_NaN();
  const double vals[] = {0.0, -0.0, 1.0, -1.0, 0x1p-1074, -0x1p-1074, 0x1.fffffffffffffp1023, inf, -inf};
  for (double y : vals)
    for (double x : vals) {
      const double got = fatan2(y, x), want = std::atan2(y, x);
      if (y == 0 || x == 0 || std::isinf(y) || std::isinf(x)) {
        EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << " " << x;
        EXPECT_EQ(got, want) << y << " " << x;
      } else {
        EXPECT_LE(ulp_error(y, x, got), 2.0) << y << " " << x;
      }
    }
  EXPECT_TRUE(std::isnan(fatan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fatan2(1.0, nan)));
}
