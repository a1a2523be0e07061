// model/friction_pyramid.hpp — seed 004 §2.3 and §3.1 (docs/ponce.md §Pyramids): the m-sided friction pyramid that
// replaces the Coulomb cone of half-angle θ = atan μ at a contact, its edges and the inward normals n_ij of its
// faces (constraints (2)). Built in double: the pyramid is input data of every seed-004 test (so it lives in model/), and
// their exact evaluations and oracles take these doubles as exact rationals (float, exact and oracle see one
// pyramid; only the decision differs).
//
// Frame: unit normal n̂ (the normal scaled by a power of two, then divided by its length); t₁ = normalise(n̂ × a), a the coordinate axis with the smallest |n̂_k| (first on ties),
// t₂ = n̂ × t₁ — on a face whose normal is a coordinate axis the pyramid's sides are aligned with the face's
// coordinate axes, the orientation §4 recommends (it is the frame of algo/linearized_cone.hpp too).
// Edges e_k = n̂ + r (cos φ_k t₁ + sin φ_k t₂), φ_k = 2π(k + δ)/m, k = 0..m−1, with
//   inscribed:      r = μ            (edges on the cone: the pyramid lies inside the cone),
//   circumscribed:  r = μ / cos(π/m) (faces tangent to the cone: the pyramid contains it),
//   δ = 0 (aligned; default) or ½ (turned by half a side, the other orientation).
// Face j (between e_j and e_{j+1}) has the inward normal n_j = e_j × e_{j+1} (edges run counterclockwise about n̂).
#pragma once
#include <algorithm>
#include <array>
#include <string>
#include <cmath>
#include <vector>

#include "model/contacts.hpp"

namespace fcv::ponce {

using P3 = std::array<double, 3>;

struct PyramidSpec {
  int m = 4;                   // sides, 3…64
  bool circumscribed = false;  // inscribed (default) or circumscribed
  bool half_step = false;      // δ = ½
};

struct Pyramid {
  std::vector<P3> edges;    // m edges, counterclockwise about the normal
  std::vector<P3> normals;  // m inward face normals, n_j = e_j × e_{j+1}
};

inline P3 cross3(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The edges and faces of the pyramid with unit axis n and orthonormal tangents t1, t2.
inline Pyramid pyramid_with(const P3& n, const P3& t1, const P3& t2, double mu, const PyramidSpec& s) {
  const double pi = std::acos(-1.0);
  const double r = s.circumscribed ? mu / std::cos(pi / s.m) : mu;
  Pyramid p;
  for (int k = 0; k < s.m; ++k) {
    const double phi = 2.0 * pi * (k + (s.half_step ? 0.5 : 0.0)) / s.m;
    const double cs = std::cos(phi), sn = std::sin(phi);
    P3 e;
    for (int d = 0; d < 3; ++d) e[d] = n[d] + r * (cs * t1[d] + sn * t2[d]);
    p.edges.push_back(e);
  }
  for (int k = 0; k < s.m; ++k) p.normals.push_back(cross3(p.edges[k], p.edges[(k + 1) % s.m]));
  return p;
}

// The unit vector of v, after an exact scaling by a power of two (no overflow or underflow in |v|²).
inline P3 unit_of(const P3& v) {
  int ex = 0;
  std::frexp(std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])}), &ex);
  const P3 ns = {std::ldexp(v[0], -ex), std::ldexp(v[1], -ex), std::ldexp(v[2], -ex)};
  const double len = std::sqrt(ns[0] * ns[0] + ns[1] * ns[1] + ns[2] * ns[2]);
  return {ns[0] / len, ns[1] / len, ns[2] / len};
}

// The pyramid about the (inward) normal n with its first side direction along t (a face axis, §4): t₁ = the part of t
// orthogonal to n̂, normalised; t₂ = n̂ × t₁. Used by the regions of docs/ponce.md §Projection (faces of a mesh).
inline Pyramid pyramid_in_frame(const P3& n_in, const P3& t, double mu, const PyramidSpec& s) {
  const P3 n = unit_of(n_in);
  const double tn = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
  const P3 t1 = unit_of({t[0] - tn * n[0], t[1] - tn * n[1], t[2] - tn * n[2]});
  return pyramid_with(n, t1, cross3(n, t1), mu, s);
}

// "inscribed-4", "circumscribed-6", "inscribed-4-turned" (δ = ½): the reading's part of a method name.
inline std::string pyramid_label(const PyramidSpec& s) {
  return std::string(s.circumscribed ? "circumscribed-" : "inscribed-") + std::to_string(s.m) +
         (s.half_step ? "-turned" : "");
}

// Every edge finite (false only for μ near the largest double): exact evaluations refuse other pyramids.
inline bool finite_pyramid(const Pyramid& p) {
  for (const auto& e : p.edges)
    for (double x : e)
      if (!std::isfinite(x)) return false;
  return true;
}

inline Pyramid pyramid_of(const Contact& c, double mu, const PyramidSpec& s) {
  const P3 n = unit_of({c.n[0], c.n[1], c.n[2]});  // the same n̂ bit for bit wherever |n|² is in range
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(n[k]) < std::fabs(n[axis])) axis = k;
  P3 a = {0.0, 0.0, 0.0};
  a[axis] = 1.0;
  P3 t1 = cross3(n, a);
  const double l1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (auto& x : t1) x = x / l1;
  return pyramid_with(n, t1, cross3(n, t1), mu, s);
}

}  // namespace fcv::ponce
