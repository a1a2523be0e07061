// algo/linearized_cone.hpp — the inscribed m-edge friction pyramid, as grasp libraries build it (GraspIt!'s
// Contact::setUpFrictionEdges, Dex-Net's friction_cone, OpenRAVE's grasper: unit normal n̂, a tangent frame from
// the normal, edges n̂ + μ(cos φ_k t₁ + sin φ_k t₂), φ_k = 2πk/m, each edge on the cone's surface).
// Used by `linearized-4/8/16` (edge wrenches decided exactly with the exact LP) and `qhull6-8` (the same 8-edge
// wrenches through float qhull). Templated on the scalar: double for the peers, MPFR (256 bits) to separate
// linearization faults from rounding faults (the same pyramid built nearly exactly).
// Tangent frame: t₁ = normalise(n̂ × a), a the coordinate axis with the smallest |n̂_k| (first on ties);
// t₂ = n̂ × t₁. Wrench of an edge e at p: (e, p × e). No edge is normalised (the verdict does not depend on it).
// Contract: a polyhedral inner approximation — exactly evaluated, linearized FC ⇒ FC (only false negatives), up to
// the rounding of the edges.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "model/contacts.hpp"

namespace fcv::flt {

template <class T>
using Wrench6 = std::array<T, 6>;

template <class T>
T pi_value() {
  using std::acos;
  return acos(T(-1));
}

// Appends the m edge wrenches of contact c (friction coefficient mu) to out.
template <class T>
void friction_edge_wrenches(const Contact& c, double mu, int m, std::vector<Wrench6<T>>& out) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::abs;
  const T n0(c.n[0]), n1(c.n[1]), n2(c.n[2]);
  const T len = sqrt(n0 * n0 + n1 * n1 + n2 * n2);
  const T n[3] = {n0 / len, n1 / len, n2 / len};
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (abs(n[k]) < abs(n[axis])) axis = k;
  T a[3] = {T(0), T(0), T(0)};
  a[axis] = T(1);
  T t1[3] = {n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]};
  const T l1 = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (auto& x : t1) x = x / l1;
  const T t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
  const T p[3] = {T(c.p[0]), T(c.p[1]), T(c.p[2])};
  const T muT(mu);
  const T two_pi = T(2) * pi_value<T>();
  for (int k = 0; k < m; ++k) {
    const T phi = two_pi * T(k) / T(m);
    const T cs = cos(phi), sn = sin(phi);
    T e[3];
    for (int d = 0; d < 3; ++d) e[d] = n[d] + muT * (cs * t1[d] + sn * t2[d]);
    out.push_back({e[0], e[1], e[2], p[1] * e[2] - p[2] * e[1], p[2] * e[0] - p[0] * e[2], p[0] * e[1] - p[1] * e[0]});
  }
}

}  // namespace fcv::flt
