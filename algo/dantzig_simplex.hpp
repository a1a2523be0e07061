// algo/dantzig_simplex.hpp — the linear-programming routine seed 004 §4 names: "the simplex routine from Numerical
// Recipes in C" (simplx), i.e. a dense-tableau two-phase simplex with Dantzig's rule (the column of the largest
// reduced cost enters, the minimum ratio leaves) and one absolute tolerance EPS = 1e-6 on every sign decision of the
// tableau. This is fcv's own implementation of that method (not the book's code), in double, so seed 004's float
// methods solve their linear programs the way the paper's implementation did (docs/ponce.md §Concurrent grasps).
// Problem: maximise c·x over x ≥ 0 subject to rows a·x (≤ | ≥ | =) b. Rows with b < 0 are negated first (as the book
// requires b ≥ 0). Phase 1 maximises −Σ artificials; "infeasible" when its optimum is below −EPS.
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

namespace fcv::ponce {

enum class RowKind { LE, GE, EQ };
struct LpRow {
  std::vector<double> a;
  RowKind kind = RowKind::LE;
  double b = 0.0;
};
enum class LpStatus { Optimal, Unbounded, Infeasible };
struct LpResult {
  LpStatus status = LpStatus::Infeasible;
  double value = 0.0;
  std::vector<double> x;
};

constexpr double kSimplexEps = 1e-6;

namespace detail {
// One pivot of tableau t on (row, col): the row divided by the pivot, the column cleared from every other row.
inline void pivot(std::vector<std::vector<double>>& t, std::size_t row, std::size_t col) {
  const double p = t[row][col];
  for (auto& v : t[row]) v = v / p;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (r == row) continue;
    const double f = t[r][col];
    if (f == 0.0) continue;
    for (std::size_t j = 0; j < t[r].size(); ++j) t[r][j] = t[r][j] - f * t[row][j];
  }
}

// One simplex run on tableau t (rows 0..m−1 constraints, row m the objective as reduced costs: maximise), over
// columns 0..ncols−1 allowed to enter; basis[r] is the basic column of row r. Returns false when unbounded.
inline bool simplex_run(std::vector<std::vector<double>>& t, std::vector<int>& basis, std::size_t ncols,
                        std::size_t obj_row) {
  const std::size_t m = basis.size();
  const std::size_t rhs = t[0].size() - 1;
  for (int iter = 0; iter < 10000; ++iter) {
    std::size_t enter = ncols;
    double best = kSimplexEps;
    for (std::size_t j = 0; j < ncols; ++j)
      if (t[obj_row][j] > best) best = t[obj_row][j], enter = j;
    if (enter == ncols) return true;  // optimal
    std::size_t leave = m;
    double ratio = 0.0;
    for (std::size_t r = 0; r < m; ++r)
      if (t[r][enter] > kSimplexEps) {
        const double q = t[r][rhs] / t[r][enter];
        if (leave == m || q < ratio) ratio = q, leave = r;
      }
    if (leave == m) return false;  // unbounded
    pivot(t, leave, enter);
    basis[leave] = static_cast<int>(enter);
  }
  return true;  // iteration cap: take the tableau as it stands
}
}  // namespace detail

inline LpResult dantzig_simplex(const std::vector<double>& c, std::vector<LpRow> rows) {
  const std::size_t n = c.size(), m = rows.size();
  std::size_t slacks = 0, arts = 0;
  for (auto& r : rows) {
    if (r.b < 0) {
      for (auto& v : r.a) v = -v;
      r.b = -r.b;
      r.kind = r.kind == RowKind::LE ? RowKind::GE : r.kind == RowKind::GE ? RowKind::LE : RowKind::EQ;
    }
    if (r.kind != RowKind::EQ) ++slacks;
    if (r.kind != RowKind::LE) ++arts;
  }
  const std::size_t cols = n + slacks + arts, rhs = cols;
  std::vector<std::vector<double>> t(m + 2, std::vector<double>(cols + 1, 0.0));
  std::vector<int> basis(m);
  std::size_t s = n, a = n + slacks;
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t j = 0; j < n; ++j) t[r][j] = rows[r].a[j];
    t[r][rhs] = rows[r].b;
    if (rows[r].kind == RowKind::LE) {
      t[r][s] = 1.0;
      basis[r] = static_cast<int>(s++);
    } else {
      if (rows[r].kind == RowKind::GE) t[r][s++] = -1.0;
      t[r][a] = 1.0;
      basis[r] = static_cast<int>(a++);
    }
  }
  // row m: the objective c (reduced costs); row m+1: phase 1, maximise −Σ artificials (reduced costs Σ of their rows)
  for (std::size_t j = 0; j < n; ++j) t[m][j] = c[j];
  for (std::size_t r = 0; r < m; ++r)
    if (rows[r].kind != RowKind::LE)
      for (std::size_t j = 0; j <= rhs; ++j)
        if (j < n + slacks || j == rhs) t[m + 1][j] += t[r][j];
  LpResult res;
  if (arts > 0) {
    detail::simplex_run(t, basis, n + slacks, m + 1);
    if (t[m + 1][rhs] > kSimplexEps) return res;  // Σ artificials > EPS: infeasible
    // drive remaining artificials out of the basis where a pivot exists
    for (std::size_t r = 0; r < m; ++r) {
      if (basis[r] < static_cast<int>(n + slacks)) continue;
      for (std::size_t j = 0; j < n + slacks; ++j)
        if (std::fabs(t[r][j]) > kSimplexEps) {
          detail::pivot(t, r, j);
          basis[r] = static_cast<int>(j);
          break;
        }
    }
  }
  if (!detail::simplex_run(t, basis, n + slacks, m)) {
    res.status = LpStatus::Unbounded;
    return res;
  }
  res.status = LpStatus::Optimal;
  res.x.assign(n, 0.0);
  for (std::size_t r = 0; r < m; ++r)
    if (basis[r] < static_cast<int>(n)) res.x[basis[r]] = t[r][rhs];
  double v = 0.0;
  for (std::size_t j = 0; j < n; ++j) v = v + c[j] * res.x[j];
  res.value = v;
  return res;
}

}  // namespace fcv::ponce
