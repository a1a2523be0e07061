// algo/ponce_projection.hpp — seed 004 §3.1–§3.2 and §4.1 (docs/ponce.md §Projection): the concurrent-grasp polytope
// of four faces in R¹¹ (x₀ and the face parameters a_i, b_i, constraints (2) for one internal/external pattern) and
// its projection onto the eight face parameters, by both algorithms of the paper, written once for every scalar
// (double for the faithful float runs, GMP rationals for their exact evaluation), the linear programs a parameter.
//
// Polytope: P = { x : A_i x + b_i ≤ 0 } of model/grasp_polytope.hpp, x = (x₀, y₀, z₀, a₁, b₁, …, a₄, b₄) (the
// eliminated variables first, as §3.2 puts them); cone rows non-vertical, face rows vertical.
//
// Gaussian elimination (§3.2.1 with §4.1.1's refinements):
//   step 1 — only the non-vertical rows are combined (vertical rows are added to the projection from the outset);
//     for each 4-tuple, x₀, y₀, z₀ are eliminated one by one, "checking each time that one of the coefficients of the
//     leading variable has a sign different from all the other ones" (the first such row is the pivot; every other
//     row r becomes |A_l|·r + |A_r|·l). A tuple whose column is all zero, or whose result has no face-parameter
//     coefficient, yields nothing. `corrected` (fcv's variant) takes instead the unique nonnegative combination of the
//     four rows that cancels x₀ (the signed 3×3 cofactors), which the stepwise sign rule misses when a column has two
//     signs twice (+, +, −, −);
//   step 2 — a candidate is kept when its maximum over P is not negative ("reject the hyper-planes lying at a strictly
//     negative distance"): the output;
//   final — candidates that only touch the projection along a lower-dimensional face are removed: after removing
//     duplicates, a candidate is kept when its maximum over the region of the other kept candidates and the vertical
//     rows is positive (§4.1.1: "reject hyper-planes such that the distance found is negative or zero").
// Contour tracking (§3.2.2 as implemented in §4.1.2): a vertex extremal in a_1 (an LP) starts a stack; at each vertex
//   v with incident rows H_v, every 4-subset of its non-vertical rows is eliminated as in step 1 (a nonnegative
//   combination of rows tight at v: a support plane through v), and the vertical rows of H_v are support planes too;
//   every 10-subset of H_v that contains a generating 4-subset or a vertical row spans an edge of the apparent contour
//   when its direction r (the null vector of the ten rows) keeps every row of H_v feasible; the ray from v along r is
//   shot against every row, and the vertex at its end (incident rows: the ten, the rows still tight along r, and the
//   rows of minimal ratio; bit words identify vertices, as §4.1 does) is pushed when new. Final: a support plane is a
//   facet when the projected vertices on it span 7 dimensions (§4.1.2). `corrected` (fcv's variant) eliminates each
//   4-subset by the cofactor combination, as the corrected Gaussian elimination does: the faithful tracking inherits
//   the sign rule for its support planes and its generating subsets, so it misses facets and contour edges.
// Zero tests: exact in the exact tier; in double, the paper's one tolerance EPS = 1e-6 (relative to the row's size)
// for "tight" and for pivots, the only one the paper gives.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <vector>

#include <chrono>

#include "model/grasp_polytope.hpp"

