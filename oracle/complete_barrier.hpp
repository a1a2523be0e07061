// oracle/complete_barrier.hpp — the barrier method behind `complete`'s candidates, templated on the scalar (double,
// MPFR labelled 113 and 256, i.e. 377 and 852 bits, through Boost.Multiprecision and Eigen), and the marginal projection of its last dual
// direction. Included only by complete_barrier_53/113/256.cpp; see oracle/complete.hpp for the method.
#pragma once
#include <mpfr.h>

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <limits>

#include "model/exact_number.hpp"
#include "oracle/complete_stages.hpp"

namespace fcv::orc::cq {

namespace bmp = boost::multiprecision;
// Fixed precision, limbs on the stack: no allocation per temporary (1.7x faster than allocate_dynamic, same values).
using Mp113 = bmp::number<bmp::mpfr_float_backend<113, bmp::allocate_stack>, bmp::et_off>;  // 113 decimal digits: 377 bits
using Mp256 = bmp::number<bmp::mpfr_float_backend<256, bmp::allocate_stack>, bmp::et_off>;  // 256 decimal digits: 852 bits

template <class T> using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T> using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

inline Q to_q(double x) { return exact_q(x); }
template <unsigned P, bmp::mpfr_allocation_type A>
Q to_q(const bmp::number<bmp::mpfr_float_backend<P, A>, bmp::et_off>& x) {
  Q q;
  mpfr_get_q(q.get_mpq_t(), x.backend().data());
  return q;
}
inline double to_d(double x) { return x; }
template <unsigned P, bmp::mpfr_allocation_type A>
double to_d(const bmp::number<bmp::mpfr_float_backend<P, A>, bmp::et_off>& x) {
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

// The barrier at scalar T, then the marginal projection of its last direction with tolerance `tol`.
template <class T>
bool barrier_stages(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                    bool* degenerate, const T& tol, const char* stage) {
  Vec<T> last;
  if (barrier_stage<T>(o, idx, G, out, &last, degenerate)) {
    out.stage = stage;
    return true;
  }
  return marginal_stage<T>(o, idx, last, tol, out);
}

}  // namespace fcv::orc::cq
