// oracle/complete.cpp — see complete.hpp. Exact checks over Q (GMP); candidates from a barrier method templated on
// the scalar (double, then MPFR at 113 and 256 bits through Boost.Multiprecision and Eigen).
#include "oracle/complete.hpp"

#include <mpfr.h>

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/exact_number.hpp"
#include "support/parallel.hpp"

namespace fcv::orc {

namespace {

using Q = mpq_class;
using Q3 = std::array<Q, 3>;
using QMat = std::vector<std::vector<Q>>;

Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Q dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool is_zero(const Q3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }

// Reduced row echelon form over Q, in place; returns the pivot column of each pivot row.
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

// A basis of { x : rows · x = 0 } (rows have `cols` entries).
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

// Solves M x = r for square M; false when M is singular.
bool solve(QMat m, const std::vector<Q>& r, std::vector<Q>& x) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) m[i].push_back(r[i]);
  const auto piv = rref(m, n);
  if (piv.size() < n) return false;
  x.assign(n, Q(0));
  for (std::size_t i = 0; i < n; ++i) x[i] = m[i][n];
  return true;
}

// Consistent solution of M x = r for any shape (x free variables 0); false when inconsistent.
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

// ---- candidates: a barrier method, templated on the scalar -------------------------------------------------------

namespace bmp = boost::multiprecision;
using Mp113 = bmp::number<bmp::mpfr_float_backend<113>, bmp::et_off>;
using Mp256 = bmp::number<bmp::mpfr_float_backend<256>, bmp::et_off>;

template <class T> using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T> using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

Q to_q(double x) { return exact_q(x); }
template <unsigned P>
Q to_q(const bmp::number<bmp::mpfr_float_backend<P>, bmp::et_off>& x) {
  Q q;
  mpfr_get_q(q.get_mpq_t(), x.backend().data());
  return q;
}
double to_d(double x) { return x; }
template <unsigned P>
double to_d(const bmp::number<bmp::mpfr_float_backend<P>, bmp::et_off>& x) {
  return x.template convert_to<double>();
}

