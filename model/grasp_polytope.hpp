// model/grasp_polytope.hpp — seed 004 §3.1's system (2) for four faces of a mesh (docs/ponce.md §Projection): the
// polytope in R¹¹ of x₀ = (x₀, y₀, z₀) and the face parameters (a_i, b_i), for one internal/external pattern. It is
// the input of the projection algorithms (algo/ponce_projection.hpp), of their exact evaluation and of the
// projection oracles (cddlib, PPL), so it lives in model/: every tier sees one system. Built in the scalar T from
// the mesh's doubles and the double pyramid (model/friction_pyramid.hpp): exact for rationals, rounded in double.
//
// Face i: origin o_i (its first vertex), axes u_i = v₁ − v₀ and v_i = N_i × u_i (N_i the outward normal
// (v₁ − v₀) × (v₂ − v₀)); contact x_i = o_i + a_i u_i + b_i v_i. Rows A x + b ≤ 0 over x = (x₀, y₀, z₀, a₁, b₁, …,
// a₄, b₄): first the cone rows σ_i (x₀ − x_i)·n_ij ≥ 0 (n_ij the faces of the pyramid about −N_i with its first side
// along u_i), then the vertical face rows, one per polygon edge: the contact inside the face.
#pragma once
#include <array>
#include <vector>

#include "model/friction_pyramid.hpp"

namespace fcv::ponce {

template <class T>
struct Halfspace {
  std::vector<T> a;  // a·x + b ≤ 0
  T b;
};

// One face of a mesh, as doubles: its vertices, counter-clockwise seen from outside.
using FaceVertices = std::vector<P3>;

template <class T>
struct GraspPolytope {
  int d = 11, k = 3;
  std::vector<Halfspace<T>> rows;
  std::vector<char> vertical;  // per row
  int cone_rows = 0;           // the first cone_rows rows are the cone rows, the rest the face rows
};

template <class T>
std::array<T, 3> t3(const P3& v) {
  return {T(v[0]), T(v[1]), T(v[2])};
}
template <class T>
std::array<T, 3> sub3(const std::array<T, 3>& a, const std::array<T, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
std::array<T, 3> crs3(const std::array<T, 3>& a, const std::array<T, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
T dot3(const std::array<T, 3>& a, const std::array<T, 3>& b) {
  T s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return s;
}

// The polytope of constraints (2) for four faces, friction μ, pyramid spec and pattern (bit i: face i external).
template <class T>
GraspPolytope<T> grasp_polytope(const std::array<FaceVertices, 4>& faces, double mu, const PyramidSpec& spec,
                                int pattern) {
  GraspPolytope<T> P;
  std::vector<Halfspace<T>> face_rows;
  for (int i = 0; i < 4; ++i) {
    const FaceVertices& fv = faces[static_cast<std::size_t>(i)];
    const P3 ud = {fv[1][0] - fv[0][0], fv[1][1] - fv[0][1], fv[1][2] - fv[0][2]};
    const P3 wd = {fv[2][0] - fv[0][0], fv[2][1] - fv[0][1], fv[2][2] - fv[0][2]};
    const P3 Nd = cross3(ud, wd);
    const Pyramid pyr = pyramid_in_frame({-Nd[0], -Nd[1], -Nd[2]}, ud, mu, spec);
    const auto o = t3<T>(fv[0]);
    const auto u = sub3(t3<T>(fv[1]), o);
    const auto N = crs3(u, sub3(t3<T>(fv[2]), o));
    const auto v = crs3(N, u);
    const T s = (pattern >> i) & 1 ? T(-1) : T(1);
    for (std::size_t j = 0; j < pyr.edges.size(); ++j) {
      const auto nij = crs3(t3<T>(pyr.edges[j]), t3<T>(pyr.edges[(j + 1) % pyr.edges.size()]));
      Halfspace<T> h{std::vector<T>(11, T(0)), T(0)};
      for (int c = 0; c < 3; ++c) h.a[static_cast<std::size_t>(c)] = -s * nij[static_cast<std::size_t>(c)];
      h.a[static_cast<std::size_t>(3 + 2 * i)] = s * dot3(nij, u);
      h.a[static_cast<std::size_t>(4 + 2 * i)] = s * dot3(nij, v);
      h.b = s * dot3(nij, o);
      P.rows.push_back(h);
      P.vertical.push_back(0);
    }
    for (std::size_t j = 0; j < fv.size(); ++j) {
      const auto vj = t3<T>(fv[j]);
      const auto e = sub3(t3<T>(fv[(j + 1) % fv.size()]), vj);
      // inside: (e × (x − v_j))·N ≥ 0 with x − v_j = (o − v_j) + a u + b v
      Halfspace<T> h{std::vector<T>(11, T(0)), T(0)};
      h.a[static_cast<std::size_t>(3 + 2 * i)] = -dot3(crs3(e, u), N);
      h.a[static_cast<std::size_t>(4 + 2 * i)] = -dot3(crs3(e, v), N);
      h.b = -dot3(crs3(e, sub3(o, vj)), N);
      face_rows.push_back(h);
    }
  }
  P.cone_rows = static_cast<int>(P.rows.size());
  for (auto& h : face_rows) {
    P.rows.push_back(h);
    P.vertical.push_back(1);
  }
  return P;
}

}  // namespace fcv::ponce
