// oracle/complete_linalg.hpp — exact linear algebra over Q for `complete` (oracle/complete.hpp): cross and dot
// products, reduced row echelon form, null spaces, solves, and the exact projection onto { G y = 0 }. Used by the
// oracle and its barrier stages only (no code shared with float/ or exact/).
#pragma once
#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <vector>

namespace fcv::orc::cq {

using Q = mpq_class;
using Q3 = std::array<Q, 3>;
using QMat = std::vector<std::vector<Q>>;

Q3 cross(const Q3& a, const Q3& b);
Q dot(const Q3& a, const Q3& b);
bool is_zero(const Q3& a);
// Reduced row echelon form over Q, in place; returns the pivot column of each pivot row.
std::vector<std::size_t> rref(QMat& m, std::size_t cols);
// A basis of { x : rows · x = 0 } (rows have `cols` entries).
QMat null_space(QMat rows, std::size_t cols);
// Solves M x = r for square M; false when M is singular.
bool solve(QMat m, const std::vector<Q>& r, std::vector<Q>& x);
// Consistent solution of M x = r for any shape (x free variables 0); false when inconsistent.
bool solve_any(QMat m, const std::vector<Q>& r, std::size_t cols, std::vector<Q>& x);
// y − Gᵀ(GGᵀ)⁻¹G y: the exact point of { G y = 0 } nearest to y. False if GGᵀ is singular.
bool project(const QMat& G, std::vector<Q>& y);

}  // namespace fcv::orc::cq