// max t  s.t.  A y = e_7 (G f = 0, Σ c_i·y_i = 1),  y_i − t e_i ∈ K_i;  y = (y_1..y_k, t).
// Coulomb contacts: y_i = f_i ∈ R³, e_i = n_i, barrier −log((1+μ²)(x·n)² − |n|²|x|²).
// μ = 0: y_i = λ_i (f_i = λ_i n_i), e_i = 1, barrier −log x.
template <class T>
class Barrier {
 public:
  Barrier(const std::vector<const Contact*>& c, double mu) : k_(c.size()), ray_(mu == 0.0), mu2p1_(T(1) + T(mu) * T(mu)) {
    const std::size_t b = ray_ ? 1 : 3;
    nv_ = b * k_;
    N_ = nv_ + 1;
    A_ = Mat<T>::Zero(7, static_cast<Eigen::Index>(N_));
    for (std::size_t i = 0; i < k_; ++i) {
      T p[3], n[3];
      for (int d = 0; d < 3; ++d) p[d] = T(c[i]->p[d]), n[d] = T(c[i]->n[d]);
      P_.push_back({p[0], p[1], p[2]});
      Nn_.push_back({n[0], n[1], n[2]});
      nn_.push_back(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const auto col = static_cast<Eigen::Index>(b * i);
      if (ray_) {
        for (int d = 0; d < 3; ++d) A_(d, col) = n[d];
        A_(3, col) = p[1] * n[2] - p[2] * n[1];
        A_(4, col) = p[2] * n[0] - p[0] * n[2];
        A_(5, col) = p[0] * n[1] - p[1] * n[0];
        A_(6, col) = nn_.back();
      } else {
        for (int d = 0; d < 3; ++d) A_(d, col + d) = T(1);
        // [p]× : rows 3..5
        A_(3, col + 1) = -p[2], A_(3, col + 2) = p[1];
        A_(4, col + 0) = p[2], A_(4, col + 2) = -p[0];
        A_(5, col + 0) = -p[1], A_(5, col + 1) = p[0];
        for (int d = 0; d < 3; ++d) A_(6, col + d) = n[d];
      }
    }
  }

  // false: the constraint matrix is (numerically) rank deficient — no start point.
  bool setup() {
    Eigen::ColPivHouseholderQR<Mat<T>> qr(A_.transpose());
    if (qr.rank() < 7) return false;
    const Mat<T> Qm = qr.householderQ();
    Z_ = Qm.rightCols(static_cast<Eigen::Index>(N_ - 7));
    AAt_ = (A_ * A_.transpose()).ldlt();
    Vec<T> e = Vec<T>::Zero(7);
    e(6) = T(1);
    y_ = A_.transpose() * AAt_.solve(e);
    // t so low that every y_i − t e_i is deep inside its cone
    T t0 = T(0);
    bool first = true;
    for (std::size_t i = 0; i < k_; ++i) {
      T lim;
      if (ray_) {
        lim = y_(static_cast<Eigen::Index>(i));
      } else {
        const auto o = static_cast<Eigen::Index>(3 * i);
        T s = 0, ff = 0;
        for (int d = 0; d < 3; ++d) s += y_(o + d) * Nn_[i][d], ff += y_(o + d) * y_(o + d);
        const T tang2 = ff * nn_[i] - s * s;  // |f × n|²
        const T mu = sqrt(mu2p1_ - T(1));
        lim = (s - sqrt(tang2 > 0 ? tang2 : T(0)) / mu) / nn_[i];
      }
      if (first || lim < t0) t0 = lim;
      first = false;
    }
    y_(static_cast<Eigen::Index>(N_ - 1)) = t0 - T(1);
    return true;
  }

  // Runs the path; calls fc(y) when t > 0 and not_fc(direction) when the dual bound σ < 0, until one returns true.
  template <class FC, class NFC>
  bool run(FC&& fc, NFC&& not_fc, Vec<T>* last_direction) {
    const T eps = std::numeric_limits<T>::epsilon();
    const T newton_tol = sqrt(eps);
    const T gap_min = eps * T(1000);
    const T nu_barrier = T(ray_ ? 1 : 2) * T(static_cast<double>(k_));
    T kappa = T(1);
    for (int outer = 0; outer < 400; ++outer) {
      center(kappa, newton_tol);
      Vec<T> g = gradient(kappa);
      Vec<T> nu = -AAt_.solve(A_ * g);
      const T sigma = nu(6) / kappa;
      Vec<T> d = -nu.head(6);
      if (last_direction) *last_direction = d;
      const T t = y_(static_cast<Eigen::Index>(N_ - 1));
      if (t > 0 && fc(y_)) return true;
      if (sigma < 0 && not_fc(d)) return true;
      if (nu_barrier / kappa < gap_min) break;
      kappa *= T(8);
    }
    return false;
  }

 private:
  bool in_domain(const Vec<T>& y) const {
    const T t = y(static_cast<Eigen::Index>(N_ - 1));
    for (std::size_t i = 0; i < k_; ++i) {
      if (ray_) {
        if (!(y(static_cast<Eigen::Index>(i)) - t > 0)) return false;
        continue;
      }
      const auto o = static_cast<Eigen::Index>(3 * i);
      T s = 0, xx = 0;
      for (int d = 0; d < 3; ++d) {
        const T x = y(o + d) - t * Nn_[i][d];
        s += x * Nn_[i][d], xx += x * x;
      }
      if (!(s > 0) || !(mu2p1_ * s * s - nn_[i] * xx > 0)) return false;
    }
    return true;
  }

  T value(const Vec<T>& y, const T& kappa) const {
    const T t = y(static_cast<Eigen::Index>(N_ - 1));
    T v = -kappa * t;
    for (std::size_t i = 0; i < k_; ++i) {
      if (ray_) {
        v -= log(y(static_cast<Eigen::Index>(i)) - t);
        continue;
      }
      const auto o = static_cast<Eigen::Index>(3 * i);
      T s = 0, xx = 0;
      for (int d = 0; d < 3; ++d) {
        const T x = y(o + d) - t * Nn_[i][d];
        s += x * Nn_[i][d], xx += x * x;
      }
      v -= log(mu2p1_ * s * s - nn_[i] * xx);
    }
    return v;
  }

  Vec<T> gradient(const T& kappa) const {
    Mat<T> H;
    Vec<T> g;
    derivatives(kappa, g, H, false);
    return g;
  }

  void derivatives(const T& kappa, Vec<T>& g, Mat<T>& H, bool hessian) const {
    const auto NI = static_cast<Eigen::Index>(N_);
    const Eigen::Index ti = NI - 1;
    g = Vec<T>::Zero(NI);
    if (hessian) H = Mat<T>::Zero(NI, NI);
    const T t = y_(ti);
    g(ti) = -kappa;
    for (std::size_t i = 0; i < k_; ++i) {
      if (ray_) {
        const auto o = static_cast<Eigen::Index>(i);
        const T x = y_(o) - t;
        const T gp = -T(1) / x, hp = T(1) / (x * x);
        g(o) += gp;
        g(ti) -= gp;
        if (hessian) {
          H(o, o) += hp;
          H(o, ti) -= hp;
          H(ti, o) -= hp;
          H(ti, ti) += hp;
        }
        continue;
      }
      const auto o = static_cast<Eigen::Index>(3 * i);
      Eigen::Matrix<T, 3, 1> x, n;
      for (int d = 0; d < 3; ++d) n(d) = Nn_[i][d], x(d) = y_(o + d) - t * Nn_[i][d];
      const T s = x.dot(n);
      const T q = mu2p1_ * s * s - nn_[i] * x.dot(x);
      const Eigen::Matrix<T, 3, 1> dq = T(2) * mu2p1_ * s * n - T(2) * nn_[i] * x;
      const Eigen::Matrix<T, 3, 1> gphi = -dq / q;
      for (int d = 0; d < 3; ++d) g(o + d) += gphi(d);
      g(ti) -= gphi.dot(n);
      if (!hessian) continue;
      Eigen::Matrix<T, 3, 3> d2q = T(2) * mu2p1_ * n * n.transpose();
      for (int d = 0; d < 3; ++d) d2q(d, d) -= T(2) * nn_[i];
      const Eigen::Matrix<T, 3, 3> Hphi = -d2q / q + dq * dq.transpose() / (q * q);
      const Eigen::Matrix<T, 3, 1> Hn = Hphi * n;
      H.block(o, o, 3, 3) += Hphi;
      for (int d = 0; d < 3; ++d) {
        H(o + d, ti) -= Hn(d);
        H(ti, o + d) -= Hn(d);
      }
      H(ti, ti) += n.dot(Hn);
    }
  }

  void center(const T& kappa, const T& tol) {
    for (int it = 0; it < 60; ++it) {
      Vec<T> g;
      Mat<T> H;
      derivatives(kappa, g, H, true);
      const Vec<T> gz = Z_.transpose() * g;
      const Mat<T> Hz = Z_.transpose() * H * Z_;
      const Vec<T> dz = -Hz.ldlt().solve(gz);
      const T dec2 = -gz.dot(dz);
      if (!(dec2 >= 0) || dec2 / 2 < tol * tol) return;
      const T dec = sqrt(dec2);
      T alpha = dec > T(0.25) ? T(1) / (T(1) + dec) : T(1);
      const Vec<T> dy = Z_ * dz;
      const T f0 = value(y_, kappa);
      Vec<T> y1 = y_ + alpha * dy;
      int halvings = 0;
      while ((!in_domain(y1) || !(value(y1, kappa) <= f0)) && halvings < 60) {
        alpha /= 2;
        y1 = y_ + alpha * dy;
        ++halvings;
      }
      if (halvings == 60) return;
      y_ = y1;
      if (dec2 / 2 < tol) {  // quadratic convergence region: one more step is enough
        continue;
      }
    }
  }

  std::size_t k_, nv_ = 0, N_ = 0;
  bool ray_;
  T mu2p1_;
  std::vector<std::array<T, 3>> P_, Nn_;
  std::vector<T> nn_;
  Mat<T> A_, Z_;
  Eigen::LDLT<Mat<T>> AAt_;
  Vec<T> y_;
};

}  // namespace