namespace fcv::ponce {

enum class ProjectionAlgorithm { Gauss, GaussCorrected, Contour, ContourCorrected, ContourPerturbed };
inline const char* projection_name(ProjectionAlgorithm a) {
  switch (a) {
    case ProjectionAlgorithm::Gauss: return "gauss";
    case ProjectionAlgorithm::GaussCorrected: return "gauss-corrected";
    case ProjectionAlgorithm::Contour: return "contour";
    case ProjectionAlgorithm::ContourCorrected: return "contour-corrected";
    case ProjectionAlgorithm::ContourPerturbed: return "contour-perturbed";  // algo/ponce_contour_perturbed.hpp
  }
  return "?";
}

template <class T>
T zero_tol(const T&) {
  return T(0);
}
inline double zero_tol(const double& scale) { return 1e-6 * scale; }

template <class T>
bool is_zero(const T& x, const T& scale) {
  using std::abs;
  return abs(x) <= zero_tol(scale);
}

template <class T>
T abs_of(const T& x) {
  return x < T(0) ? T(-x) : x;
}

// The size of a row (largest |coefficient|), for the float tolerance.
template <class T>
T row_scale(const Halfspace<T>& h) {
  T m = abs_of(h.b);
  for (const auto& x : h.a)
    if (abs_of(x) > m) m = abs_of(x);
  return m;
}

// The 8-dimensional part of a row whose first k coefficients vanish.
template <class T>
Halfspace<T> drop_first(const Halfspace<T>& h, int k) {
  return Halfspace<T>{std::vector<T>(h.a.begin() + k, h.a.end()), h.b};
}

// Step 1 on one 4-tuple, as printed (stepwise, the sign rule). False: the tuple yields nothing.
template <class T>
bool eliminate_stepwise(std::vector<Halfspace<T>> rows, int k, Halfspace<T>& out) {
  for (int var = 0; var < k; ++var) {
    const std::size_t n = rows.size();
    int l = -1;
    bool all_zero = true;
    for (std::size_t r = 0; r < n; ++r)
      if (rows[r].a[static_cast<std::size_t>(var)] != T(0)) all_zero = false;
    if (all_zero) return false;
    for (std::size_t c = 0; c < n && l < 0; ++c) {
      const T& ac = rows[c].a[static_cast<std::size_t>(var)];
      if (ac == T(0)) continue;
      bool ok = true;
      for (std::size_t r = 0; r < n && ok; ++r)
        if (r != c && ac * rows[r].a[static_cast<std::size_t>(var)] > T(0)) ok = false;
      if (ok) l = static_cast<int>(c);
    }
    if (l < 0) return false;
    const Halfspace<T> piv = rows[static_cast<std::size_t>(l)];
    const T al = abs_of(piv.a[static_cast<std::size_t>(var)]);
    std::vector<Halfspace<T>> next;
    for (std::size_t r = 0; r < n; ++r) {
      if (static_cast<int>(r) == l) continue;
      const T ar = abs_of(rows[r].a[static_cast<std::size_t>(var)]);
      Halfspace<T> h{std::vector<T>(rows[r].a.size()), T(0)};
      for (std::size_t c = 0; c < h.a.size(); ++c) h.a[c] = al * rows[r].a[c] + ar * piv.a[c];
      h.a[static_cast<std::size_t>(var)] = T(0);
      h.b = al * rows[r].b + ar * piv.b;
      next.push_back(h);
    }
    rows = next;
  }
  out = drop_first(rows[0], k);
  for (const auto& x : out.a)
    if (x != T(0)) return true;
  return false;
}

template <class T>
T det3x3(const T m[3][3]) {
  T s = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return s;
}

// fcv's corrected step 1 (k = 3): the nonnegative cofactor combination of four rows that cancels x₀.
template <class T>
bool eliminate_cofactors(const std::vector<Halfspace<T>>& rows, Halfspace<T>& out) {
  T lam[4];
  for (int i = 0; i < 4; ++i) {
    T m[3][3];
    int r = 0;
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      for (int c = 0; c < 3; ++c) m[r][c] = rows[static_cast<std::size_t>(j)].a[static_cast<std::size_t>(c)];
      ++r;
    }
    lam[i] = (i % 2 == 0 ? T(1) : T(-1)) * det3x3(m);
  }
  bool pos = true, neg = true, any = false;
  for (auto& l : lam) {
    if (l < T(0)) pos = false;
    if (l > T(0)) neg = false;
    if (l != T(0)) any = true;
  }
  if (!any || (!pos && !neg)) return false;
  if (neg)
    for (auto& l : lam) l = -l;
  Halfspace<T> h{std::vector<T>(rows[0].a.size(), T(0)), T(0)};
  for (int i = 0; i < 4; ++i) {
    for (std::size_t c = 0; c < h.a.size(); ++c) h.a[c] = h.a[c] + lam[i] * rows[static_cast<std::size_t>(i)].a[c];
    h.b = h.b + lam[i] * rows[static_cast<std::size_t>(i)].b;
  }
  for (int c = 0; c < 3; ++c) h.a[static_cast<std::size_t>(c)] = T(0);  // exactly cancelled (rounded in double)
  out = drop_first(h, 3);
  for (const auto& x : out.a)
    if (x != T(0)) return true;
  return false;
}

