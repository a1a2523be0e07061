// oracle/complete_linalg.cpp — see complete_linalg.hpp.
#include "oracle/complete_linalg.hpp"

namespace fcv::orc::cq {

Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Q dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool is_zero(const Q3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }

std::vector<std::size_t> rref(QMat& m, std::size_t cols) {
  std::vector<std::size_t> piv;
  std::size_t r = 0;
  for (std::size_t c = 0; c < cols && r < m.size(); ++c) {
    std::size_t p = r;
    while (p < m.size() && sgn(m[p][c]) == 0) ++p;
    if (p == m.size()) continue;
    std::swap(m[p], m[r]);
    const Q inv = 1 / m[r][c];
    for (std::size_t k = c; k < m[r].size(); ++k) m[r][k] *= inv;
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (i == r || sgn(m[i][c]) == 0) continue;
      const Q f = m[i][c];
      for (std::size_t k = c; k < m[i].size(); ++k) m[i][k] -= f * m[r][k];
    }
    piv.push_back(c);
    ++r;
  }
  return piv;
}

QMat null_space(QMat rows, std::size_t cols) {
  const auto piv = rref(rows, cols);
  std::vector<bool> is_piv(cols, false);
  for (auto c : piv) is_piv[c] = true;
  QMat basis;
  for (std::size_t f = 0; f < cols; ++f) {
    if (is_piv[f]) continue;
    std::vector<Q> x(cols, Q(0));
    x[f] = 1;
    for (std::size_t r = 0; r < piv.size(); ++r) x[piv[r]] = -rows[r][f];
    basis.push_back(std::move(x));
  }
  return basis;
}

bool solve(QMat m, const std::vector<Q>& r, std::vector<Q>& x) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) m[i].push_back(r[i]);
  const auto piv = rref(m, n);
  if (piv.size() < n) return false;
  x.assign(n, Q(0));
  for (std::size_t i = 0; i < n; ++i) x[i] = m[i][n];
  return true;
}

bool solve_any(QMat m, const std::vector<Q>& r, std::size_t cols, std::vector<Q>& x) {
  for (std::size_t i = 0; i < m.size(); ++i) m[i].push_back(r[i]);
  const auto piv = rref(m, cols + 1);
  x.assign(cols, Q(0));
  for (std::size_t i = 0; i < piv.size(); ++i) {
    if (piv[i] == cols) return false;  // 0 = nonzero
    x[piv[i]] = m[i][cols];
  }
  return true;
}

bool project(const QMat& G, std::vector<Q>& y) {
  const std::size_t nv = y.size();
  std::vector<Q> r(6, Q(0));
  for (std::size_t a = 0; a < 6; ++a)
    for (std::size_t j = 0; j < nv; ++j)
      if (sgn(G[a][j]) != 0 && sgn(y[j]) != 0) r[a] += G[a][j] * y[j];
  QMat S(6, std::vector<Q>(6, Q(0)));
  for (std::size_t a = 0; a < 6; ++a)
    for (std::size_t b = a; b < 6; ++b) {
      Q s = 0;
      for (std::size_t j = 0; j < nv; ++j)
        if (sgn(G[a][j]) != 0 && sgn(G[b][j]) != 0) s += G[a][j] * G[b][j];
      S[a][b] = s;
      S[b][a] = s;
    }
  std::vector<Q> z;
  if (!solve(S, r, z)) return false;
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t a = 0; a < 6; ++a)
      if (sgn(G[a][j]) != 0 && sgn(z[a]) != 0) y[j] -= G[a][j] * z[a];
  return true;
}

}  // namespace fcv::orc::cq
