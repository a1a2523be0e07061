// oracle/complete.cpp — see complete.hpp. Exact checks over Q (GMP); candidates from the barrier stages of
// complete_stages.hpp (double, then MPFR at 377 and 852 bits), each in its own translation unit.
#include "oracle/complete.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/exact_number.hpp"
#include "oracle/complete_linalg.hpp"
#include "oracle/complete_stages.hpp"
#include "support/parallel.hpp"

namespace fcv::orc {

using namespace cq;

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
  // After each precision, the marginal projection of its last direction (oracle/complete_stages.hpp).
  if (barrier_stages_53(*this, idx, G, c, &degenerate)) return c;
  if (max_bits >= 113 && barrier_stages_113(*this, idx, G, c, &degenerate)) return c;
  if (max_bits >= 256 && barrier_stages_256(*this, idx, G, c, &degenerate)) return c;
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
