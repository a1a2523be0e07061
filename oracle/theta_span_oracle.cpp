// oracle/theta_span_oracle.cpp — see theta_span_oracle.hpp.
#include "oracle/theta_span_oracle.hpp"

#include <gmpxx.h>

#include <array>
#include <cmath>
#include <vector>

#include "model/exact_number.hpp"

namespace fcv::orc {

namespace {
using Q = mpq_class;
using Vq = std::array<Q, 3>;
using Vd = std::array<double, 3>;

Q det(const Vq& a, const Vq& b, const Vq& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
Vq q3(const Vd& v) { return {exact_q(v[0]), exact_q(v[1]), exact_q(v[2])}; }
bool fin(const Vd& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// Do four vectors positively span R³ (their four cofactors of one strict sign)? Returns that sign, or 0.
int spans(const Vq& u1, const Vq& u2, const Vq& u3, const Vq& u4) {
  const int s[4] = {sgn(det(u2, u3, u4)), -sgn(det(u1, u3, u4)), sgn(det(u1, u2, u4)), -sgn(det(u1, u2, u3))};
  return s[0] != 0 && s[0] == s[1] && s[0] == s[2] && s[0] == s[3] ? s[0] : 0;
}

// The sign table on four finite cones: Verdict FC (spans), or NotFC with a rational failing choice (verified).
ThetaSpanCertificate sign_table(const std::array<std::vector<Vq>, 4>& e) {
  int tau[4];
  for (int i = 0; i < 4; ++i) {
    int o[3], k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) o[k++] = j;
    int t = 0;
    const Vq* first[3] = {nullptr, nullptr, nullptr};
    Q first_d;
    for (const auto& a : e[o[0]])
      for (const auto& b : e[o[1]])
        for (const auto& c : e[o[2]]) {
          const Q d = det(a, b, c);
          const int s = sgn(d);
          std::array<Vq, 4> choice;
          if (s == 0) {  // a degenerate trihedron: this choice (any vector of the fourth cone) fails
            choice[o[0]] = a, choice[o[1]] = b, choice[o[2]] = c, choice[i] = e[i][0];
            if (spans(choice[0], choice[1], choice[2], choice[3]) == 0) return {Verdict::NotFC, "edge-choice"};
            return {Verdict::Undecided, "none"};
          }
          if (t == 0) {
            t = s, first[0] = &a, first[1] = &b, first[2] = &c, first_d = d;
            continue;
          }
          if (s == t) continue;
          // two edge triples of opposite signs: walk from the first to this one a vector at a time; where the sign
          // flips, the positive combination α x + β x' of the two edges has determinant 0 (rational).
          Vq cur[3] = {*first[0], *first[1], *first[2]};
          const Vq tgt[3] = {a, b, c};
          Q dcur = first_d;
          for (int w = 0; w < 3; ++w) {
            Vq nxt[3] = {cur[0], cur[1], cur[2]};
            nxt[w] = tgt[w];
            const Q dn = det(nxt[0], nxt[1], nxt[2]);
            if (sgn(dn) == 0 || sgn(dn) != sgn(dcur)) {
              Vq mid[3] = {cur[0], cur[1], cur[2]};
              if (sgn(dn) == 0) mid[w] = tgt[w];
              else {  // |dn|·dcur + |dcur|·dn = 0 for opposite signs
                const Q al = abs(dn), be = abs(dcur);
                for (int d = 0; d < 3; ++d) mid[w][d] = al * cur[w][d] + be * tgt[w][d];
              }
              choice[o[0]] = mid[0], choice[o[1]] = mid[1], choice[o[2]] = mid[2], choice[i] = e[i][0];
              if (sgn(det(mid[0], mid[1], mid[2])) == 0 && spans(choice[0], choice[1], choice[2], choice[3]) == 0)
                return {Verdict::NotFC, "vanishing-choice"};
              return {Verdict::Undecided, "none"};
            }
            cur[w] = tgt[w];
            dcur = dn;
          }
          return {Verdict::Undecided, "none"};
        }
    tau[i] = t;
  }
  const int xi[4] = {tau[0], -tau[1], tau[2], -tau[3]};
  if (xi[0] == xi[1] && xi[0] == xi[2] && xi[0] == xi[3]) return {Verdict::FC, "sign-table"};
  // each determinant sign-definite but the pattern is not a spanning one: any edge choice fails
  if (spans(e[0][0], e[1][0], e[2][0], e[3][0]) == 0) return {Verdict::NotFC, "edge-choice"};
  return {Verdict::Undecided, "none"};
}

// Unit normal and a tangent frame in double (the oracle's own; only used to place candidate vectors).
void frame(const Vd& n, Vd& u, Vd& t1, Vd& t2) {
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  u = {n[0] / l, n[1] / l, n[2] / l};
  const Vd a = std::fabs(u[0]) < 0.6 ? Vd{1, 0, 0} : Vd{0, 1, 0};
  t1 = {u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2], u[0] * a[1] - u[1] * a[0]};
  const double l1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (auto& x : t1) x /= l1;
  t2 = {u[1] * t1[2] - u[2] * t1[1], u[2] * t1[0] - u[0] * t1[2], u[0] * t1[1] - u[1] * t1[0]};
}
Vd on_circle(const Vd& u, const Vd& t1, const Vd& t2, double r, double phi) {
  Vd v;
  for (int d = 0; d < 3; ++d) v[d] = u[d] + r * (std::cos(phi) * t1[d] + std::sin(phi) * t2[d]);
  return v;
}
// y in the closed round cone about n: y·n ≥ 0 and (1+μ²)(y·n)² ≥ |y|²|n|²·… i.e. μ(y·n) ≥ |y × n|.
bool in_round_cone(const Vq& y, const Vq& n, const Q& mu) {
  const Q yn = y[0] * n[0] + y[1] * n[1] + y[2] * n[2];
  if (sgn(yn) < 0) return false;
  const Q yy = y[0] * y[0] + y[1] * y[1] + y[2] * y[2], nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  return (1 + mu * mu) * yn * yn >= yy * nn;
}
// The round cone about n lies in { y : g·y ≥ 0 }: g·n ≥ 0 and (1+μ²)(g·n)² ≥ μ²|g|²|n|².
bool cone_in_halfspace(const Vq& g, const Vq& n, const Q& mu) {
  const Q gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  if (sgn(gn) < 0) return false;
  const Q gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2], nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  return (1 + mu * mu) * gn * gn >= mu * mu * gg * nn;
}
Vq cross(const Vq& a, const Vq& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace

ThetaSpanCertificate theta_span_pyramid_oracle(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q) {
  std::array<std::vector<Vq>, 4> e;
  for (int i = 0; i < 4; ++i) {
    const ponce::Pyramid p = ponce::pyramid_of(cs.contacts[q[i]], cs.mu, spec);
    if (!ponce::finite_pyramid(p)) return {Verdict::Undecided, "none"};
    for (const auto& x : p.edges) e[i].push_back(q3(x));
  }
  return sign_table(e);
}

ThetaSpanCertificate theta_span_round_oracle(const ContactSet& cs, const Quad& q) {
  const Q mu = exact_q(cs.mu);
  std::array<Vq, 4> nq;
  std::array<Vd, 4> nd, u, t1, t2;
  for (int i = 0; i < 4; ++i) {
    const auto& c = cs.contacts[q[i]].n;
    nd[i] = {c[0], c[1], c[2]};
    nq[i] = q3(nd[i]);
    frame(nd[i], u[i], t1[i], t2[i]);
  }
  const int axes = spans(nq[0], nq[1], nq[2], nq[3]);
  if (axes == 0) return {Verdict::NotFC, "axes"};
  // "does not span": per triple, the boundary choice minimising the cofactor's sign-adjusted determinant
  const double r_in = cs.mu * (1.0 - 1e-6);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 4; ++i) {
    int o[3], k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) o[k++] = j;
    const int tau = sgn(det(nq[o[0]], nq[o[1]], nq[o[2]]));
    auto value = [&](const double* ph) {
      const Vd a = on_circle(u[o[0]], t1[o[0]], t2[o[0]], r_in, ph[0]);
      const Vd b = on_circle(u[o[1]], t1[o[1]], t2[o[1]], r_in, ph[1]);
      const Vd c = on_circle(u[o[2]], t1[o[2]], t2[o[2]], r_in, ph[2]);
      const double d = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                       a[2] * (b[0] * c[1] - b[1] * c[0]);
      return tau * d;
    };
    double best[3] = {0, 0, 0}, bv = 1e300;
    const int G = 12;
    for (int x = 0; x < G; ++x)
      for (int y = 0; y < G; ++y)
        for (int z = 0; z < G; ++z) {
          const double ph[3] = {2 * pi * x / G, 2 * pi * y / G, 2 * pi * z / G};
          const double v = value(ph);
          if (v < bv) bv = v, best[0] = ph[0], best[1] = ph[1], best[2] = ph[2];
        }
    for (double step = pi / G; step > 1e-7; step *= 0.5)
      for (int rep = 0; rep < 4; ++rep)
        for (int w = 0; w < 3; ++w)
          for (int sgn_ = -1; sgn_ <= 1; sgn_ += 2) {
            double ph[3] = {best[0], best[1], best[2]};
            ph[w] += sgn_ * step;
            const double v = value(ph);
            if (v < bv) bv = v, best[0] = ph[0], best[1] = ph[1], best[2] = ph[2];
          }
    if (bv > 0) continue;
    std::array<Vq, 4> ch;
    bool finite = true;
    for (int w = 0; w < 3; ++w) finite = finite && fin(on_circle(u[o[w]], t1[o[w]], t2[o[w]], r_in, best[w]));
    if (!finite) continue;
    for (int w = 0; w < 3; ++w) ch[o[w]] = q3(on_circle(u[o[w]], t1[o[w]], t2[o[w]], r_in, best[w]));
    ch[i] = nq[i];
    bool inside = true;
    for (int w = 0; w < 3; ++w) inside = inside && in_round_cone(ch[o[w]], nq[o[w]], mu);
    if (inside && spans(ch[0], ch[1], ch[2], ch[3]) == 0) return {Verdict::NotFC, "boundary-choice"};
  }
  // "spans": rational pyramids containing the cones, refined
  for (int M = 8; M <= 32; M *= 2) {
    std::array<std::vector<Vq>, 4> e;
    bool contained = true;
    const double r_out = std::max(cs.mu, 1e-300) / std::cos(pi / M) * (1.0 + 1e-9) + 1e-12;
    for (int i = 0; i < 4 && contained; ++i) {
      for (int k = 0; k < M; ++k) {
        const Vd y = on_circle(u[i], t1[i], t2[i], r_out, 2 * pi * k / M);
        if (!fin(y)) return {Verdict::Undecided, "none"};
        e[i].push_back(q3(y));
      }
      for (int k = 0; k < M && contained; ++k) {
        const Vq g = cross(e[i][k], e[i][(k + 1) % M]);
        contained = cone_in_halfspace(g, nq[i], mu);
        for (int j = 0; j < M && contained; ++j) {
          const Q gy = g[0] * e[i][j][0] + g[1] * e[i][j][1] + g[2] * e[i][j][2];
          contained = sgn(gy) >= 0;
        }
      }
    }
    if (!contained) continue;
    const ThetaSpanCertificate t = sign_table(e);
    if (t.verdict == Verdict::FC) return {Verdict::FC, "enclosure-" + std::to_string(M)};
  }
  return {Verdict::Undecided, "none"};
}

