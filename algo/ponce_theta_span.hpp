// algo/ponce_theta_span.hpp — seed 004 §2.6 Definition 6 (θ-positive span of the four contact normals, condition
// (P3) of Proposition 3), written once for every scalar (docs/ponce.md §Definition 6).
// Contract: decides "the four friction cones θ-positively span R³" (not force closure: a property of the normals
// and μ only, judged by the oracle `ponce-thetaspan-oracle`).
//
// Pyramids, the literal reading (`theta_span_pyramid`): Def. 6 asks, for each triple of the cones and the fourth cone
// C_i, that −C_i lie in the interior of every trihedron cone(a, b, c), a, b, c taken in the three cones. For finite
// cones this is checked on generators: for every triple of edges (a, b, c), in index order, D = det(a, b, c) ≠ 0 and
// every x = −(edge of C_i) has det(x,b,c), det(a,x,c), det(a,b,x) of the sign of D (Cramer: x's coordinates in the
// basis a, b, c are positive). Checking generators is enough because each determinant is linear in each argument
// (docs/ponce.md gives the proof, and why the same sign of D on all edge triples follows). The sentence "C1, C2, C3
// lie in the interior of the same half-space" is implied by the rest (docs/ponce.md) and is not tested on its own.
//
// Round cones (`theta_span_round`): the procedure fcv derives (docs/ponce.md §Definition 6, with the proof sketch).
// Def. 6 holds iff (i) the normals positively span R³ (Lemma 1, cofactor signs) and (ii) for each triple j, k, l the
// three bands { h : |h·n̂_i| ≤ sin θ } have no common unit vector h (otherwise a plane through the origin meets the
// three cones and a trihedron degenerates). With Δ = det(n_j, n_k, n_l) ≠ 0 and c_j = n_k × n_l, c_k = n_l × n_j,
// c_l = n_j × n_k, the bands' intersection is the parallelepiped with vertices h_σ = s Σ σ_i |n_i| c_i / Δ,
// s = sin θ = μ/√(1+μ²); (ii) is  μ² |Σ σ_i |n_i| c_i|² < (1+μ²) Δ²  for the four sign vectors σ = (+, ±, ±).
// T needs +, −, ×, comparisons and sqrt (double; CORE::Expr for the exact evaluation).
#pragma once
#include <array>
#include <vector>

namespace fcv::ponce {

template <class T>
using V3 = std::array<T, 3>;

template <class T>
T det3(const V3<T>& a, const V3<T>& b, const V3<T>& c) {
  T x = b[1] * c[2] - b[2] * c[1];
  T y = b[2] * c[0] - b[0] * c[2];
  T z = b[0] * c[1] - b[1] * c[0];
  T s = a[0] * x + a[1] * y + a[2] * z;
  return s;
}

template <class T>
int sign_of(const T& x) {
  return x > T(0) ? 1 : (x < T(0) ? -1 : 0);
}

// Def. 6 on four finite cones (their edges), literally.
template <class T>
bool theta_span_pyramid(const std::array<std::vector<V3<T>>, 4>& e) {
  for (int i = 0; i < 4; ++i) {
    int o[3], k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) o[k++] = j;
    for (const auto& a : e[o[0]])
      for (const auto& b : e[o[1]])
        for (const auto& c : e[o[2]]) {
          const int d = sign_of(det3(a, b, c));
          if (d == 0) return false;
          for (const auto& y : e[i]) {
            const V3<T> x = {-y[0], -y[1], -y[2]};
            if (sign_of(det3(x, b, c)) != d || sign_of(det3(a, x, c)) != d || sign_of(det3(a, b, x)) != d) return false;
          }
        }
  }
  return true;
}

template <class T>
V3<T> cross_of(const V3<T>& a, const V3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Def. 6 on four round cones of half-angle atan μ about the normals n (any length), by fcv's procedure above.
template <class T>
bool theta_span_round(const std::array<V3<T>, 4>& n, const T& mu) {
  using std::sqrt;
  // (i) the axes positively span R³ (cofactor signs)
  const int s1 = sign_of(det3(n[1], n[2], n[3])), s2 = -sign_of(det3(n[0], n[2], n[3]));
  const int s3 = sign_of(det3(n[0], n[1], n[3])), s4 = -sign_of(det3(n[0], n[1], n[2]));
  if (s1 == 0 || s1 != s2 || s1 != s3 || s1 != s4) return false;
  const T mu2 = mu * mu;
  for (int i = 0; i < 4; ++i) {
    int o[3], k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) o[k++] = j;
    const V3<T>& nj = n[o[0]];
    const V3<T>& nk = n[o[1]];
    const V3<T>& nl = n[o[2]];
    const T delta = det3(nj, nk, nl);
    const V3<T> c[3] = {cross_of(nk, nl), cross_of(nl, nj), cross_of(nj, nk)};
    T len[3];
    for (int q = 0; q < 3; ++q) {
      const V3<T>& v = n[o[q]];
      len[q] = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
    const T rhs = (T(1) + mu2) * delta * delta;
    for (int sk = -1; sk <= 1; sk += 2)
      for (int sl = -1; sl <= 1; sl += 2) {
        V3<T> h;
        for (int d = 0; d < 3; ++d) h[d] = len[0] * c[0][d] + T(sk) * len[1] * c[1][d] + T(sl) * len[2] * c[2][d];
        const T lhs = mu2 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        if (!(lhs < rhs)) return false;
      }
  }
  return true;
}

}  // namespace fcv::ponce
