// algo/ponce_contour_perturbed.hpp — `ponce-projection-contour-perturbed` (fcv's variant of seed 004 §3.2.2 as
// implemented in §4.1.2; docs/ponce.md §Projection). Contract: the projection's facet set (exactly, when T is exact).
//
// §4.1 says the grasp polytopes "are not in general position" and that the authors "had to refine" both algorithms;
// it does not say how, and cites simulation of simplicity (its reference [9]). The printed tracking, which expands
// every (d−1)-subset of the rows tight at a vertex (algo/ponce_projection.hpp), cannot pass the tetrahedron's
// vertices for m ≥ 5: they have more than 20 tight rows. This reading perturbs the constants symbolically instead:
// row i becomes a_i·x + b_i ≤ ε^(1+π(i)) for an infinitesimal ε > 0 and a priority order π of the rows. The
// perturbed polytope P(ε) is simple, and it is walked by bases — sets of d rows with an invertible matrix — as the
// lexicographic simplex method walks it:
//   - a basis B is the vertex x_B(ε) = A_B⁻¹(−b_B + ε_B); it is feasible when every other row's slack, a polynomial
//     in ε, is lexicographically negative. π puts the rows of the first basis B₀ last, so B₀ is feasible;
//   - B₀ is d independent rows tight at the vertex that maximises a₁ (an LP); the lexicographic simplex method then
//     maximises a₁ over P(ε) from B₀ (Bland's rule on the leaving row), so its optimal basis is on the contour;
//   - leaving row i of B goes along r = −A_B⁻¹ e_i; the entering row is the lexicographically smallest ratio (unique:
//     P(ε) is simple), which gives the neighbour basis;
//   - at each basis, every 4-subset of its non-vertical rows is eliminated by the cofactor combination
//     (the corrected reading, as `-contour-corrected`) and the vertical rows are support planes too. The edge that
//     leaves row i lies on the contour when the other d − 1 rows contain a generating 4-subset or a vertical row,
//     as §4.1.2 tests it; only contour edges are followed.
// Final, as §4.1.2: a support plane is a facet when the projected vertices of P on it span 7 dimensions (the bases'
// unperturbed vertices x_B(0), told apart by their bit words of tight rows). Fig. 10(c)'s "vertices" are here the
// bases visited (the vertices of P(ε)), its "edges" the contour edges between them.
// Zero tests: exact in the exact tier; in double, EPS = 1e-6 relative to the row's size, as the other trackings.
#pragma once
#include <set>

#include "algo/ponce_projection.hpp"