// The canonical form of a half-space for identity: divided by its largest |coefficient| (double: then compared bit
// for bit; exact: a canonical rational vector).
template <class T>
std::vector<T> canonical(const Halfspace<T>& h) {
  T m(0);
  for (const auto& x : h.a)
    if (abs_of(x) > m) m = abs_of(x);
  std::vector<T> c;
  for (const auto& x : h.a) c.push_back(x / m);
  c.push_back(h.b / m);
  return c;
}

// Linear programs: maximise c·x over { A_i x + b_i ≤ 0 }, x free (dimension n). Status and optimum.
template <class T>
struct LpAnswer {
  enum Status { Optimal, Unbounded, Infeasible } status = Infeasible;
  T value = T(0);
  std::vector<T> x;
};
template <class T>
using LpSolve = std::function<LpAnswer<T>(const std::vector<Halfspace<T>>& rows, const std::vector<T>& c)>;

template <class T>
struct ProjectionResult {
  std::vector<Halfspace<T>> output;  // support half-spaces (Fig. 10 "Output Size")
  std::vector<Halfspace<T>> facets;  // after removing the degenerate ones ("Final Size"), vertical rows included
  std::uint64_t combinations = 0;    // "Combinations Checked"
  std::uint64_t vertices = 0, edges = 0;
  std::uint64_t skipped_vertices = 0;  // contour tracking: vertices with more incident rows than the budget
  std::uint64_t edge_candidates = 0;   // contour tracking: (d−1)-subsets whose direction was computed
  std::uint64_t max_incident = 0;      // contour tracking: the most incident rows at a vertex
  double projection_seconds = 0, total_seconds = 0;
};

template <class T>
T value_at(const Halfspace<T>& h, const std::vector<T>& x) {
  T s = h.b;
  for (std::size_t c = 0; c < h.a.size(); ++c) s = s + h.a[c] * x[c];
  return s;
}

// Removes duplicates (canonical forms), keeping the first of each.
template <class T>
std::vector<Halfspace<T>> distinct(const std::vector<Halfspace<T>>& hs) {
  std::set<std::vector<T>> seen;
  std::vector<Halfspace<T>> out;
  for (const auto& h : hs)
    if (seen.insert(canonical(h)).second) out.push_back(h);
  return out;
}

// §4.1.1's final step: a candidate is a facet when it is violated somewhere in the region of the others.
template <class T>
std::vector<Halfspace<T>> irredundant(const std::vector<Halfspace<T>>& cand, const LpSolve<T>& lp) {
  const std::vector<Halfspace<T>> d = distinct(cand);
  std::vector<Halfspace<T>> out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::vector<Halfspace<T>> others;
    for (std::size_t j = 0; j < d.size(); ++j)
      if (j != i) others.push_back(d[j]);
    std::vector<T> c = d[i].a;
    const LpAnswer<T> r = lp(others, c);
    if (r.status == LpAnswer<T>::Unbounded || (r.status == LpAnswer<T>::Optimal && r.value + d[i].b > T(0)))
      out.push_back(d[i]);
  }
  return out;
}

