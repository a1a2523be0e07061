// exact/integer_rows.hpp — half-spaces and points with integer data, for the exact linear algebra of seed 004's
// projections (exact/ponce_lp_filtered.cpp, exact/ponce_irredundant.cpp; docs/ponce.md §Projection, "Exact tier").
// A rational half-space a·y + b ≤ 0 is the same set after scaling by a positive rational, so it is kept as the
// unique primitive integer vector (a, b) with gcd 1: exact identity is equality of vectors, and products stay small.
// A point is an integer vector over a positive common denominator; a double point converts exactly (a power of two).
#pragma once
#include <gmpxx.h>

#include <cmath>
#include <vector>

#include "model/grasp_polytope.hpp"

namespace fcv::ex {

struct IRow {
  std::vector<mpz_class> a;  // a·y + b ≤ 0
  mpz_class b;
  bool operator<(const IRow& o) const { return a != o.a ? a < o.a : b < o.b; }
  bool operator==(const IRow& o) const { return a == o.a && b == o.b; }
};

inline IRow primitive_row(const ponce::Halfspace<mpq_class>& h) {
  mpz_class L = 1, G = 0;
  for (const auto& x : h.a) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
  mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), h.b.get_den_mpz_t());
  IRow r;
  for (const auto& x : h.a) r.a.push_back(mpz_class(x.get_num() * (L / x.get_den())));
  r.b = h.b.get_num() * (L / h.b.get_den());
  for (const auto& x : r.a) mpz_gcd(G.get_mpz_t(), G.get_mpz_t(), x.get_mpz_t());
  mpz_gcd(G.get_mpz_t(), G.get_mpz_t(), r.b.get_mpz_t());
  if (G > 1) {
    for (auto& x : r.a) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), G.get_mpz_t());
    mpz_divexact(r.b.get_mpz_t(), r.b.get_mpz_t(), G.get_mpz_t());
  }
  return r;
}

// The row in double, divided by its largest |a_j| (rounded; a hint for a float solver only). False: a = 0.
inline bool scaled_double_row(const IRow& r, std::vector<double>& a, double& b) {
  long emax = 0;
  bool any = false;
  for (const auto& x : r.a)
    if (sgn(x) != 0) {
      const long e = static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2));
      emax = any ? std::max(emax, e) : e;
      any = true;
    }
  if (!any) return false;
  auto conv = [&](const mpz_class& x) {
    long e = 0;
    const double d = mpz_get_d_2exp(&e, x.get_mpz_t());
    return std::ldexp(d, static_cast<int>(e - emax));
  };
  a.clear();
  double m = 0;
  for (const auto& x : r.a) {
    a.push_back(conv(x));
    m = std::max(m, std::fabs(a.back()));
  }
  for (auto& x : a) x /= m;
  b = conv(r.b) / m;
  return true;
}

struct IPoint {
  std::vector<mpz_class> y;  // the point is y / den
  mpz_class den = 1;         // > 0
};

// A point of doubles, exactly: every coordinate is m·2^e, scaled by the common power of two.
inline IPoint exact_point(const std::vector<double>& x) {
  IPoint p;
  long shift = 0;
  std::vector<std::pair<mpz_class, long>> parts;
  for (const double v : x) {
    int e = 0;
    const double f = std::frexp(v, &e);  // v = f·2^e, |f| in [0.5, 1)
    const double m = std::ldexp(f, 53);  // an integer
    parts.push_back({mpz_class(m), static_cast<long>(e) - 53});
    if (v != 0) shift = std::max(shift, 53L - e);
  }
  for (auto& [m, e] : parts) {
    mpz_class z = m;
    const long s = e + shift;
    if (s >= 0)
      mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(s));
    else
      mpz_tdiv_q_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(-s));  // exact: low bits are zero
    p.y.push_back(z);
  }
  mpz_mul_2exp(p.den.get_mpz_t(), p.den.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
  return p;
}

inline IPoint exact_point(const std::vector<mpq_class>& x) {
  IPoint p;
  for (const auto& v : x) mpz_lcm(p.den.get_mpz_t(), p.den.get_mpz_t(), v.get_den_mpz_t());
  for (const auto& v : x) p.y.push_back(mpz_class(v.get_num() * (p.den / v.get_den())));
  return p;
}

// den · (a·y + b): the sign of the row at the point.
inline mpz_class eval(const IRow& r, const IPoint& p) {
  mpz_class s = r.b * p.den;
  for (std::size_t j = 0; j < r.a.size(); ++j) mpz_addmul(s.get_mpz_t(), r.a[j].get_mpz_t(), p.y[j].get_mpz_t());
  return s;
}

inline std::vector<mpq_class> rational_point(const IPoint& p) {
  std::vector<mpq_class> x;
  for (const auto& v : p.y) {
    mpq_class q(v, p.den);
    q.canonicalize();
    x.push_back(q);
  }
  return x;
}

// Solves M x = r (k × k) over Q by Gaussian elimination; false when singular.
inline bool solve_square_q(std::vector<std::vector<mpq_class>> M, std::vector<mpq_class> r, std::vector<mpq_class>& x) {
  const std::size_t k = r.size();
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t p = c;
    while (p < k && sgn(M[p][c]) == 0) ++p;
    if (p == k) return false;
    std::swap(M[p], M[c]);
    std::swap(r[p], r[c]);
    for (std::size_t i = c + 1; i < k; ++i) {
      if (sgn(M[i][c]) == 0) continue;
      const mpq_class f = M[i][c] / M[c][c];
      for (std::size_t j = c; j < k; ++j) M[i][j] -= f * M[c][j];
      r[i] -= f * r[c];
    }
  }
  x.assign(k, mpq_class(0));
  for (std::size_t c = k; c-- > 0;) {
    mpq_class s = r[c];
    for (std::size_t j = c + 1; j < k; ++j) s -= M[c][j] * x[j];
    x[c] = s / M[c][c];
  }
  return true;
}

}  // namespace fcv::ex