namespace {
Method oracle_method(const std::string& reading, const std::string& source,
                     std::function<Verdict(const ContactSet&, const Quad&)> one) {
  Method m;
  m.info = {"ponce-thetaspan-" + reading + "-oracle", Tier::Oracle, Contract::DecidesFC, Domain::SpatialFrictional,
            source, {"ponce", "theta-span"}};
  m.info.property = "theta-span:" + reading;
  m.decide = batch_of_verdicts(std::move(one));
  m.concurrent = true;
  m.batch = 256;
  return m;
}
}  // namespace

Method make_theta_span_pyramid_oracle(const ponce::PyramidSpec& spec) {
  return oracle_method(ponce::pyramid_label(spec),
                       "Def. 6 on the " + ponce::pyramid_label(spec) +
                           " pyramids: every choice positively spans (4m^3 edge determinants over Q), certified",
                       [spec](const ContactSet& cs, const Quad& q) { return theta_span_pyramid_oracle(spec, cs, q).verdict; });
}

Method make_theta_span_round_oracle() {
  return oracle_method("round",
                       "Def. 6 on round cones: rational failing choice, or rational enclosing pyramids that span "
                       "(exact), else undecided",
                       [](const ContactSet& cs, const Quad& q) { return theta_span_round_oracle(cs, q).verdict; });
}

}  // namespace fcv::orc