template <class Clock>
double seconds_since(const Clock& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
using FinalStep = std::function<std::vector<Halfspace<T>>(const std::vector<Halfspace<T>>& candidates)>;

// Gaussian elimination (both steps and the final one). lp11: LPs over P (11 variables); lp8: over 8 variables;
// final_step, when given, replaces `irredundant(·, lp8)` by a procedure that decides the same predicate.
template <class T>
ProjectionResult<T> project_gaussian(const GraspPolytope<T>& P, bool corrected, const LpSolve<T>& lp11,
                                     const LpSolve<T>& lp8, const FinalStep<T>& final_step = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionResult<T> res;
  std::vector<Halfspace<T>> cand;
  const int nc = P.cone_rows;
  for (int i = 0; i < nc; ++i)
    for (int j = i + 1; j < nc; ++j)
      for (int k = j + 1; k < nc; ++k)
        for (int l = k + 1; l < nc; ++l) {
          ++res.combinations;
          const std::vector<Halfspace<T>> t = {P.rows[static_cast<std::size_t>(i)], P.rows[static_cast<std::size_t>(j)],
                                               P.rows[static_cast<std::size_t>(k)], P.rows[static_cast<std::size_t>(l)]};
          Halfspace<T> h;
          if (corrected ? eliminate_cofactors(t, h) : eliminate_stepwise(t, P.k, h)) cand.push_back(h);
        }
  res.projection_seconds = seconds_since(t0);
  // step 2: keep the candidates whose maximum over P is not negative
  for (const auto& h : cand) {
    std::vector<T> c(3, T(0));
    c.insert(c.end(), h.a.begin(), h.a.end());
    const LpAnswer<T> r = lp11(P.rows, c);
    if (r.status == LpAnswer<T>::Unbounded || (r.status == LpAnswer<T>::Optimal && !(r.value + h.b < T(0))))
      res.output.push_back(h);
  }
  std::vector<Halfspace<T>> all = res.output;
  for (std::size_t r = 0; r < P.rows.size(); ++r)
    if (P.vertical[r]) all.push_back(drop_first(P.rows[r], P.k));
  res.facets = final_step ? final_step(all) : irredundant(all, lp8);
  res.total_seconds = seconds_since(t0);
  return res;
}

// Null vector of rows S (|S| = d − 1) of P: Gaussian elimination with partial pivoting. False: rank < d − 1.
template <class T>
bool null_direction(const GraspPolytope<T>& P, const std::vector<int>& S, std::vector<T>& r) {
  const int d = P.d, n = static_cast<int>(S.size());
  std::vector<std::vector<T>> m;
  for (int i : S) m.push_back(P.rows[static_cast<std::size_t>(i)].a);
  std::vector<int> pivcol;
  int row = 0;
  for (int col = 0; col < d && row < n; ++col) {
    int best = row;
    for (int i = row + 1; i < n; ++i)
      if (abs_of(m[static_cast<std::size_t>(i)][static_cast<std::size_t>(col)]) >
          abs_of(m[static_cast<std::size_t>(best)][static_cast<std::size_t>(col)]))
        best = i;
    T scale(0);
    for (const auto& x : m[static_cast<std::size_t>(best)]) scale = std::max(scale, abs_of(x));
    if (is_zero(m[static_cast<std::size_t>(best)][static_cast<std::size_t>(col)], scale)) continue;
    std::swap(m[static_cast<std::size_t>(best)], m[static_cast<std::size_t>(row)]);
    for (int i = 0; i < n; ++i) {
      if (i == row) continue;
      const T f = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(col)] /
                  m[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)];
      if (f == T(0)) continue;
      for (int c = 0; c < d; ++c)
        m[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] =
            m[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] - f * m[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)];
    }
    pivcol.push_back(col);
    ++row;
  }
  if (row < n) return false;
  int freec = -1;
  for (int c = 0; c < d && freec < 0; ++c)
    if (std::find(pivcol.begin(), pivcol.end(), c) == pivcol.end()) freec = c;
  r.assign(static_cast<std::size_t>(d), T(0));
  r[static_cast<std::size_t>(freec)] = T(1);
  for (int i = 0; i < n; ++i)
    r[static_cast<std::size_t>(pivcol[static_cast<std::size_t>(i)])] =
        -m[static_cast<std::size_t>(i)][static_cast<std::size_t>(freec)] /
        m[static_cast<std::size_t>(i)][static_cast<std::size_t>(pivcol[static_cast<std::size_t>(i)])];
  return true;
}

// Affine rank of points (Gaussian elimination on differences).
template <class T>
int affine_rank(const std::vector<std::vector<T>>& pts) {
  if (pts.size() < 2) return 0;
  std::vector<std::vector<T>> m;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    std::vector<T> r;
    for (std::size_t c = 0; c < pts[0].size(); ++c) r.push_back(pts[i][c] - pts[0][c]);
    m.push_back(r);
  }
  int rank = 0;
  const std::size_t cols = pts[0].size();
  for (std::size_t col = 0; col < cols && static_cast<std::size_t>(rank) < m.size(); ++col) {
    std::size_t best = static_cast<std::size_t>(rank);
    for (std::size_t i = best + 1; i < m.size(); ++i)
      if (abs_of(m[i][col]) > abs_of(m[best][col])) best = i;
    T scale(0);
    for (const auto& x : m[best]) scale = std::max(scale, abs_of(x));
    if (scale == T(0) || is_zero(m[best][col], scale)) continue;
    std::swap(m[best], m[static_cast<std::size_t>(rank)]);
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (i == static_cast<std::size_t>(rank)) continue;
      const T f = m[i][col] / m[static_cast<std::size_t>(rank)][col];
      if (f == T(0)) continue;
      for (std::size_t c = 0; c < cols; ++c) m[i][c] = m[i][c] - f * m[static_cast<std::size_t>(rank)][c];
    }
    ++rank;
  }
  return rank;
}

