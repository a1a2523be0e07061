// algo/findints_algorithm.hpp — thesis ch. IV, Algorithm 1 and FINDINTS (§4.2–§4.3), in floating point.
// Contract: decides FC (enumerates every FC quadruple of n planar frictionless contacts), O(n³ lg² n + K).
//
// Algorithm 1: for every anchor pair i < j, FINDINTS(w_i, w_j, {w_{j+1} … w_n}) reports the pairs k < l of the rest
// whose negative fan SPAN⁻{w_k, w_l} meets the anchor fan F_a = SPAN⁺{w_i, w_j} as Lemma 4.1 says.
// FINDINTS, as §4.3 gives it:
//  * T of eq. 4.1: T_x = (w_a × w_b)/‖w_a × w_b‖, T_z = (ŵ_a + ŵ_b)/‖ŵ_a + ŵ_b‖, T_y = T_z × T_x; every wrench is
//    rotated, v = T w, and represented by its dual point Ω(v) = (v_x/v_z, v_y/v_z) on Π, flagged positive, negative
//    or zero by the sign of v_z. Ω(T F_a) is the segment from A = Ω(T w_a) (top) to B = Ω(T w_b) (bottom).
//  * Points on the f'_y axis are neglected; the rest split into V_L (f'_x < 0) and V_R (f'_x > 0) and by flag.
//  * α_q = angle between the negative f'_y axis and q − A; β_q = angle between the positive f'_y axis and q − B.
//  * negative–negative (§4.3.1): a 2D range tree over (α, β) of V_R⁻, queried for each p ∈ V_L⁻ with the open box
//    0 < α < π − α_p, 0 < β < π − β_p (eqs. 4.2, 4.3);
//  * negative–positive (§4.3.3): range trees of V_L⁺ and V_R⁺, queried for each p ∈ V_L⁻ (resp. V_R⁻) with the open
//    box α_p < α < π, β_p < β < π (eqs. 4.4, 4.5);
//  * negative–zero (§4.3.2): the zero points of each side sorted by angle and searched by binary search, each
//    p ∈ V_L⁻ against the zero points of V_R⁰ and each p ∈ V_R⁻ against V_L⁰, with eqs. 4.2, 4.3.
//  * Why the other pairings cannot meet Ω(T F_a) (§4.3.4): SPAN⁻ of two wrenches with v_z ≥ 0 has v_z ≤ 0 everywhere,
//    so it never reaches Π (z = 1): positive–positive, positive–zero and zero–zero negative fans have empty slices.
//
// Our reading, where the chapter is loose (each is named in the method's header, and measured):
//  * A zero dual point (v_z = 0) is "a point lying at the infinity at some direction" and its ray is taken "in the
//    direction of the zero dual point": we take that direction as (v_x, v_y) and its side as sign(v_x). The slice of
//    SPAN⁻ actually runs along −(v_x, v_y) (adding −v moves the dual point along −(v_x, v_y)): the faithful
//    reading pairs the wrong side. `Corrected` takes −(v_x, v_y) (findints-corrected / findints-exact).
//  * "the alpha and beta angles of the zero dual point are equal": by the definitions above β = π − α for a
//    direction; we compute both by definition, so eqs. 4.2/4.3 become the one-dimensional interval β_p < α < π − α_p
//    searched by binary search on the α-sorted list.
//  * Angles are computed as atan2(|d_x|, ∓d_y) (the angle between two vectors, in [0, π]), with fcv's own atan2
//    for double (algo/angle.hpp: the same bits on every machine, at most 2 ulp from the true angle).
//
// How it is made fast (none of this changes a comparison or an operand; tests/test_findints_paths.cpp checks the
// bits of every path against the plain code):
//  * the dual points and angles of an anchor are computed first, 8 or 4 points at a time with AVX-512 or AVX2
//    (algo/findints_kernel.inc: the same operations in the same order in every lane), then put in their buckets;
//  * a range search over at most fcv::kBoxLeaf (1024) points is a leaf: every point is compared with the query's
//    open box, 8 or 4 per instruction, giving one 64-bit mask per query and 64 points (algo/box_masks.hpp);
//    larger searches use fcv::RangeTree2D. The bound O(lg² m + K) per query holds either way. Up to n ≈ 2000
//    nearly every search is a leaf; the trees serve larger inputs (and a test with leaves off);
//  * into a bit vector the anchors run in colexicographic order (j outer, i inner; the same pairs, the same
//    FINDINTS calls) and a search's answer is written by fcv::ColexBitSink::pairs: the writes of one j then stay
//    in a part of the vector that fits the processor's cache. Streams keep the lexicographic order they promise.
//
// Included (not compiled on its own) by each float variant's translation unit inside an unnamed namespace, like
// naive_algorithm.hpp; a template on the scalar.