// ---- the oracle --------------------------------------------------------------------------------------------------

CompleteOracle::CompleteOracle(const ContactSet& cs) : cs_(cs) {
  if (cs.dim != 3) throw std::invalid_argument("complete takes dim-3 contacts");
  if (!(cs.mu >= 0.0) || !std::isfinite(cs.mu)) throw std::invalid_argument("complete needs a finite mu >= 0");
  mu_ = exact_q(cs.mu);
  mu2_ = mu_ * mu_;
  for (const auto& c : cs.contacts) {
    QContact x;
    for (int d = 0; d < 3; ++d) x.p[d] = exact_q(c.p[d]), x.n[d] = exact_q(c.n[d]);
    x.nn = dot(x.n, x.n);
    q_.push_back(std::move(x));
  }
}

bool CompleteOracle::rank6(const std::vector<std::uint32_t>& idx) const {
  if (sgn(mu_) > 0) {
    // rank G = 6 ⇔ the contact points are not all on one line (see the header).
    const Q3& p0 = q_[idx[0]].p;
    std::size_t j = 1;
    Q3 b;
    for (; j < idx.size(); ++j) {
      const Q3& pj = q_[idx[j]].p;
      b = {pj[0] - p0[0], pj[1] - p0[1], pj[2] - p0[2]};
      if (!is_zero(b)) break;
    }
    if (j == idx.size()) return false;
    for (std::size_t l = j + 1; l < idx.size(); ++l) {
      const Q3& pl = q_[idx[l]].p;
      if (!is_zero(cross(b, {pl[0] - p0[0], pl[1] - p0[1], pl[2] - p0[2]}))) return true;
    }
    return false;
  }
  QMat w;
  for (auto i : idx) {
    const auto& c = q_[i];
    const Q3 t = cross(c.p, c.n);
    w.push_back({c.n[0], c.n[1], c.n[2], t[0], t[1], t[2]});
  }
  return rref(w, 6).size() == 6;
}

