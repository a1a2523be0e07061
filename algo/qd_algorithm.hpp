// algo/qd_algorithm.hpp — the Q-distance test (Zhu, Ding & Wang, IEEE T-RA 19(6), 2003), the thesis' QD columns of
// Tables 4.1–4.3 (docs/background.md §Q-distance), as a template on the scalar. Contract: decides FC, four planar
// frictionless contacts. The steps and our reading of them: float/qd.cpp.
// No include guard on purpose (as algo/naive_algorithm.hpp): each instantiation's translation unit includes it in
// its own unnamed namespace — float/qd.cpp (double, -ffp-contract=off), exact/qd_exactly.cpp (CGAL::Mpzf).

template <class T>
struct W3 {
  T x, y, z;
};

template <class T>
W3<T> wrench(const fcv::Contact& c) {
  const T px(c.p[0]), py(c.p[1]), nx(c.n[0]), ny(c.n[1]);
  T t = px * ny - py * nx;
  return W3<T>{nx, ny, t};
}

template <class T>
T tabs(const T& x) {
  return x < 0 ? T(-x) : x;
}

// The signed Q-distance value (double); FC iff it is negative. Exact = true: returns −1 (FC) or +1 from the signs.
template <class T, bool Exact = false>
T q_distance(const W3<T> (&w)[4]) {
  static const int facet[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};  // i, j, k, opposite m
  bool first = true;
  T min_margin(0), max_violation(0);
  bool inside = true;
  for (const auto& f : facet) {
    const W3<T>& wi = w[f[0]];
    const W3<T>& wj = w[f[1]];
    const W3<T>& wk = w[f[2]];
    const W3<T>& wm = w[f[3]];
    const W3<T> e1{T(wj.x - wi.x), T(wj.y - wi.y), T(wj.z - wi.z)};
    const W3<T> e2{T(wk.x - wi.x), T(wk.y - wi.y), T(wk.z - wi.z)};
    W3<T> a{T(e1.y * e2.z - e1.z * e2.y), T(e1.z * e2.x - e1.x * e2.z), T(e1.x * e2.y - e1.y * e2.x)};
    T b = a.x * wi.x + a.y * wi.y + a.z * wi.z;
    const T side = a.x * wm.x + a.y * wm.y + a.z * wm.z - b;
    if (side == 0) return T(0);  // flat: no interior
    if (side > 0) {
      a = W3<T>{T(-a.x), T(-a.y), T(-a.z)};
      b = -b;
    }
    if constexpr (Exact) {
      if (!(b > 0)) return T(1);  // sign(b/h) = sign(b): the origin is not on the inner side of this facet
      continue;
    }
    const T h = tabs(a.x) + tabs(a.y) + tabs(a.z);
    const T margin = b / h;  // > 0: the origin is on the inner side of this facet
    if (!(margin > 0)) inside = false;
    if (first || margin < min_margin) min_margin = margin;
    const T violation = -margin;
    if (first || violation > max_violation) max_violation = violation;
    first = false;
  }
  if constexpr (Exact) return T(-1);
  return inside ? T(-min_margin) : max_violation;
}

template <class T, bool Exact = false>
bool qd_fc(const fcv::ContactSet& cs, const fcv::Quad& q) {
  const W3<T> w[4] = {wrench<T>(cs.contacts[q[0]]), wrench<T>(cs.contacts[q[1]]), wrench<T>(cs.contacts[q[2]]),
                      wrench<T>(cs.contacts[q[3]])};
  return q_distance<T, Exact>(w) < 0;
}

