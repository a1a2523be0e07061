// algo/findints_kernel.inc — the dual-point kernel of the float FINDINTS (see findints_simd.hpp), written once in
// GCC vector extensions over FCV_LANES doubles and compiled once per instruction set: algo/findints_simd.cpp with
// -mavx2 (4 lanes) and algo/findints_simd512.cpp with -mavx512f (8 lanes). Every lane performs the IEEE
// operations of findints_algorithm.hpp's dual_point and angle.hpp's fatan2 in the same order (vector +, −, ×, ÷
// round lane by lane as the scalar ones do; comparisons with a NaN are false, as in scalar code), so every
// variant gives the scalar loop's bits.
//
// Expects FCV_LANES and FCV_KERNEL (the function's name) to be defined, and, before the inclusion, the two
// operations GCC's vector extensions do not spell well: lane_bits(vi) (lane mask → one bit per lane) and
// gather(const double*, vi32) (a table read per lane), and the types vd, vi, vi32, vi8 (FCV_LANES doubles, 64-bit
// masks, 32-bit and 8-bit integers). Included inside namespace fcv::flt::simd. Nothing here is inline or a template with external linkage, so the linker never mixes the
// variants' code (see findints_simd.cpp).

namespace {


constexpr auto kSignBit = static_cast<decltype(vi{}[0])>(0x8000000000000000ull);

vd load(const double* p) {
  vd v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
void store(double* p, vd v) { __builtin_memcpy(p, &v, sizeof v); }
vd splat(double x) { return vd{} + x; }
vd vabs(vd x) { return (vd)((vi)x & ~kSignBit); }
vd vneg(vd x) { return (vd)((vi)x ^ kSignBit); }
int bits(vi m) { return lane_bits(m); }

// fatan2 of every lane; `ok` gets the lanes whose arguments are finite and non-zero (the others: the caller's)
[[gnu::always_inline]] inline vd atan2_lanes(vd y, vd x, int& ok) {
  const vd ay = vabs(y), ax = vabs(x);
  const vi okv = (ay > 0) & (ax > 0) & (ay < HUGE_VAL) & (ax < HUGE_VAL);
  const vi on_axis = (ay == 0) & (ax > 0) & (ax < HUGE_VAL);  // fatan2's ±0 or ±π case
  ok = bits(okv | on_axis);
  const vi swap = ay > ax;
  const vd t = (ay < ax ? ay : ax) / (ax < ay ? ay : ax);
  const vi32 k = __builtin_convertvector(t * 32.0, vi32);
  const vd kd = __builtin_convertvector(k, vd);
  const vd c = kd * (1.0 / 32.0);
  const vd u = (t - c) / (1.0 + t * c);
  const vd u2 = u * u;
  const vd p = u + u * u2 * (-1.0 / 3.0 + u2 * (1.0 / 5.0 + u2 * (-1.0 / 7.0 + u2 * (1.0 / 9.0 + u2 * (-1.0 / 11.0)))));
  const vi neg = x < 0;
  // the table row 33·octant + k, octant 2·(x < 0) + (|y| > |x|); a lane that is not ok (t may be NaN) reads row 0
  const vd zero{};
  const vi32 row = __builtin_convertvector(okv ? (neg ? zero + 66.0 : zero) + (swap ? zero + 33.0 : zero) + kd : zero, vi32);
  const vd sp = (vd)((vi)p ^ ((neg ^ swap) & kSignBit));  // the series' sign: − in octants 1 and 2
  const auto& tab = angle_detail::kOctants;
  const vd hi = gather(&tab.hi[0][0], row), lo = gather(&tab.lo[0][0], row);
  const vd zero_or_pi = (vd)(neg & (vi)(vd{} + angle_detail::kPi));
  const vd r = on_axis ? zero_or_pi : hi + (lo + sp);
  return (vd)(((vi)r & ~kSignBit) | ((vi)y & kSignBit));  // copysign(r, y)
}

}  // namespace

std::uint32_t FCV_KERNEL(const Frame& f, const double* wx, const double* wy, const double* wz, std::uint32_t begin,
                         std::uint32_t end, double* alpha, double* beta, std::int8_t* code, std::uint32_t* redo) {
  std::uint32_t nredo = 0;
  for (std::uint32_t q = begin; q < end; q += FCV_LANES) {
    const vd x = load(wx + q), y = load(wy + q), z = load(wz + q);
    const vd vx = f.tx[0] * x + f.tx[1] * y + f.tx[2] * z;
    const vd vy = f.ty[0] * x + f.ty[1] * y + f.ty[2] * z;
    const vd vz = f.tz[0] * x + f.tz[1] * y + f.tz[2] * z;
    const vi dual = (vz > 0) | (vz < 0);
    const vd zx = f.corrected ? vneg(vx) : vx, zy = f.corrected ? vneg(vy) : vy;
    const vd dx = dual ? vx / vz : zx, dy = dual ? vy / vz : zy;
    const vd oax = dual ? splat(f.ax) : vd{}, oay = dual ? splat(f.ay) : vd{};
    const vd obx = dual ? splat(f.bx) : vd{}, oby = dual ? splat(f.by) : vd{};
    int ok_a, ok_b;
    store(alpha + q, atan2_lanes(vabs(dx - oax), vneg(dy - oay), ok_a));
    store(beta + q, atan2_lanes(vabs(dx - obx), dy - oby, ok_b));
    // the bucket: −1 (NaN, or on the f'_y axis), else 0 / 2 / 4 for v_z < 0 / > 0 / = 0, plus 1 on the right
    const vi right = dx > 0, off = (vz != vz) | ~((dx < 0) | right);
    const vi bucket = off ? vi{} - 1 : (vz < 0 ? vi{} : vz > 0 ? vi{} + 2 : vi{} + 4) + (right & 1);
    const vi8 codes = __builtin_convertvector(bucket, vi8);
    __builtin_memcpy(code + q, &codes, sizeof codes);  // code[] has room past `end`
    const int ok = ok_a & ok_b;
    if (ok != (1 << FCV_LANES) - 1)
      for (int lane = 0; lane < FCV_LANES && q + static_cast<std::uint32_t>(lane) < end; ++lane)
        if (!(ok & (1 << lane))) redo[nredo++] = q + static_cast<std::uint32_t>(lane);
  }
  return nredo;
}
