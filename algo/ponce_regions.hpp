// algo/ponce_regions.hpp — seed 004 §3.3 (docs/ponce.md §Independent contact regions): the maximal independent
// contact regions of one face quadruple and pattern, as the paper's linear program over the projected polytope (2'),
// written once for every scalar, the LP solver a parameter.
//
// Variables (18): a_i⁻, a_i⁺, b_i⁻, b_i⁺ for i = 1..4 (indices 4(i−1) + 0..3), u (16), v (17). Constraints:
//   (2') written at each of the 256 vertices of the box Π [a_i⁻, a_i⁺] × [b_i⁻, b_i⁺]: a facet involving the face
//        parameters S is written once per choice of ends of the variables in S (2^|S| rows, not 256: §4.2's
//        "since most of the constraints do not involve all of the face variables"), duplicates removed;
//   (5)  u ≥ 0, u ≤ a_i⁺ − a_i⁻, u ≤ b_i⁺ − b_i⁻;
//   (6)  v ≥ ±(x_c − x_p), ±(y_c − y_p), ±(z_c − z_p), g_c the mean of the four contacts at the rectangles' centres
//        x_i = o_i + ½(a_i⁻ + a_i⁺) u_i + ½(b_i⁻ + b_i⁺) v_i, g_p the object's centre of mass;
// objective max w_u u − w_v v (w_u = w_v = ½ by default). Returned: the optimum (the rank of the quadruple) and the
// box. The box is then checked against the unprojected constraints (2) by the caller (every vertex a feasible grasp).
#pragma once
#include <array>
#include <set>
#include <vector>

#include "algo/ponce_projection.hpp"

namespace fcv::ponce {

template <class T>
struct FaceFrame {
  std::array<T, 3> o, u, v;  // contact x = o + a u + b v (model/grasp_polytope.hpp's axes)
};

template <class T>
std::array<FaceFrame<T>, 4> face_frames(const std::array<FaceVertices, 4>& faces) {
  std::array<FaceFrame<T>, 4> f;
  for (int i = 0; i < 4; ++i) {
    const FaceVertices& fv = faces[static_cast<std::size_t>(i)];
    f[static_cast<std::size_t>(i)].o = t3<T>(fv[0]);
    f[static_cast<std::size_t>(i)].u = sub3(t3<T>(fv[1]), f[static_cast<std::size_t>(i)].o);
    const auto N = crs3(f[static_cast<std::size_t>(i)].u, sub3(t3<T>(fv[2]), f[static_cast<std::size_t>(i)].o));
    f[static_cast<std::size_t>(i)].v = crs3(N, f[static_cast<std::size_t>(i)].u);
  }
  return f;
}

template <class T>
struct RegionLp {
  std::vector<Halfspace<T>> rows;  // over the 18 variables
  std::size_t box_rows = 0;        // rows from (2') (Table 1 "Final Convex Size")
};

template <class T>
RegionLp<T> region_lp(const std::vector<Halfspace<T>>& facets, const std::array<FaceFrame<T>, 4>& fr,
                      const std::array<T, 3>& gp) {
  RegionLp<T> lp;
  std::set<std::vector<T>> seen;
  for (const auto& h : facets) {
    std::vector<int> S;
    for (int j = 0; j < 8; ++j)
      if (h.a[static_cast<std::size_t>(j)] != T(0)) S.push_back(j);
    for (std::uint32_t ends = 0; ends < (1u << S.size()); ++ends) {
      Halfspace<T> r{std::vector<T>(18, T(0)), h.b};
      for (std::size_t s = 0; s < S.size(); ++s) {
        const int j = S[s];  // face parameter j: face j/2, a (even) or b (odd)
        const int var = 4 * (j / 2) + 2 * (j % 2) + ((ends >> s) & 1);
        r.a[static_cast<std::size_t>(var)] = h.a[static_cast<std::size_t>(j)];
      }
      if (seen.insert(canonical(r)).second) lp.rows.push_back(r);
    }
  }
  lp.box_rows = lp.rows.size();
  auto row = [&](std::vector<std::pair<int, T>> terms, T b) {
    Halfspace<T> r{std::vector<T>(18, T(0)), b};
    for (auto& [k, c] : terms) r.a[static_cast<std::size_t>(k)] = r.a[static_cast<std::size_t>(k)] + c;
    lp.rows.push_back(r);
  };
  row({{16, T(-1)}}, T(0));  // u ≥ 0
  for (int i = 0; i < 4; ++i) {
    row({{16, T(1)}, {4 * i + 1, T(-1)}, {4 * i, T(1)}}, T(0));      // u ≤ a⁺ − a⁻
    row({{16, T(1)}, {4 * i + 3, T(-1)}, {4 * i + 2, T(1)}}, T(0));  // u ≤ b⁺ − b⁻
  }
  // g_c − g_p = ¼ Σ (o_i + ½(a⁻+a⁺) u_i + ½(b⁻+b⁺) v_i) − g_p, per coordinate: const + Σ coef·var
  for (int d = 0; d < 3; ++d) {
    std::vector<std::pair<int, T>> t;
    T c = -gp[static_cast<std::size_t>(d)];
    for (int i = 0; i < 4; ++i) {
      const auto& f = fr[static_cast<std::size_t>(i)];
      c = c + f.o[static_cast<std::size_t>(d)] / T(4);
      t.push_back({4 * i, f.u[static_cast<std::size_t>(d)] / T(8)});
      t.push_back({4 * i + 1, f.u[static_cast<std::size_t>(d)] / T(8)});
      t.push_back({4 * i + 2, f.v[static_cast<std::size_t>(d)] / T(8)});
      t.push_back({4 * i + 3, f.v[static_cast<std::size_t>(d)] / T(8)});
    }
    for (int s = -1; s <= 1; s += 2) {  // v ≥ s·(g_c − g_p)  ⇔  s·(…) − v ≤ 0
      std::vector<std::pair<int, T>> ts;
      for (auto& [k, x] : t) ts.push_back({k, T(s) * x});
      ts.push_back({17, T(-1)});
      row(ts, T(s) * c);
    }
  }
  return lp;
}

// The objective w_u u − w_v v.
template <class T>
std::vector<T> region_objective(const T& wu, const T& wv) {
  std::vector<T> c(18, T(0));
  c[16] = wu;
  c[17] = -wv;
  return c;
}

}  // namespace fcv::ponce
