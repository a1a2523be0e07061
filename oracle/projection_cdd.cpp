// oracle/projection_cdd.cpp — `cdd-block-elimination` (see projection_oracles.hpp): cddlib over GMP rationals.
#define GMPRATIONAL
#include <cddlib/setoper.h>
#include <cddlib/cdd.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>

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
constexpr long kVertexRouteMax = 400;  // generators of P up to which their hull is computed
std::mutex cdd_mutex;  // cddlib keeps global constants and is not documented as thread-safe

void init_cdd() {
  static bool init = [] {
    dd_set_global_constants();
    return true;
  }();
  (void)init;
}

// Every row of a cdd matrix scaled to a primitive integer vector (the same half-space): cddlib's GMP arithmetic
// reduces every product of rationals by gcds, and integer rows make that cheap (the H-to-V step of polyhedron-18 at
// m = 3: 4 s to 2 s).
void make_primitive(dd_MatrixPtr M) {
  for (dd_rowrange i = 0; i < M->rowsize; ++i) {
    mpz_class L = 1, g = 0;
    for (dd_colrange j = 0; j < M->colsize; ++j) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), mpq_denref(M->matrix[i][j]));
    std::vector<mpq_class> r;
    for (dd_colrange j = 0; j < M->colsize; ++j) r.push_back(mpq_class(M->matrix[i][j]) * L);
    for (const auto& x : r) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_num_mpz_t());
    for (dd_colrange j = 0; j < M->colsize; ++j) {
      if (sgn(g) != 0) r[static_cast<std::size_t>(j)] /= g;
      mpq_set(M->matrix[i][j], r[static_cast<std::size_t>(j)].get_mpq_t());
    }
  }
}

// Every row of a cdd matrix divided by its largest absolute entry (the same half-space). cddlib's GMP linear programs
// first run in double on the matrix rounded to doubles and only verify the basis found over Q; primitive integer
// rows of 600-bit entries round to a badly scaled double LP whose criss-cross run gives up after 9000 pivots, and
// the exact solve starts over (polyhedron-18 at m = 3: shooting 34 s on primitive rows, 8 s on scaled rows).
void scale_rows(dd_MatrixPtr M) {
  for (dd_rowrange i = 0; i < M->rowsize; ++i) {
    mpq_class mx = 0;
    for (dd_colrange j = 0; j < M->colsize; ++j) mx = std::max(mx, mpq_class(abs(mpq_class(M->matrix[i][j]))));
    if (sgn(mx) == 0) continue;
    for (dd_colrange j = 0; j < M->colsize; ++j) {
      const mpq_class v = mpq_class(M->matrix[i][j]) / mx;
      mpq_set(M->matrix[i][j], v.get_mpq_t());
    }
  }
}

// R without its repeated rows (the block elimination yields some half-spaces more than once: 789 rows, 689 distinct, for
// polyhedron-18 at m = 5), which spares each of cddlib's redundancy LPs those rows. R's rows must be primitive.
dd_MatrixPtr without_repeats(dd_MatrixPtr R) {
  std::set<std::vector<mpq_class>> seen;
  dd_rowset rep;
  set_initialize(&rep, R->rowsize);
  for (dd_rowrange i = 0; i < R->rowsize; ++i) {
    std::vector<mpq_class> r;
    for (dd_colrange j = 0; j < R->colsize; ++j) r.emplace_back(R->matrix[i][j]);
    r.emplace_back(set_member(i + 1, R->linset) ? 1 : 0);
    if (!seen.insert(std::move(r)).second) set_addelem(rep, i + 1);
  }
  dd_MatrixPtr K = dd_MatrixSubmatrix(R, rep);
  set_free(rep);
  dd_FreeMatrix(R);
  return K;
}

// P's rows as a cdd H-matrix: cdd row (c, g) is c + g·x ≥ 0; ours A x + b ≤ 0 → (−b, −A), primitive.
dd_MatrixPtr h_matrix(const ponce::GraspPolytope<mpq_class>& P) {
  const int m = static_cast<int>(P.rows.size()), d = P.d;
  dd_MatrixPtr M = dd_CreateMatrix(m, d + 1);
  M->representation = dd_Inequality;
  M->numbtype = dd_Rational;
  for (int i = 0; i < m; ++i) {
    const auto& h = P.rows[static_cast<std::size_t>(i)];
    mpq_class v = -h.b;
    mpq_set(M->matrix[i][0], v.get_mpq_t());
    for (int j = 0; j < d; ++j) {
      v = -h.a[static_cast<std::size_t>(j)];
      mpq_set(M->matrix[i][j + 1], v.get_mpq_t());
    }
  }
  make_primitive(M);
  return M;
}

// Whether the H-matrix has an interior point: cddlib's interior-finding LP (max t with every row ≥ t) is positive.
bool full_dimensional(dd_MatrixPtr R, dd_ErrorType& err) {
  dd_LPPtr lp = dd_Matrix2LP(R, &err);
  if (err != dd_NoError || !lp) return false;
  dd_LPPtr lp1 = dd_MakeLPforInteriorFinding(lp);
  dd_FreeLPData(lp);
  const bool solved = dd_LPSolve(lp1, dd_DualSimplex, &err);
  const bool inside = solved && err == dd_NoError && lp1->LPS == dd_Optimal && dd_Positive(lp1->optvalue);
  dd_FreeLPData(lp1);
  return inside;
}