template <class T>
struct FV3 {
  T x, y, z;
};

template <class T>
inline FV3<T> fcross(const FV3<T>& a, const FV3<T>& b) {
  return FV3<T>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
inline T fdot(const FV3<T>& a, const FV3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
inline FV3<T> fscale(const FV3<T>& a, const T& s) {
  return FV3<T>{a.x * s, a.y * s, a.z * s};
}
template <class T>
inline FV3<T> fnormalized(const FV3<T>& a) {
  using std::sqrt;
  const T len = sqrt(fdot(a, a));
  return FV3<T>{a.x / len, a.y / len, a.z / len};
}

template <class T>
inline FV3<T> findints_wrench(const fcv::Contact& c) {
  const T px(c.p[0]), py(c.p[1]), nx(c.n[0]), ny(c.n[1]);
  return FV3<T>{nx, ny, px * ny - py * nx};
}

// The rotation T (eq. 4.1) of the anchor (w_a, w_b) and its dual points A, B.
template <class T>
struct AnchorFrame {
  FV3<T> tx, ty, tz;
  T ax, ay, bx, by;
};

template <class T>
AnchorFrame<T> anchor_frame(const FV3<T>& wa, const FV3<T>& wb) {
  AnchorFrame<T> f;
  f.tx = fnormalized(fcross(wa, wb));
  f.tz = fnormalized(FV3<T>{fnormalized(wa).x + fnormalized(wb).x, fnormalized(wa).y + fnormalized(wb).y,
                            fnormalized(wa).z + fnormalized(wb).z});
  f.ty = fcross(f.tz, f.tx);
  auto rotate = [&](const FV3<T>& v) { return FV3<T>{fdot(f.tx, v), fdot(f.ty, v), fdot(f.tz, v)}; };
  const FV3<T> va = rotate(wa), vb = rotate(wb);
  f.ax = va.x / va.z, f.ay = va.y / va.z, f.bx = vb.x / vb.z, f.by = vb.y / vb.z;
  return f;
}

// One point: v = T w, its dual point (or a zero point's direction), α, β and bucket
// (0 L−, 1 R−, 2 L+, 3 R+, 4 L0, 5 R0; −1: NaN (degenerate anchor: parallel or antiparallel w_a, w_b) or on the
// f'_y axis, neglected). algo/findints_simd.cpp does the same operations four points at a time.
template <class T, bool Corrected>
inline void dual_point(const AnchorFrame<T>& f, const FV3<T>& w, T& alpha, T& beta, std::int8_t& code) {
  using std::fabs;
  const FV3<T> v{fdot(f.tx, w), fdot(f.ty, w), fdot(f.tz, w)};
  const bool dual = v.z > 0 || v.z < 0;  // otherwise a zero dual point (v.z == 0) or NaN
  // the dual point, or the direction of a zero dual point, whose angles are taken from the origin
  const T dx = dual ? T(v.x / v.z) : Corrected ? T(-v.x) : v.x;
  const T dy = dual ? T(v.y / v.z) : Corrected ? T(-v.y) : v.y;
  const T oax = dual ? f.ax : T(0), oay = dual ? f.ay : T(0), obx = dual ? f.bx : T(0), oby = dual ? f.by : T(0);
  if constexpr (std::is_same_v<T, double>) {
    fcv::flt::fatan2_pair(fabs(dx - oax), -(dy - oay), fabs(dx - obx), dy - oby, alpha, beta);
  } else {
    alpha = fcv::flt::angle_atan2<T>(fabs(dx - oax), -(dy - oay));
    beta = fcv::flt::angle_atan2<T>(fabs(dx - obx), dy - oby);
  }
  const bool left = dx < 0;
  const int flag = v.z > 0 ? 1 : v.z < 0 ? -1 : 0;
  code = !(v.z == v.z) || (!(dx < 0) && !(dx > 0)) ? -1
         : flag < 0 ? (left ? 0 : 1) : flag > 0 ? (left ? 2 : 3) : (left ? 4 : 5);
}

// The per-run storage of Algorithm 1 (reused by every anchor pair; nothing grows with the output).
template <class T>
struct FindintsWork {
  std::uint32_t n = 0;
  std::vector<FV3<T>> w;
  std::vector<T> wx, wy, wz;             // the wrenches again as three arrays (the four-lane kernel reads these)
  std::vector<T> alpha, beta;            // per point of the current anchor
  std::vector<std::int8_t> code;
  std::vector<std::uint32_t> redo;
  // the seven buckets (0 … 5 as the codes; 6 collects the neglected points), bucket c at offset c·stride of each
  // array: α and β (after the last point, four NaN: the four-lane kernel reads whole groups), the point's index
  std::uint32_t stride = 0;
  std::vector<T> ba, bb;
  std::vector<std::uint32_t> bi;
  std::uint32_t m[7] = {};
  fcv::BoxSearch<T> search;
  std::vector<fcv::BoxItem<T>> zero;  // a zero bucket sorted by α (negative–zero pairing)

  explicit FindintsWork(const fcv::ContactSet& cs) : n(static_cast<std::uint32_t>(cs.size())), search(n) {
    for (const auto& c : cs.contacts) w.push_back(findints_wrench<T>(c));
    wx.assign(n + 8, T(0)), wy.assign(n + 8, T(0)), wz.assign(n + 8, T(0));
    for (std::uint32_t i = 0; i < n; ++i) wx[i] = w[i].x, wy[i] = w[i].y, wz[i] = w[i].z;
    alpha.resize(n + 8), beta.resize(n + 8), code.resize(n + 8), redo.resize(n + 8);
    stride = n + 8;
    ba.resize(7 * stride), bb.resize(7 * stride), bi.resize(7 * stride);
  }
};

// Every quadruple FINDINTS reports goes to sink(i, j, k, l) with i < j < k < l; anchors come in lexicographic order.
template <class T, bool Corrected, class Sink>
void findints(FindintsWork<T>& ws, std::uint32_t a, std::uint32_t b, Sink& sink) {
  const T pi = fcv::flt::angle_atan2<T>(T(0), T(-1));
  const AnchorFrame<T> f = anchor_frame(ws.w[a], ws.w[b]);
  const std::uint32_t n = ws.n;
  // every point's dual point and angles first (no data-dependent branch, so the work of many points overlaps in
  // the processor; with AVX2, four points at a time), then the buckets
  bool scalar = true;
  if constexpr (std::is_same_v<T, double>) {
    if (fcv::simd_level() != fcv::Simd::none) {
      const fcv::flt::simd::Frame sf{{f.tx.x, f.tx.y, f.tx.z}, {f.ty.x, f.ty.y, f.ty.z}, {f.tz.x, f.tz.y, f.tz.z},
                                     f.ax, f.ay, f.bx, f.by, Corrected};
      const auto kernel = fcv::simd_level() == fcv::Simd::avx512 ? fcv::flt::simd::dual_angles_avx512
                                                                 : fcv::flt::simd::dual_angles_avx2;
      const std::uint32_t nredo = kernel(sf, ws.wx.data(), ws.wy.data(), ws.wz.data(), b + 1,
                                                              n, ws.alpha.data(), ws.beta.data(), ws.code.data(),
                                                              ws.redo.data());
      for (std::uint32_t r = 0; r < nredo; ++r) {
        const std::uint32_t q = ws.redo[r];
        dual_point<T, Corrected>(f, ws.w[q], ws.alpha[q], ws.beta[q], ws.code[q]);
      }
      scalar = false;
    }
  }
  if (scalar)
    for (std::uint32_t q = b + 1; q < n; ++q) dual_point<T, Corrected>(f, ws.w[q], ws.alpha[q], ws.beta[q], ws.code[q]);
  {
    std::uint32_t cnt[7] = {};
    T* const ba = ws.ba.data();
    T* const bb = ws.bb.data();
    std::uint32_t* const bi = ws.bi.data();
    // branch-free: the bucket is an index. Within a run of at most 511 points the seven counts are 9-bit fields of
    // one register (no chain of loads and stores through a counter in memory); the runs' totals add up in cnt.
    for (std::uint32_t q0 = b + 1; q0 < n; q0 += 511) {
      const std::uint32_t q1 = std::min<std::uint32_t>(n, q0 + 511);
      std::uint64_t counts = 0;
      for (std::uint32_t q = q0; q < q1; ++q) {
        const std::uint32_t c = ws.code[q] < 0 ? 6u : static_cast<std::uint32_t>(ws.code[q]);
        const std::uint32_t at = c * ws.stride + cnt[c] + static_cast<std::uint32_t>((counts >> (9 * c)) & 511);
        counts += std::uint64_t{1} << (9 * c);
        ba[at] = ws.alpha[q], bb[at] = ws.beta[q], bi[at] = q;
      }
      for (std::uint32_t c = 0; c < 7; ++c) cnt[c] += static_cast<std::uint32_t>((counts >> (9 * c)) & 511);
    }
    for (std::uint32_t c = 0; c < 7; ++c) {
      ws.m[c] = cnt[c];
      for (std::uint32_t x = cnt[c]; x < cnt[c] + 8; ++x)
        ba[c * ws.stride + x] = bb[c * ws.stride + x] = std::numeric_limits<T>::quiet_NaN();
    }
  }
  const T* const ba = ws.ba.data();
  const T* const bb = ws.bb.data();
  const std::uint32_t* const bi = ws.bi.data();
  auto emit = [&](std::uint32_t k, std::uint32_t l) {  // min/max, not a branch: the order is data
    sink(a, b, std::min(k, l), std::max(k, l));
  };
  // The 2D range search of a pairing case (fcv::BoxSearch): every point of bucket `tc` (the tree) in the open box
  // of each point of bucket `qc` (the queries). Each box has two bounds shared by all queries (`fixed`: α > 0 and
  // β > 0, or α < π and β < π) and two from the query point (upper bounds if Upper, else lower).
  auto search = [&]<bool Upper>(std::uint32_t tc, std::uint32_t qc, T fixed) {
    ws.search.template run<Upper>(sink, a, b, ba + tc * ws.stride, bb + tc * ws.stride, bi + tc * ws.stride, ws.m[tc],
                                  bi + qc * ws.stride, ws.m[qc], fixed);
  };
  // negative–negative: tree of V_R⁻ (bucket 1), queries from V_L⁻ (bucket 0) (eqs. 4.2, 4.3):
  // 0 < α < π − α_p, 0 < β < π − β_p
  if (ws.m[0] && ws.m[1]) {
    for (std::uint32_t i = 0; i < ws.m[0]; ++i) ws.search.bound_a[i] = pi - ba[i], ws.search.bound_b[i] = pi - bb[i];
    search.template operator()<true>(1, 0, T(0));
  }
  // negative–positive, each side: tree of V_S⁺, queries from V_S⁻ (eqs. 4.4, 4.5): α_p < α < π, β_p < β < π
  for (std::uint32_t side = 0; side < 2; ++side) {
    if (!ws.m[side] || !ws.m[2 + side]) continue;
    for (std::uint32_t i = 0; i < ws.m[side]; ++i)
      ws.search.bound_a[i] = ba[side * ws.stride + i], ws.search.bound_b[i] = bb[side * ws.stride + i];
    search.template operator()<false>(2 + side, side, pi);
  }
  // negative–zero: sorted zero points of the other side, binary search on α in (β_p, π − α_p)
  for (std::uint32_t side = 0; side < 2; ++side) {
    const std::uint32_t zc = 5 - side;  // p ∈ V_L⁻ with V_R⁰, p ∈ V_R⁻ with V_L⁰
    if (!ws.m[side] || !ws.m[zc]) continue;
    auto& zero = ws.zero;
    zero.clear();
    for (std::uint32_t x = 0; x < ws.m[zc]; ++x)
      zero.push_back(fcv::BoxItem<T>{ba[zc * ws.stride + x], bb[zc * ws.stride + x], bi[zc * ws.stride + x]});
    std::sort(zero.begin(), zero.end(), [](const fcv::BoxItem<T>& x, const fcv::BoxItem<T>& y) { return x.a < y.a; });
    for (std::uint32_t i = 0; i < ws.m[side]; ++i) {
      const std::uint32_t p = side * ws.stride + i;
      const T lo = bb[p], hi = pi - ba[p];
      auto first = std::partition_point(zero.begin(), zero.end(), [&](const fcv::BoxItem<T>& x) { return !(x.a > lo); });
      for (auto it = first; it != zero.end() && it->a < hi; ++it) emit(bi[p], it->idx);
    }
  }
}

// Algorithm 1: FINDINTS for every anchor pair, in lexicographic order (streams) or, with `colex`, in
// colexicographic order (bit vectors): the same pairs and calls (fcv::for_each_anchor).
template <class T, bool Corrected, class Sink>
void algorithm1(const fcv::ContactSet& cs, Sink& sink, const fcv::Progress& progress, bool colex = false,
                fcv::Shard shard = {}) {
  FindintsWork<T> ws(cs);
  fcv::for_each_anchor(
      ws.n, colex, progress, [&](std::uint32_t i, std::uint32_t j) { findints<T, Corrected>(ws, i, j, sink); }, shard);
}