// The rows of P tight at x (EPS relative to each row's size, `scale`), as a bit word: a vertex's identity (§4.1).
template <class T>
std::uint64_t tight_rows(const GraspPolytope<T>& P, const std::vector<T>& scale, const std::vector<T>& x) {
  std::uint64_t m = 0;
  for (std::size_t i = 0; i < P.rows.size(); ++i)
    if (is_zero(value_at(P.rows[i], x), scale[i])) m |= std::uint64_t(1) << i;
  return m;
}

// The support planes through a vertex or basis with rows H (§4.1.2): its vertical rows, and each 4-subset of its
// non-vertical rows that `eliminate(ix, h)` turns into a plane h (added to `planes`). Returns the generating sets as
// bit masks (a vertical row alone, or the four rows); `combos` counts the 4-subsets.
template <class T, class Eliminate>
std::vector<std::uint64_t> generating_sets(const GraspPolytope<T>& P, const std::vector<int>& H,
                                           std::map<std::vector<T>, Halfspace<T>>& planes, std::uint64_t& combos,
                                           const Eliminate& eliminate) {
  std::vector<std::uint64_t> gen;
  std::vector<int> nv;
  for (int i : H)
    if (!P.vertical[static_cast<std::size_t>(i)]) nv.push_back(i);
    else {
      const Halfspace<T> h = drop_first(P.rows[static_cast<std::size_t>(i)], P.k);
      planes.emplace(canonical(h), h);
      gen.push_back(std::uint64_t(1) << i);
    }
  const int q = static_cast<int>(nv.size());
  for (int a = 0; a < q; ++a)
    for (int b = a + 1; b < q; ++b)
      for (int e = b + 1; e < q; ++e)
        for (int f = e + 1; f < q; ++f) {
          ++combos;
          const int ix[4] = {nv[static_cast<std::size_t>(a)], nv[static_cast<std::size_t>(b)], nv[static_cast<std::size_t>(e)],
                             nv[static_cast<std::size_t>(f)]};
          Halfspace<T> h;
          if (!eliminate(ix, h)) continue;
          if (!h.a.empty()) planes.emplace(canonical(h), h);
          std::uint64_t m = 0;
          for (int x : ix) m |= std::uint64_t(1) << x;
          gen.push_back(m);
        }
  return gen;
}

// The contour trackings' output and final step (§4.1.2): the support planes found, and among them the facets, those
// on which the projected vertices of P span 7 dimensions.
template <class T>
void contour_final(const std::map<std::vector<T>, Halfspace<T>>& planes, const std::map<std::uint64_t, std::vector<T>>& vertex,
                   int d, int k, std::chrono::steady_clock::time_point t0, ProjectionResult<T>& res) {
  for (const auto& [key, h] : planes) res.output.push_back(h);
  res.projection_seconds = seconds_since(t0);
  std::vector<std::vector<T>> proj;
  for (const auto& [m, x] : vertex) proj.push_back(std::vector<T>(x.begin() + k, x.end()));
  for (const auto& h : res.output) {
    const T sc = row_scale(h);
    std::vector<std::vector<T>> on;
    for (const auto& y : proj)
      if (is_zero(value_at(h, y), sc)) on.push_back(y);
    if (affine_rank(on) >= d - k - 1) res.facets.push_back(h);
  }
  res.total_seconds = seconds_since(t0);
}