bool CompleteOracle::valid_fc(const std::vector<std::uint32_t>& idx, const std::vector<Q3>& f) const {
  if (f.size() != idx.size()) return false;
  Q3 sf{Q(0), Q(0), Q(0)}, st{Q(0), Q(0), Q(0)};
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const auto& c = q_[idx[i]];
    const Q s = dot(f[i], c.n);
    if (sgn(s) <= 0) return false;
    if (sgn(mu_) > 0) {
      if (sgn((1 + mu2_) * s * s - c.nn * dot(f[i], f[i])) <= 0) return false;
    } else if (!is_zero(cross(f[i], c.n))) {
      return false;
    }
    const Q3 t = cross(c.p, f[i]);
    for (int d = 0; d < 3; ++d) sf[d] += f[i][d], st[d] += t[d];
  }
  return is_zero(sf) && is_zero(st) && rank6(idx);
}

bool CompleteOracle::valid_not_fc(const std::vector<std::uint32_t>& idx, const std::array<Q, 6>& v) const {
  bool nonzero = false;
  for (const auto& x : v) nonzero = nonzero || sgn(x) != 0;
  if (!nonzero) return false;
  const Q3 a{v[0], v[1], v[2]}, b{v[3], v[4], v[5]};
  for (auto i : idx) {
    const auto& c = q_[i];
    const Q3 bp = cross(b, c.p);
    const Q3 u{a[0] + bp[0], a[1] + bp[1], a[2] + bp[2]};
    const Q un = dot(u, c.n);
    if (sgn(un) > 0) return false;
    if (sgn(mu_) > 0 && mu2_ * (dot(u, u) * c.nn - un * un) > un * un) return false;
  }
  return true;
}

bool CompleteOracle::valid(const std::vector<std::uint32_t>& idx, const Certificate& c) const {
  for (auto i : idx)
    if (i >= q_.size()) return false;
  if (c.verdict == Verdict::FC) return valid_fc(idx, c.forces);
  if (c.verdict == Verdict::NotFC) return valid_not_fc(idx, c.direction);
  return true;
}

