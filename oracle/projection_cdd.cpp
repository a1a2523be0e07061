// oracle/projection_cdd.cpp — `cdd-block-elimination` (see projection_oracles.hpp): cddlib over GMP rationals.
#define GMPRATIONAL
#include <cddlib/setoper.h>
#include <cddlib/cdd.h>

#include <algorithm>
#include <chrono>
#include <mutex>

#include "oracle/projection_oracles.hpp"

namespace fcv::orc {

std::vector<mpq_class> canonical_row(const std::vector<mpq_class>& a, const mpq_class& b) {
  mpq_class m = 0;
  for (const auto& x : a)
    if (abs(x) > m) m = abs(x);
  std::vector<mpq_class> c;
  for (const auto& x : a) c.push_back(m == 0 ? x : mpq_class(x / m));
  c.push_back(m == 0 ? b : mpq_class(b / m));
  return c;
}

namespace {
std::mutex cdd_mutex;  // cddlib keeps global constants and is not documented as thread-safe
}

ProjectionOracle project_cdd(const ponce::GraspPolytope<mpq_class>& P) {
  std::lock_guard<std::mutex> lock(cdd_mutex);
  static bool init = [] {
    dd_set_global_constants();
    return true;
  }();
  (void)init;
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionOracle out;
  const int m = static_cast<int>(P.rows.size()), d = P.d;
  dd_MatrixPtr M = dd_CreateMatrix(m, d + 1);
  M->representation = dd_Inequality;
  M->numbtype = dd_Rational;
  for (int i = 0; i < m; ++i) {  // cdd row (c, g): c + g·x ≥ 0; ours A x + b ≤ 0 → (−b, −A)
    const auto& h = P.rows[static_cast<std::size_t>(i)];
    mpq_class v = -h.b;
    mpq_set(M->matrix[i][0], v.get_mpq_t());
    for (int j = 0; j < d; ++j) {
      mpq_class w = -h.a[static_cast<std::size_t>(j)];
      mpq_set(M->matrix[i][j + 1], w.get_mpq_t());
    }
  }
  dd_colset del;
  set_initialize(&del, d + 1);
  for (int j = 0; j < P.k; ++j) set_addelem(del, j + 2);  // 1-based columns; column 1 is the constant
  dd_ErrorType err = dd_NoError;
  dd_MatrixPtr R = dd_BlockElimination(M, del, &err);
  set_free(del);
  dd_FreeMatrix(M);
  if (err != dd_NoError || !R) {
    out.error = "dd_BlockElimination failed";
    if (R) dd_FreeMatrix(R);
    return out;
  }
  dd_rowset impl = nullptr, red = nullptr;
  dd_rowindex newpos = nullptr;
  if (!dd_MatrixCanonicalize(&R, &impl, &red, &newpos, &err) || err != dd_NoError) {
    out.error = "dd_MatrixCanonicalize failed";
  } else {
    const int cols = static_cast<int>(R->colsize);
    const int first = cols == d + 1 ? 1 + P.k : 1;  // the eliminated columns, kept as zeros or dropped
    for (int i = 0; i < static_cast<int>(R->rowsize); ++i) {
      std::vector<mpq_class> a;
      for (int j = first; j < cols; ++j) a.push_back(-mpq_class(R->matrix[i][j]));
      const mpq_class b = -mpq_class(R->matrix[i][0]);
      if (set_member(i + 1, R->linset)) {
        ++out.equalities;
        continue;
      }
      bool zero = true;
      for (const auto& x : a) zero = zero && sgn(x) == 0;
      if (zero) continue;  // 0 ≤ c: no constraint
      out.facets.push_back(canonical_row(a, b));
    }
    std::sort(out.facets.begin(), out.facets.end());
    out.facets.erase(std::unique(out.facets.begin(), out.facets.end()), out.facets.end());
    out.ok = true;
  }
  if (impl) set_free(impl);
  if (red) set_free(red);
  if (newpos) free(newpos);
  dd_FreeMatrix(R);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fcv::orc