// Contour tracking. lp11 finds the start vertex. max_incident: vertices with more incident rows are not expanded
// (counted in skipped_vertices; C(p, 10) subsets each).
template <class T>
ProjectionResult<T> project_contour(const GraspPolytope<T>& P, const LpSolve<T>& lp11, bool corrected = false,
                                    int max_incident = 20) {
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionResult<T> res;
  const int d = P.d, k = P.k, n = static_cast<int>(P.rows.size());
  std::vector<T> scale;
  for (const auto& h : P.rows) scale.push_back(row_scale(h));
  auto tight_at = [&](const std::vector<T>& x) { return tight_rows(P, scale, x); };
  std::vector<T> c(static_cast<std::size_t>(d), T(0));
  c[static_cast<std::size_t>(k)] = T(1);
  const LpAnswer<T> start = lp11(P.rows, c);
  if (start.status != LpAnswer<T>::Optimal) {
    res.total_seconds = res.projection_seconds = seconds_since(t0);
    return res;
  }
  std::map<std::uint64_t, std::vector<T>> vertex;  // bit word → coordinates
  std::vector<std::uint64_t> stack = {tight_at(start.x)};
  vertex[stack[0]] = start.x;
  std::map<std::vector<T>, Halfspace<T>> planes;  // canonical → support half-space (8D)
  std::set<std::pair<std::uint64_t, std::uint64_t>> edges;
  std::set<std::uint64_t> done;
  while (!stack.empty()) {
    const std::uint64_t vm = stack.back();
    stack.pop_back();
    if (!done.insert(vm).second) continue;
    const std::vector<T> v = vertex[vm];
    std::vector<int> H;
    for (int i = 0; i < n; ++i)
      if (vm >> i & 1) H.push_back(i);
    res.max_incident = std::max<std::uint64_t>(res.max_incident, H.size());
    if (static_cast<int>(H.size()) > max_incident) {
      ++res.skipped_vertices;
      continue;
    }
    const std::vector<std::uint64_t> gen =
        generating_sets(P, H, planes, res.combinations, [&](const int (&ix)[4], Halfspace<T>& h) {
          std::vector<Halfspace<T>> t;
          for (int x : ix) t.push_back(P.rows[static_cast<std::size_t>(x)]);
          return corrected ? eliminate_cofactors(t, h) : eliminate_stepwise(t, k, h);
        });
    // every (d − 1)-subset of H containing a generator spans a contour edge when its direction is feasible
    const int p = static_cast<int>(H.size());
    std::vector<int> sel(static_cast<std::size_t>(d - 1));
    std::function<void(int, int)> rec = [&](int from, int depth) {
      if (depth == d - 1) {
        std::uint64_t sm = 0;
        for (int x : sel) sm |= std::uint64_t(1) << x;
        bool contour = false;
        for (auto g : gen)
          if ((g & sm) == g) contour = true;
        if (!contour) return;
        std::vector<T> r;
        ++res.edge_candidates;
        if (!null_direction(P, sel, r)) return;
        for (int sgn = 0; sgn < 2; ++sgn) {
          bool ok = true;
          for (int i : H) {
            T s(0);
            for (int cc = 0; cc < d; ++cc)
              s = s + P.rows[static_cast<std::size_t>(i)].a[static_cast<std::size_t>(cc)] * r[static_cast<std::size_t>(cc)];
            if (s > T(0) && !is_zero(s, scale[static_cast<std::size_t>(i)])) ok = false;
          }
          if (ok) {
            // shoot the ray
            bool hit = false;
            T tmin(0);
            std::uint64_t ties = 0, along = 0;
            for (int i = 0; i < n; ++i) {
              T s(0);
              for (int cc = 0; cc < d; ++cc)
                s = s + P.rows[static_cast<std::size_t>(i)].a[static_cast<std::size_t>(cc)] * r[static_cast<std::size_t>(cc)];
              if ((vm >> i & 1) && is_zero(s, scale[static_cast<std::size_t>(i)])) along |= std::uint64_t(1) << i;
              if ((vm >> i & 1) || !(s > T(0))) continue;
              const T t = -value_at(P.rows[static_cast<std::size_t>(i)], v) / s;
              if (!hit || t < tmin) tmin = t, hit = true, ties = std::uint64_t(1) << i;
              else if (t == tmin) ties |= std::uint64_t(1) << i;
            }
            if (hit && tmin > T(0)) {
              std::vector<T> w(static_cast<std::size_t>(d));
              for (int cc = 0; cc < d; ++cc) w[static_cast<std::size_t>(cc)] = v[static_cast<std::size_t>(cc)] + tmin * r[static_cast<std::size_t>(cc)];
              const std::uint64_t wm = (sm | along | ties) | tight_at(w);
              edges.insert({std::min(vm, wm), std::max(vm, wm)});
              if (!vertex.count(wm)) {
                vertex[wm] = w;
                stack.push_back(wm);
              }
            }
            return;
          }
          for (auto& x : r) x = -x;
        }
        return;
      }
      for (int i = from; i < p; ++i) {
        sel[static_cast<std::size_t>(depth)] = H[static_cast<std::size_t>(i)];
        rec(i + 1, depth + 1);
      }
    };
    rec(0, 0);
  }
  res.vertices = vertex.size();
  res.edges = edges.size();
  contour_final(planes, vertex, d, k, t0, res);
  return res;
}

}  // namespace fcv::ponce