namespace {

struct Grasp {
  const std::vector<CompleteOracle::QContact>* q;
  std::vector<std::uint32_t> idx;
  bool ray;
};

// The exact grasp map over Q: 6 × nv (columns [I; [p]×] per contact, or (n, p × n) at μ = 0).
QMat grasp_map(const Grasp& g) {
  const std::size_t nv = g.ray ? g.idx.size() : 3 * g.idx.size();
  QMat G(6, std::vector<Q>(nv, Q(0)));
  for (std::size_t i = 0; i < g.idx.size(); ++i) {
    const auto& c = (*g.q)[g.idx[i]];
    if (g.ray) {
      const Q3 t = cross(c.p, c.n);
      for (int d = 0; d < 3; ++d) G[d][i] = c.n[d], G[3 + d][i] = t[d];
      continue;
    }
    const std::size_t o = 3 * i;
    for (int d = 0; d < 3; ++d) G[d][o + d] = 1;
    G[3][o + 1] = -c.p[2], G[3][o + 2] = c.p[1];
    G[4][o + 0] = c.p[2], G[4][o + 2] = -c.p[0];
    G[5][o + 0] = -c.p[1], G[5][o + 1] = c.p[0];
  }
  return G;
}

// y − Gᵀ(GGᵀ)⁻¹G y: the exact point of { G y = 0 } nearest to y. False if GGᵀ is singular.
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

template <class T>
bool barrier_stage(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                   Vec<T>* last_dir, bool* degenerate) {
  const ContactSet& cs = o.contacts();
  const bool ray = cs.mu == 0.0;
  std::vector<const Contact*> c;
  for (auto i : idx) c.push_back(&cs.contacts[i]);
  Barrier<T> b(c, cs.mu);
  if (!b.setup()) {
    *degenerate = true;
    return false;
  }
  const std::size_t k = idx.size();
  auto try_fc = [&](const Vec<T>& y) {
    const std::size_t nv = ray ? k : 3 * k;
    std::vector<Q> yq(nv);
    for (std::size_t j = 0; j < nv; ++j) {
      const T& x = y(static_cast<Eigen::Index>(j));
      if (!(x - x == T(0))) return false;  // not finite (extreme scaling): no candidate
      yq[j] = to_q(x);
    }
    if (!project(G, yq)) return false;
    Certificate cert;
    cert.verdict = Verdict::FC;
    for (std::size_t i = 0; i < k; ++i) {
      if (ray) {
        const auto& n = cs.contacts[idx[i]].n;
        cert.forces.push_back({yq[i] * exact_q(n[0]), yq[i] * exact_q(n[1]), yq[i] * exact_q(n[2])});
      } else {
        cert.forces.push_back({yq[3 * i], yq[3 * i + 1], yq[3 * i + 2]});
      }
    }
    if (!o.valid(idx, cert)) return false;
    out = std::move(cert);
    return true;
  };
  auto try_not_fc = [&](const Vec<T>& d) {
    Certificate cert;
    cert.verdict = Verdict::NotFC;
    for (int j = 0; j < 6; ++j) {
      if (!(d(j) - d(j) == T(0))) return false;  // not finite: no candidate
      cert.direction[static_cast<std::size_t>(j)] = to_q(d(j));
    }
    if (!o.valid(idx, cert)) return false;
    out = std::move(cert);
    return true;
  };
  return b.run(try_fc, try_not_fc, last_dir);
}


// Marginal grasps: the wrench cones span a closed half space only, and every separating direction makes some u_i
// vanish (typically two contacts that cannot resist a moment about the line through them). Project the numerical
// direction d exactly onto { u_i = 0 } for the contacts where |u_i| ≤ tol·|d|, and check. At μ = 0 the dual cone
// is a half space and the active constraints are the hyperplanes v·w_i = 0 (a polyhedral cone: a rational
// separating direction always exists, on the face the numerical one points at).
template <class T>
bool marginal_stage(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const Vec<T>& dv, const T& tol,
                    Certificate& out) {
  if (dv.size() != 6) return false;
  T norm = 0;
  for (int j = 0; j < 6; ++j) norm += dv(j) * dv(j);
  norm = sqrt(norm);
  if (!(norm > 0)) return false;
  const ContactSet& cs = o.contacts();
  const bool ray = cs.mu == 0.0;
  std::vector<std::vector<Q>> rows;
  for (auto i : idx) {
    const auto& x = cs.contacts[i];
    const T p[3] = {T(x.p[0]), T(x.p[1]), T(x.p[2])};
    const T u0 = dv(0) + dv(4) * p[2] - dv(5) * p[1];
    const T u1 = dv(1) + dv(5) * p[0] - dv(3) * p[2];
    const T u2 = dv(2) + dv(3) * p[1] - dv(4) * p[0];
    const Q P[3] = {exact_q(x.p[0]), exact_q(x.p[1]), exact_q(x.p[2])};
    if (ray) {
      // μ = 0: −K_i* is the half space u·n ≤ 0; the active constraint is the hyperplane v·w_i = u_i·n_i = 0
      const T n[3] = {T(x.n[0]), T(x.n[1]), T(x.n[2])};
      const T un = u0 * n[0] + u1 * n[1] + u2 * n[2];
      const T nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const T pl = T(1) + sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      using std::abs;
      if (abs(un) > norm * nl * pl * tol) continue;
      const Q N[3] = {exact_q(x.n[0]), exact_q(x.n[1]), exact_q(x.n[2])};
      const Q3 t = cross({P[0], P[1], P[2]}, {N[0], N[1], N[2]});  // v·w = a·n + b·(p × n)
      rows.push_back({N[0], N[1], N[2], t[0], t[1], t[2]});
      continue;
    }
    if (sqrt(u0 * u0 + u1 * u1 + u2 * u2) > norm * tol) continue;
    // rows of u = a + b × p
    rows.push_back({Q(1), Q(0), Q(0), Q(0), P[2], -P[1]});
    rows.push_back({Q(0), Q(1), Q(0), -P[2], Q(0), P[0]});
    rows.push_back({Q(0), Q(0), Q(1), P[1], -P[0], Q(0)});
  }
  if (rows.empty()) return false;
  const QMat basis = null_space(rows, 6);
  if (basis.empty()) return false;
  // least squares z for basis·z ≈ d/|d| (double), then the exact combination
  Eigen::MatrixXd B(6, static_cast<Eigen::Index>(basis.size()));
  Eigen::VectorXd dd(6);
  for (int j = 0; j < 6; ++j) dd(j) = to_d(T(dv(j) / norm));
  for (std::size_t m = 0; m < basis.size(); ++m)
    for (int j = 0; j < 6; ++j) B(j, static_cast<Eigen::Index>(m)) = basis[m][static_cast<std::size_t>(j)].get_d();
  if (!dd.allFinite() || !B.allFinite()) return false;  // directions beyond the double range: no projection
  const Eigen::VectorXd z = B.colPivHouseholderQr().solve(dd);
  if (!z.allFinite()) return false;
  Certificate d;
  d.verdict = Verdict::NotFC;
  d.stage = "marginal";
  for (int j = 0; j < 6; ++j) {
    Q s = 0;
    for (std::size_t m = 0; m < basis.size(); ++m)
      s += exact_q(z(static_cast<Eigen::Index>(m))) * basis[m][static_cast<std::size_t>(j)];
    d.direction[static_cast<std::size_t>(j)] = s;
  }
  if (!o.valid(idx, d)) return false;
  out = std::move(d);
  return true;
}

}  // namespace