namespace fcv::ponce {

template <class T>
ProjectionResult<T> project_contour_perturbed(const GraspPolytope<T>& P, const LpSolve<T>& lp11,
                                              std::uint64_t max_bases = 1000000) {
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionResult<T> res;
  const int d = P.d, k = P.k, n = static_cast<int>(P.rows.size());
  std::vector<T> scale;
  for (const auto& h : P.rows) scale.push_back(row_scale(h));
  auto tight_at = [&](const std::vector<T>& x) { return tight_rows(P, scale, x); };
  std::vector<T> obj(static_cast<std::size_t>(d), T(0));
  obj[static_cast<std::size_t>(k)] = T(1);
  const LpAnswer<T> start = lp11(P.rows, obj);
  if (start.status != LpAnswer<T>::Optimal || n > 64) {
    res.total_seconds = res.projection_seconds = seconds_since(t0);
    return res;
  }
  // B₀: d independent rows tight at the start, greedily by index (Gaussian elimination on their normals)
  std::vector<int> b0;
  {
    std::vector<std::vector<T>> echelon;
    std::vector<int> pivots;
    for (int i = 0; i < n && static_cast<int>(b0.size()) < d; ++i) {
      if (!is_zero(value_at(P.rows[static_cast<std::size_t>(i)], start.x), scale[static_cast<std::size_t>(i)])) continue;
      std::vector<T> v = P.rows[static_cast<std::size_t>(i)].a;
      for (std::size_t e = 0; e < echelon.size(); ++e) {
        const int c = pivots[e];
        const T f = v[static_cast<std::size_t>(c)] / echelon[e][static_cast<std::size_t>(c)];
        if (f == T(0)) continue;
        for (int cc = 0; cc < d; ++cc) v[static_cast<std::size_t>(cc)] = v[static_cast<std::size_t>(cc)] - f * echelon[e][static_cast<std::size_t>(cc)];
      }
      int best = -1;
      for (int c = 0; c < d; ++c)
        if (!is_zero(v[static_cast<std::size_t>(c)], scale[static_cast<std::size_t>(i)]) &&
            (best < 0 || abs_of(v[static_cast<std::size_t>(c)]) > abs_of(v[static_cast<std::size_t>(best)])))
          best = c;
      if (best < 0) continue;
      echelon.push_back(v);
      pivots.push_back(best);
      b0.push_back(i);
    }
  }
  if (static_cast<int>(b0.size()) < d) {  // the start is not a vertex (P is not full-dimensional)
    res.total_seconds = res.projection_seconds = seconds_since(t0);
    return res;
  }
  // π: the rows outside B₀ first (most significant), then B₀'s, each in index order; order[p] is the row at priority p
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
    if (std::find(b0.begin(), b0.end(), i) == b0.end()) order.push_back(i);
  for (int i : b0) order.push_back(i);

  struct Basis {
    std::vector<int> rows;               // sorted
    std::vector<std::vector<T>> inv;     // A_B⁻¹, inv[c][p]: column p belongs to rows[p]
    std::vector<T> x;                    // x_B(0)
    bool ok = false;
  };
  auto make = [&](std::uint64_t mask) {
    Basis B;
    for (int i = 0; i < n; ++i)
      if (mask >> i & 1) B.rows.push_back(i);
    // Gauss–Jordan on [A_B | I]
    std::vector<std::vector<T>> m(static_cast<std::size_t>(d), std::vector<T>(static_cast<std::size_t>(2 * d), T(0)));
    for (int r = 0; r < d; ++r) {
      for (int c = 0; c < d; ++c) m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = P.rows[static_cast<std::size_t>(B.rows[static_cast<std::size_t>(r)])].a[static_cast<std::size_t>(c)];
      m[static_cast<std::size_t>(r)][static_cast<std::size_t>(d + r)] = T(1);
    }
    for (int c = 0; c < d; ++c) {
      int best = c;
      for (int r = c + 1; r < d; ++r)
        if (abs_of(m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) > abs_of(m[static_cast<std::size_t>(best)][static_cast<std::size_t>(c)])) best = r;
      if (m[static_cast<std::size_t>(best)][static_cast<std::size_t>(c)] == T(0)) return B;
      std::swap(m[static_cast<std::size_t>(best)], m[static_cast<std::size_t>(c)]);
      const T p = m[static_cast<std::size_t>(c)][static_cast<std::size_t>(c)];
      for (auto& x : m[static_cast<std::size_t>(c)]) x = x / p;
      for (int r = 0; r < d; ++r) {
        if (r == c) continue;
        const T f = m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
        if (f == T(0)) continue;
        for (int cc = 0; cc < 2 * d; ++cc)
          m[static_cast<std::size_t>(r)][static_cast<std::size_t>(cc)] = m[static_cast<std::size_t>(r)][static_cast<std::size_t>(cc)] - f * m[static_cast<std::size_t>(c)][static_cast<std::size_t>(cc)];
      }
    }
    B.inv.assign(static_cast<std::size_t>(d), std::vector<T>(static_cast<std::size_t>(d)));
    for (int r = 0; r < d; ++r)
      for (int c = 0; c < d; ++c) B.inv[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = m[static_cast<std::size_t>(r)][static_cast<std::size_t>(d + c)];
    B.x.assign(static_cast<std::size_t>(d), T(0));
    for (int r = 0; r < d; ++r)
      for (int p = 0; p < d; ++p)
        B.x[static_cast<std::size_t>(r)] = B.x[static_cast<std::size_t>(r)] - B.inv[static_cast<std::size_t>(r)][static_cast<std::size_t>(p)] * P.rows[static_cast<std::size_t>(B.rows[static_cast<std::size_t>(p)])].b;
    B.ok = true;
    return B;
  };
  auto dot_column = [&](int j, const Basis& B, int p) {  // a_j · (A_B⁻¹ e_p)
    T s(0);
    for (int c = 0; c < d; ++c)
      s += P.rows[static_cast<std::size_t>(j)].a[static_cast<std::size_t>(c)] * B.inv[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
    return s;
  };
  auto mask_of = [](const std::vector<int>& rows) {
    std::uint64_t m = 0;
    for (int i : rows) m |= std::uint64_t(1) << i;
    return m;
  };
  // The neighbour of B leaving its p-th row: the lexicographic ratio test on the perturbed slacks. 0: unbounded.
  auto pivot = [&](const Basis& B, int p) -> std::uint64_t {
    // r = −A_B⁻¹ e_p: a_i·r = −1, the other basic rows 0
    const std::uint64_t bm = mask_of(B.rows);
    struct Cand {
      int j;
      T ar;
    };
    std::vector<Cand> cand;
    for (int j = 0; j < n; ++j) {
      if (bm >> j & 1) continue;
      const T s = -dot_column(j, B, p);
      if (s > T(0) && !is_zero(s, scale[static_cast<std::size_t>(j)])) cand.push_back({j, s});
    }
    if (cand.empty()) return 0;
    // term 0: the unperturbed ratio −(a_j·x_B + b_j)/(a_j·r); then, in priority order, the coefficient of ε^(1+π)
    auto term = [&](const Cand& c, int pos) -> T {
      if (pos < 0) return T(-value_at(P.rows[static_cast<std::size_t>(c.j)], B.x) / c.ar);
      const int row = order[static_cast<std::size_t>(pos)];
      if (row == c.j) return T(T(1) / c.ar);
      const auto it = std::find(B.rows.begin(), B.rows.end(), row);
      if (it == B.rows.end()) return T(0);
      return T(-dot_column(c.j, B, static_cast<int>(it - B.rows.begin())) / c.ar);
    };
    for (int pos = -1; pos < n && cand.size() > 1; ++pos) {
      std::vector<T> t;
      for (const auto& c : cand) t.push_back(term(c, pos));
      T lo = t[0];
      for (const auto& x : t)
        if (x < lo) lo = x;
      std::vector<Cand> keep;
      for (std::size_t q = 0; q < cand.size(); ++q)
        if (is_zero(T(t[q] - lo), T(1))) keep.push_back(cand[q]);
      cand = keep;
    }
    return (bm & ~(std::uint64_t(1) << B.rows[static_cast<std::size_t>(p)])) | (std::uint64_t(1) << cand[0].j);
  };
  // the lexicographic simplex method from B₀: maximise a₁ over P(ε), Bland's rule on the leaving row
  std::uint64_t cur = mask_of(b0);
  for (std::uint64_t steps = 0; steps < max_bases; ++steps) {
    const Basis B = make(cur);
    if (!B.ok) break;
    int leave = -1;
    for (int p = 0; p < d && leave < 0; ++p) {  // y_p = (A_B⁻ᵀ c)_p = inv[k][p]; moving off row p gains −y_p·(−1)
      const T y = B.inv[static_cast<std::size_t>(k)][static_cast<std::size_t>(p)];
      if (y < T(0) && !is_zero(y, T(1))) leave = p;
    }
    if (leave < 0) break;
    const std::uint64_t next = pivot(B, leave);
    if (next == 0) break;
    cur = next;
  }
  std::set<std::uint64_t> seen = {cur};
  std::vector<std::uint64_t> stack = {cur};
  std::map<std::uint64_t, std::vector<T>> vertex;  // tight bit word → x_B(0)
  std::map<std::vector<T>, Halfspace<T>> planes;
  std::set<std::pair<std::uint64_t, std::uint64_t>> edges;
  std::map<std::uint64_t, bool> generates;  // 4-subset → whether its cofactor combination is a support plane
  while (!stack.empty()) {
    const std::uint64_t bm = stack.back();
    stack.pop_back();
    const Basis B = make(bm);
    if (!B.ok) continue;
    const std::uint64_t tm = tight_at(B.x);
    vertex.emplace(tm, B.x);
    res.max_incident = std::max<std::uint64_t>(res.max_incident, static_cast<std::uint64_t>(__builtin_popcountll(tm)));
    // each 4-subset is eliminated once, however many bases contain it
    const std::vector<std::uint64_t> gen =
        generating_sets(P, B.rows, planes, res.combinations, [&](const int (&ix)[4], Halfspace<T>& h) {
          const std::uint64_t sm = mask_of({ix[0], ix[1], ix[2], ix[3]});
          if (const auto it = generates.find(sm); it != generates.end()) return it->second;  // h left empty: known
          std::vector<Halfspace<T>> t;
          for (int x : ix) t.push_back(P.rows[static_cast<std::size_t>(x)]);
          const bool ok = eliminate_cofactors(t, h);
          generates.emplace(sm, ok);
          return ok;
        });
    for (int p = 0; p < d; ++p) {
      const std::uint64_t rest = bm & ~(std::uint64_t(1) << B.rows[static_cast<std::size_t>(p)]);
      bool contour = false;
      for (auto g : gen) contour = contour || (g & rest) == g;
      if (!contour) continue;
      ++res.edge_candidates;
      const std::uint64_t nb = pivot(B, p);
      if (nb == 0) continue;
      edges.insert({std::min(bm, nb), std::max(bm, nb)});
      if (seen.insert(nb).second) {
        if (seen.size() > max_bases) {
          ++res.skipped_vertices;  // the budget of bases is spent: the walk stops here
          stack.clear();
          break;
        }
        stack.push_back(nb);
      }
    }
  }
  res.vertices = seen.size();
  res.edges = edges.size();
  contour_final(planes, vertex, d, k, t0, res);
  return res;
}

}  // namespace fcv::ponce