// The rows of an H-matrix over the face parameters (columns first.. of R) as canonical facets and equalities.
void collect(const dd_MatrixPtr R, int first, ProjectionOracle& out) {
  const int cols = static_cast<int>(R->colsize);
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

}  // namespace

ProjectionOracle project_cdd_vertices(const ponce::GraspPolytope<mpq_class>& P) {
  std::lock_guard<std::mutex> lock(cdd_mutex);
  init_cdd();
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionOracle out;
  const int d = P.d;
  dd_MatrixPtr M = h_matrix(P);
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr poly = dd_DDMatrix2Poly(M, &err);
  dd_FreeMatrix(M);
  if (err != dd_NoError || !poly) {
    out.error = "dd_DDMatrix2Poly (H to V) failed";
    if (poly) dd_FreePolyhedra(poly);
    return out;
  }
  dd_MatrixPtr G = dd_CopyGenerators(poly);
  dd_FreePolyhedra(poly);
  if (G->rowsize == 0) {
    out.error = "the projection is empty";  // as PPL says it
    dd_FreeMatrix(G);
    return out;
  }
  if (G->rowsize > static_cast<dd_rowrange>(kVertexRouteMax)) {
    out.not_run = true;
    out.error = "not run: P has " + std::to_string(G->rowsize) + " generators, and the exact hull of that many points in "
                "R^8 takes cddlib hours (cdd-block-elimination decides this system)";
    dd_FreeMatrix(G);
    return out;
  }
  // the generators (vertices: first column 1; rays and lines: 0) with x₀, y₀, z₀ dropped
  dd_MatrixPtr V = dd_CreateMatrix(G->rowsize, d + 1 - P.k);
  V->representation = dd_Generator;
  V->numbtype = dd_Rational;
  for (int i = 0; i < static_cast<int>(G->rowsize); ++i) {
    mpq_set(V->matrix[i][0], G->matrix[i][0]);
    for (int j = 1 + P.k; j <= d; ++j) mpq_set(V->matrix[i][j - P.k], G->matrix[i][j]);
    if (set_member(i + 1, G->linset)) set_addelem(V->linset, i + 1);
    if (sgn(mpq_class(G->matrix[i][0])) != 0 && !set_member(i + 1, G->linset)) {  // a vertex: for the region samples
      std::vector<mpq_class> pt;
      for (int j = 1 + P.k; j <= d; ++j) pt.push_back(mpq_class(G->matrix[i][j]) / mpq_class(G->matrix[i][0]));
      out.points.push_back(pt);
    }
  }
  std::sort(out.points.begin(), out.points.end());
  out.points.erase(std::unique(out.points.begin(), out.points.end()), out.points.end());
  dd_FreeMatrix(G);
  dd_PolyhedraPtr q = dd_DDMatrix2Poly(V, &err);
  dd_FreeMatrix(V);
  if (err != dd_NoError || !q) {
    out.error = "dd_DDMatrix2Poly (V to H) failed";
    if (q) dd_FreePolyhedra(q);
    return out;
  }
  dd_MatrixPtr R = dd_CopyInequalities(q);  // the double description's output: one row per facet
  dd_FreePolyhedra(q);
  collect(R, 1, out);
  dd_FreeMatrix(R);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

ProjectionOracle project_cdd(const ponce::GraspPolytope<mpq_class>& P) {
  std::lock_guard<std::mutex> lock(cdd_mutex);
  init_cdd();
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionOracle out;
  const int d = P.d;
  dd_MatrixPtr M = h_matrix(P);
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
  make_primitive(R);  // as for the input
  R = without_repeats(R);
  scale_rows(R);  // for the linear programs below
  const int first = static_cast<int>(R->colsize) == d + 1 ? 1 + P.k : 1;  // the eliminated columns kept as zeros, or dropped
  if (full_dimensional(R, err)) {
    // an interior point: cddlib's redundancy removal by ray shooting (dd_RedundantRowsViaShooting), several times
    // faster than one LP per row; there are no implicit equalities
    dd_rowset red = dd_RedundantRowsViaShooting(R, &err);
    if (err != dd_NoError || !red) {
      out.error = "dd_RedundantRowsViaShooting failed";
    } else {
      dd_MatrixPtr K = dd_MatrixSubmatrix(R, red);
      collect(K, first, out);
      dd_FreeMatrix(K);
    }
    if (red) set_free(red);
  } else {
    err = dd_NoError;
    dd_rowset impl = nullptr, red = nullptr;
    dd_rowindex newpos = nullptr;
    if (!dd_MatrixCanonicalize(&R, &impl, &red, &newpos, &err) || err != dd_NoError) {
      out.error = "dd_MatrixCanonicalize failed";
    } else {
      collect(R, first, out);
    }
    if (impl) set_free(impl);
    if (red) set_free(red);
    if (newpos) free(newpos);
  }
  dd_FreeMatrix(R);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fcv::orc