namespace {
// Badly scaled grasps (coordinates far from 1: the fuzzer's exponents class) overflow or underflow the double barrier.
// FC is invariant under scaling a normal by a positive factor (its cone is the same set) and all positions by a
// common one (p → s p: the same forces balance; a direction (a, b) becomes (a, b / s)), so such a grasp is decided on
// a copy scaled by powers of two (exact, or not done), and the certificate mapped back and re-checked on the input.
bool badly_scaled(double m) { return m > 0 && (m < 0x1p-30 || m > 0x1p30); }
int scale_exponent(const std::vector<double>& xs) {  // k with max |x| · 2^-k in [1, 2) when exact for all, else 0
  double m = 0;
  for (double x : xs) m = std::max(m, std::fabs(x));
  if (!(m > 0) || !std::isfinite(m)) return 0;
  const int k = std::ilogb(m);
  for (double x : xs)
    if (std::ldexp(std::ldexp(x, -k), k) != x) return 0;
  return k;
}
}  // namespace

Certificate CompleteOracle::decide(const std::vector<std::uint32_t>& idx, int max_bits) const {
  for (auto i : idx)
    if (i >= q_.size()) throw std::out_of_range("complete: contact index out of range");
  if (idx.empty()) throw std::invalid_argument("complete: a grasp needs at least one contact");
  {
    std::vector<double> ps;
    bool bad = false;
    for (auto i : idx) {
      const Contact& k = cs_.contacts[i];
      ps.insert(ps.end(), k.p.begin(), k.p.end());
      bad = bad || badly_scaled(std::max({std::fabs(k.n[0]), std::fabs(k.n[1]), std::fabs(k.n[2])}));
    }
    double mp = 0;
    for (double x : ps) mp = std::max(mp, std::fabs(x));
    bad = bad || badly_scaled(mp);
    if (bad) {
      ContactSet sc;
      sc.dim = 3;
      sc.mu = cs_.mu;
      const int kp = scale_exponent(ps);
      bool changed = kp != 0;
      for (auto i : idx) {
        Contact k = cs_.contacts[i];
        const int kn = scale_exponent({k.n[0], k.n[1], k.n[2]});
        changed = changed || kn != 0;
        for (int d = 0; d < 3; ++d) k.p[d] = std::ldexp(k.p[d], -kp), k.n[d] = std::ldexp(k.n[d], -kn);
        sc.contacts.push_back(k);
      }
      if (changed) {
        std::vector<std::uint32_t> all(idx.size());
        for (std::uint32_t j = 0; j < all.size(); ++j) all[j] = j;
        Certificate c = CompleteOracle(sc).decide(all, max_bits);  // well scaled now: no further rescaling
        if (c.verdict == Verdict::NotFC) {
          const mpq_class s = kp >= 0 ? mpq_class(1) / (mpz_class(1) << static_cast<unsigned>(kp))
                                      : mpq_class(mpz_class(1) << static_cast<unsigned>(-kp));
          for (int d = 3; d < 6; ++d) c.direction[static_cast<std::size_t>(d)] *= s;
        }
        if (c.verdict == Verdict::Undecided || valid(idx, c)) return c;
        // a mapped certificate that fails on the input would be a bug of the mapping: decide unscaled instead
      }
    }
  }
  Certificate c;
  const bool ray = sgn(mu_) == 0;
  // 1. rank.
  if (!rank6(idx)) {
    c.verdict = Verdict::NotFC;
    if (!ray) {
      c.stage = "collinear";
      const Q3& p0 = q_[idx[0]].p;
      Q3 b{Q(1), Q(0), Q(0)};
      for (auto j : idx) {
        const Q3& pj = q_[j].p;
        const Q3 d{pj[0] - p0[0], pj[1] - p0[1], pj[2] - p0[2]};
        if (!is_zero(d)) {
          b = d;
          break;
        }
      }
      const Q3 a = cross(b, p0);  // u_i = −b × p_0 + b × p_i = b × (p_i − p_0) = 0
      c.direction = {-a[0], -a[1], -a[2], b[0], b[1], b[2]};
    } else {
      c.stage = "rank";
      QMat w;
      for (auto i : idx) {
        const auto& x = q_[i];
        const Q3 t = cross(x.p, x.n);
        w.push_back({x.n[0], x.n[1], x.n[2], t[0], t[1], t[2]});
      }
      const QMat ns = null_space(w, 6);  // v·w_i = 0 for every i
      for (int d = 0; d < 6; ++d) c.direction[static_cast<std::size_t>(d)] = ns.at(0)[static_cast<std::size_t>(d)];
    }
    if (!valid(idx, c)) throw std::logic_error("complete: rank certificate failed its own check");
    return c;
  }
  if (ray && idx.size() == 6) {  // six independent wrenches never positively span R⁶: v = −W⁻ᵀ 1
    QMat w;
    for (auto i : idx) {
      const auto& x = q_[i];
      const Q3 t = cross(x.p, x.n);
      w.push_back({x.n[0], x.n[1], x.n[2], t[0], t[1], t[2]});
    }
    std::vector<Q> v;
    solve(w, std::vector<Q>(6, Q(-1)), v);
    c.verdict = Verdict::NotFC;
    c.stage = "rank";
    for (int d = 0; d < 6; ++d) c.direction[static_cast<std::size_t>(d)] = v[static_cast<std::size_t>(d)];
    if (!valid(idx, c)) throw std::logic_error("complete: six-wrench certificate failed its own check");
    return c;
  }
  Grasp g{&q_, idx, ray};
  const QMat G = grasp_map(g);
  // 2. the barrier path at rising precision.
  bool degenerate = false;
  // After each precision, the marginal projection of its last direction (see marginal_stage).
  Vec<double> d53;
  if (barrier_stage<double>(*this, idx, G, c, &d53, &degenerate)) return c.stage = "barrier/53", c;
  if (marginal_stage<double>(*this, idx, d53, 1e-7, c)) return c;
  if (max_bits >= 113) {
    Vec<Mp113> d113;
    if (barrier_stage<Mp113>(*this, idx, G, c, &d113, &degenerate)) return c.stage = "barrier/113", c;
    if (marginal_stage<Mp113>(*this, idx, d113, Mp113(1e-15), c)) return c;
  }
  if (max_bits >= 256) {
    Vec<Mp256> d256;
    if (barrier_stage<Mp256>(*this, idx, G, c, &d256, &degenerate)) return c.stage = "barrier/256", c;
    if (marginal_stage<Mp256>(*this, idx, d256, Mp256(1e-30), c)) return c;
  }
  // Degenerate normalisation: Σ c_i·y_i is a combination of the rows of G, i.e. Gᵀv = c for some v; then −v is a
  // strict not-FC direction (u_i = −n_i).
  if (degenerate) {
    QMat Gt(G[0].size(), std::vector<Q>(6));
    for (std::size_t a = 0; a < 6; ++a)
      for (std::size_t j = 0; j < G[0].size(); ++j) Gt[j][a] = G[a][j];
    std::vector<Q> rhs;
    for (auto i : idx) {
      if (ray) rhs.push_back(q_[i].nn);
      else rhs.insert(rhs.end(), q_[i].n.begin(), q_[i].n.end());
    }
    std::vector<Q> v;
    if (solve_any(Gt, rhs, 6, v)) {
      Certificate d;
      d.verdict = Verdict::NotFC;
      d.stage = "rank";
      for (int j = 0; j < 6; ++j) d.direction[static_cast<std::size_t>(j)] = -v[static_cast<std::size_t>(j)];
      if (valid(idx, d)) return d;
    }
  }
  c = Certificate{};
  c.verdict = Verdict::Undecided;
  c.stage = "none";
  return c;
}

