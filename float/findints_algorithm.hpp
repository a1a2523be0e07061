// float/findints_algorithm.hpp — thesis ch. IV, Algorithm 1 and FINDINTS (§4.2–§4.3), in floating point.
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
//    for double (float/angle.hpp: the same bits on every machine, at most 2 ulp from the true angle).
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

template <class T>
struct DualItem {
  T alpha, beta;
  std::uint32_t idx;
  std::int32_t bucket;
};

// Every quadruple FINDINTS reports goes to sink(i, j, k, l) with i < j < k < l; anchors come in lexicographic order.
template <class T, bool Corrected, class Sink>
void findints(const std::vector<FV3<T>>& w, std::uint32_t a, std::uint32_t b, Sink& sink,
              std::vector<DualItem<T>>& scratch, std::vector<DualItem<T>> (&buckets)[6],
              fcv::RangeTree2D<DualItem<T>>& tree) {
  using std::fabs;
  auto atan2 = [](const T& y, const T& x) { return fcv::flt::angle_atan2<T>(y, x); };
  const T pi = atan2(T(0), T(-1));
  const FV3<T> tx = fnormalized(fcross(w[a], w[b]));
  const FV3<T> tz = fnormalized(FV3<T>{fnormalized(w[a]).x + fnormalized(w[b]).x,
                                       fnormalized(w[a]).y + fnormalized(w[b]).y,
                                       fnormalized(w[a]).z + fnormalized(w[b]).z});
  const FV3<T> ty = fcross(tz, tx);
  auto rotate = [&](const FV3<T>& v) { return FV3<T>{fdot(tx, v), fdot(ty, v), fdot(tz, v)}; };
  const FV3<T> va = rotate(w[a]), vb = rotate(w[b]);
  const T ax = va.x / va.z, ay = va.y / va.z, bx = vb.x / vb.z, by = vb.y / vb.z;
  // Two passes with the same arithmetic as one: first every point's dual point and angles (no data-dependent
  // branch, so the angle computations of many points overlap in the processor), then the flags and sides.
  const std::uint32_t n = static_cast<std::uint32_t>(w.size());
  scratch.resize(n);
  for (std::uint32_t q = b + 1; q < n; ++q) {
    const FV3<T> v = rotate(w[q]);
    const bool dual = v.z > 0 || v.z < 0;  // otherwise a zero dual point (v.z == 0) or NaN
    // the dual point, or the direction of a zero dual point, whose angles are taken from the origin
    const T dx = dual ? T(v.x / v.z) : Corrected ? T(-v.x) : v.x;
    const T dy = dual ? T(v.y / v.z) : Corrected ? T(-v.y) : v.y;
    const T oax = dual ? ax : T(0), oay = dual ? ay : T(0), obx = dual ? bx : T(0), oby = dual ? by : T(0);
    DualItem<T>& it = scratch[q];
    it.idx = q;
    if constexpr (std::is_same_v<T, double>) {
      fcv::flt::fatan2_pair(fabs(dx - oax), -(dy - oay), fabs(dx - obx), dy - oby, it.alpha, it.beta);
    } else {
      it.alpha = atan2(fabs(dx - oax), -(dy - oay));
      it.beta = atan2(fabs(dx - obx), dy - oby);
    }
    // buckets: 0 L−, 1 R−, 2 L+, 3 R+, 4 L0, 5 R0; −1: NaN (degenerate anchor: parallel or antiparallel w_a, w_b)
    // or on the f'_y axis (neglected)
    const bool left = dx < 0;
    const int flag = v.z > 0 ? 1 : v.z < 0 ? -1 : 0;
    it.bucket = !(v.z == v.z) || (!(dx < 0) && !(dx > 0)) ? -1
                : flag < 0 ? (left ? 0 : 1) : flag > 0 ? (left ? 2 : 3) : (left ? 4 : 5);
  }
  for (auto& bk : buckets) bk.clear();
  for (std::uint32_t q = b + 1; q < n; ++q)
    if (scratch[q].bucket >= 0) buckets[scratch[q].bucket].push_back(scratch[q]);
  auto less_a = [](const DualItem<T>& x, const DualItem<T>& y) { return x.alpha < y.alpha; };
  auto less_b = [](const DualItem<T>& x, const DualItem<T>& y) { return x.beta < y.beta; };
  auto emit = [&](std::uint32_t k, std::uint32_t l) {  // min/max, not a branch: the order is data
    sink(a, b, std::min(k, l), std::max(k, l));
  };
  const auto& vl_neg = buckets[0];
  const auto& vr_neg = buckets[1];
  // negative–negative: tree of V_R⁻, queries from V_L⁻ (eqs. 4.2, 4.3)
  if (!vl_neg.empty() && !vr_neg.empty()) {
    tree.build(vr_neg, less_a, less_b);
    for (const auto& p : vl_neg) {
      const T ahi = pi - p.alpha, bhi = pi - p.beta;
      tree.query([&](const DualItem<T>& x) { return x.alpha > 0; }, [&](const DualItem<T>& x) { return x.alpha < ahi; },
                 [&](const DualItem<T>& x) { return x.beta > 0; }, [&](const DualItem<T>& x) { return x.beta < bhi; },
                 [&](const DualItem<T>& x) { emit(p.idx, x.idx); });
    }
  }
  // negative–positive, each side: tree of V_S⁺, queries from V_S⁻ (eqs. 4.4, 4.5)
  for (int side = 0; side < 2; ++side) {
    const auto& neg = buckets[side];
    const auto& pos = buckets[2 + side];
    if (neg.empty() || pos.empty()) continue;
    tree.build(pos, less_a, less_b);
    for (const auto& p : neg)
      tree.query([&](const DualItem<T>& x) { return x.alpha > p.alpha; }, [&](const DualItem<T>& x) { return x.alpha < pi; },
                 [&](const DualItem<T>& x) { return x.beta > p.beta; }, [&](const DualItem<T>& x) { return x.beta < pi; },
                 [&](const DualItem<T>& x) { emit(p.idx, x.idx); });
  }
  // negative–zero: sorted zero points of the other side, binary search on α in (β_p, π − α_p)
  for (int side = 0; side < 2; ++side) {
    const auto& neg = buckets[side];
    auto& zero = buckets[5 - side];  // p ∈ V_L⁻ with V_R⁰, p ∈ V_R⁻ with V_L⁰
    if (neg.empty() || zero.empty()) continue;
    std::sort(zero.begin(), zero.end(), less_a);
    for (const auto& p : neg) {
      const T lo = p.beta, hi = pi - p.alpha;
      auto first = std::partition_point(zero.begin(), zero.end(), [&](const DualItem<T>& x) { return !(x.alpha > lo); });
      for (auto it = first; it != zero.end() && it->alpha < hi; ++it) emit(p.idx, it->idx);
    }
  }
}

template <class T, bool Corrected, class Sink>
void algorithm1(const fcv::ContactSet& cs, Sink& sink, const fcv::Progress& progress) {
  std::vector<FV3<T>> w;
  for (const auto& c : cs.contacts) w.push_back(findints_wrench<T>(c));
  const std::uint32_t n = static_cast<std::uint32_t>(w.size());
  std::vector<DualItem<T>> scratch, buckets[6];
  fcv::RangeTree2D<DualItem<T>> tree;
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j + 2 < n; ++j) findints<T, Corrected>(w, i, j, sink, scratch, buckets, tree);
    progress(fcv::quad_count(n) - fcv::quad_count(n - i - 1), fcv::quad_count(n));
  }
}
