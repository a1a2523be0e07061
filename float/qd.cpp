// float/qd.cpp — method `qd`: the Q-distance test (Zhu, Ding & Wang, IEEE T-RA 19(6), 2003; Zhu & Wang, T-RA 19(4),
// 2003), the thesis' QD columns of Tables 4.1–4.3 (DESIGN.md §6). Contract: decides FC, four planar frictionless
// contacts, IEEE double, -ffp-contract=off.
//
// The Q-distance of the origin to the convex hull W of the wrenches, with respect to a convex set Q that holds the
// origin in its interior, is negative exactly when the origin is interior to W (FC). Here:
//  * Q = the cube [−1, 1]³ in wrench coordinates (f_x, f_y, τ); its support function is h_Q(a) = |a_x|+|a_y|+|a_z|.
//  * W = conv{w1..w4}, a tetrahedron, in H-representation: for each facet (the three wrenches other than w_m),
//    a = (w_j − w_i) × (w_k − w_i), b = a·w_i, oriented so that w_m satisfies a·w_m < b (a·x ≤ b inside).
//  * When the origin is interior, the Q-penetration depth is max{t : tQ ⊆ W} = min_f b_f / h_Q(a_f), and
//    QD = −min_f b_f / h_Q(a_f) < 0. Otherwise QD = max_f (−b_f / h_Q(a_f)) ≥ 0, the largest facet violation (a lower
//    bound of the Q-distance; the test uses only its sign).
//  * A flat tetrahedron (a·w_m = b for some facet) has no interior: QD = 0, not FC.
// FC ⇔ QD < 0. For the attribution of its faults the same steps run exactly (CGAL::Mpzf): there the verdict is
// taken as sign(b_f / h_Q(a_f)) = sign(b_f), since h_Q(a_f) > 0 whenever the facet is not flat.
#include <CGAL/Mpzf.h>

#include <vector>

#include "float/planar_float_method.hpp"

namespace {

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

void run_all(const fcv::ContactSet& cs, fcv::BitVec& out, const fcv::Progress& progress) {
  std::vector<W3<double>> w;
  for (const auto& c : cs.contacts) w.push_back(wrench<double>(c));
  fcv::for_each_quad_colex(static_cast<std::uint32_t>(w.size()), out, progress,
                           [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                             const W3<double> four[4] = {w[i], w[j], w[k], w[l]};
                             return q_distance(four) < 0;
                           });
}

bool decide(const fcv::ContactSet& cs, const fcv::Quad& q) { return qd_fc<double>(cs, q); }
bool decide_exactly(const fcv::ContactSet& cs, const fcv::Quad& q) { return qd_fc<CGAL::Mpzf, true>(cs, q); }

std::vector<fcv::FloatWrench> float_wrenches(const fcv::ContactSet& cs) {
  std::vector<fcv::FloatWrench> out;
  for (const auto& c : cs.contacts) {
    const W3<double> v = wrench<double>(c);
    out.push_back({v.x, v.y, v.z});
  }
  return out;
}

bool available() { return true; }

}  // namespace

namespace fcv::flt {
const PlanarFloatMethod qd{run_all, decide, float_wrenches, decide_exactly, available, ""};
}  // namespace fcv::flt