void complete_batch(const ContactSet& cs, const std::vector<Quad>& quads, std::vector<Verdict>& verdicts,
                    std::vector<Certificate>* certs, int max_bits) {
  const CompleteOracle o(cs);
  verdicts.assign(quads.size(), Verdict::Undecided);
  if (certs) certs->assign(quads.size(), Certificate{});
  parallel_for(quads.size(), [&](std::size_t i) {
    const auto& q = quads[i];
    Certificate c = o.decide({q[0], q[1], q[2], q[3]}, max_bits);
    verdicts[i] = c.verdict;
    if (certs) (*certs)[i] = std::move(c);
  }, 32);
}

std::string certificate_json(const Quad& q, const Certificate& c) {
  std::string s = "{\"quad\":[" + std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2]) +
                  "," + std::to_string(q[3]) + "],\"verdict\":\"" + verdict_name(c.verdict) + "\",\"stage\":\"" +
                  c.stage + "\"";
  if (c.verdict == Verdict::FC) {
    s += ",\"forces\":[";
    for (std::size_t i = 0; i < c.forces.size(); ++i) {
      s += i ? ",[" : "[";
      for (std::size_t d = 0; d < 3; ++d) s += (d ? ",\"" : "\"") + rational_string(c.forces[i][d]) + "\"";
      s += "]";
    }
    s += "]";
  } else if (c.verdict == Verdict::NotFC) {
    s += ",\"direction\":[";
    for (std::size_t d = 0; d < 6; ++d) s += (d ? ",\"" : "\"") + rational_string(c.direction[d]) + "\"";
    s += "]";
  }
  return s + "}";
}

Method make_complete() {
  Method m;
  m.info = {"complete", Tier::Oracle, Contract::DecidesFC, Domain::SpatialFrictional,
            "seed 000 §7.1 (Han et al.), seed 004 Prop. 1: certified quadratic-cone FC (exact checks)",
            {"spatial-oracle", "judge"}};
  m.decide = [](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    complete_batch(cs, qs, out, nullptr, 256);
  };
  m.certify = [](const ContactSet& cs, const Quads& qs, int max_bits, bool with_certificates, CertifiedBatch& out) {
    std::vector<Certificate> certs;
    complete_batch(cs, qs, out.verdicts, &certs, max_bits);
    out.stages.resize(qs.size());
    out.certificates.clear();
    for (std::size_t i = 0; i < qs.size(); ++i) {
      out.stages[i] = certs[i].stage;
      if (with_certificates) out.certificates.push_back(certificate_json(qs[i], certs[i]));
    }
  };
  return m;
}

}  // namespace fcv::orc
