// exact/planar_fc_memo.cpp — see planar_fc_memo.hpp.
#include "exact/planar_fc_memo.hpp"
#include "exact/pencils.hpp"
#include "exact/wrench_cache.hpp"
#include "support/memory.hpp"

#include <atomic>

#include "model/filtered.hpp"
#include "model/stage_tally.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <array>
#include <cmath>
#include <cstring>
#include <mutex>

#include "support/parallel.hpp"

namespace fcv::ex {

namespace {

using I = CGAL::Interval_nt<false>;  // requires rounding towards +inf: Protect_FPU_rounding around every use

template <class N>
N det3(const N& ax, const N& ay, const N& at, const N& bx, const N& by, const N& bt, const N& cx, const N& cy,
       const N& ct) {
  const N m0 = by * ct - bt * cy;
  const N m1 = bx * ct - bt * cx;
  const N m2 = bx * cy - by * cx;
  return ax * m0 - ay * m1 + at * m2;
}

inline I torque_i(const PlanarWrenchExpr& w) { return I(w.a) * I(w.b) - I(w.c) * I(w.d); }

using M = CGAL::Mpzf;
M torque_mpzf(const PlanarWrenchExpr& w) { return M(w.a) * M(w.b) - M(w.c) * M(w.d); }

int orientation_mpzf(const PlanarWrenchExpr& a, const PlanarWrenchExpr& b, const PlanarWrenchExpr& c) {
  const M d = det3<M>(M(a.fx), M(a.fy), torque_mpzf(a), M(b.fx), M(b.fy), torque_mpzf(b), M(c.fx), M(c.fy),
                      torque_mpzf(c));
  return static_cast<int>(CGAL::sign(d));
}

// Interval filter; returns 2 when undecided. Caller holds the rounding-mode protector.
inline int orientation_interval(const PlanarWrenchExpr& a, const PlanarWrenchExpr& b, const PlanarWrenchExpr& c) {
  const I d = det3<I>(I(a.fx), I(a.fy), torque_i(a), I(b.fx), I(b.fy), torque_i(b), I(c.fx), I(c.fy), torque_i(c));
  if (d.inf() > 0) return 1;
  if (d.sup() < 0) return -1;
  if (d.inf() == 0 && d.sup() == 0) return 0;
  return 2;
}

// Exact sign of f.x·g.y − f.y·g.x for doubles, or 2 when a product is not finite or too small for its rounding
// error to be a double. Rounding to nearest is monotone, so distinct rounded products order the exact ones; equal
// rounded products are ordered by their exact errors (fma). A rounded product of 0 is exact only when a factor is
// 0: a product of two non-zero doubles that underflowed to ±0 (2^-1074 · 0.25) is below `tiny` like any other
// product too small for its error to be a double, and the sign is left to the exact stage.
int sign_cross2(double fx, double fy, double gx, double gy) {
  const double p1 = fx * gy, p2 = fy * gx;
  const double tiny = 0x1p-969;
  auto ok = [&](double p, double a, double b) {
    return std::isfinite(p) && (a == 0 || b == 0 || std::fabs(p) >= tiny);
  };
  if (!ok(p1, fx, gy) || !ok(p2, fy, gx)) return 2;
  if (p1 != p2) return p1 > p2 ? 1 : -1;
  const double e1 = std::fma(fx, gy, -p1), e2 = std::fma(fy, gx, -p2);
  return e1 > e2 ? 1 : e1 < e2 ? -1 : 0;
}

// Sign of x − y from enclosures of x and y; 2 when they overlap (and are not one and the same point).
int sign_difference(const std::array<double, 2>& x, const std::array<double, 2>& y) {
  if (x[1] < y[0]) return -1;
  if (x[0] > y[1]) return 1;
  if (x[0] == x[1] && y[0] == y[1] && x[0] == y[0]) return 0;
  return 2;
}

// det(w_i, w_j, w_k) when two of the three force parts are equal (2 when none are, or a sign is undecided):
// with f_i = f_j, subtracting row j from row i leaves (0, 0, τ_i − τ_j), so det = (τ_i − τ_j)·(f_j × f_k); the
// other two pairs by cyclic permutation. tau holds enclosures of the torques (about any one point).
int equal_force_sign(const std::vector<PlanarWrenchExpr>& w, const std::vector<std::array<double, 2>>& tau,
                     std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  auto same = [&](std::uint32_t x, std::uint32_t y) { return w[x].fx == w[y].fx && w[x].fy == w[y].fy; };
  auto rule = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {  // f_x = f_y: (τ_x − τ_y)·(f_y × f_z)
    const int c = sign_cross2(w[y].fx, w[y].fy, w[z].fx, w[z].fy);
    if (c == 0) return 0;
    const int d = sign_difference(tau[x], tau[y]);
    if (c == 2 || d == 2) return 2;
    return c * d;
  };
  if (same(i, j)) return rule(i, j, k);
  if (same(j, k)) return rule(j, k, i);
  if (same(i, k)) return rule(k, i, j);
  return 2;
}

}  // namespace

std::array<double, 2> torque_enclosure(const PlanarWrenchExpr& w, double ox, double oy) {
  // Mpzf::to_interval is an enclosure only when rounding to nearest: under upward rounding it returns a wrong point
  // interval for subnormal values (findints-exact built its signs inside such a guard; the planar libFuzzer
  // target found the wrong answer, tests/test_findints.cpp keeps the input)
  CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
  M t = torque_mpzf(w);
  if (ox != 0 || oy != 0) t = t - M(ox) * M(w.fy) + M(oy) * M(w.fx);
  const auto iv = t.to_interval();
  return {iv.first, iv.second};
}

std::array<double, 2> least_squares_centre(const std::vector<PlanarWrenchExpr>& w) {
  // minimise Σ (τ_i − o × f_i)², o × f = o_x f_y − o_y f_x, in double: any o gives the same signs
  double s_yy = 0, s_xx = 0, s_xy = 0, r_x = 0, r_y = 0;
  for (const auto& e : w) {
    const double t = e.a * e.b - e.c * e.d;
    s_yy += e.fy * e.fy, s_xx += e.fx * e.fx, s_xy += e.fx * e.fy;
    r_x += e.fy * t, r_y -= e.fx * t;
  }
  // normal equations [s_yy −s_xy; −s_xy s_xx] (o_x, o_y) = (r_x, r_y)
  const double det = s_yy * s_xx - s_xy * s_xy;
  const double ox = (r_x * s_xx + s_xy * r_y) / det, oy = (s_yy * r_y + s_xy * r_x) / det;
  if (!(std::fabs(det) > 1e-12 * (s_xx + s_yy) * (s_xx + s_yy)) || !std::isfinite(ox) || !std::isfinite(oy))
    return {0.0, 0.0};
  return {ox, oy};
}

int orientation(const PlanarWrenchExpr& a, const PlanarWrenchExpr& b, const PlanarWrenchExpr& c, SignStats* stats) {
  if (stats) ++stats->signs;
  return filtered([&] { return certain_sign(orientation_interval(a, b, c)); },
                  [&] {
                    if (stats) ++stats->fallbacks;
                    return orientation_mpzf(a, b, c);
                  },
                  &StageTally::mpzf);
}

Orientations::Orientations(const std::vector<PlanarWrenchExpr>& w) : w_(w) {
  CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);  // whatever the caller's mode
  // Orientation signs do not change when every torque is taken about another point o (the torque column minus
  // o_x·f_y plus o_y·f_x: a column operation). About the least-squares centre of the lines of action the torques
  // of a circle's contacts are tiny, and their tight enclosures let the interval filter decide nearly every
  // triple, which about the origin it cannot (the wrenches lie close to one plane).
  const auto o = least_squares_centre(w);
  tau_.resize(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) tau_[i] = torque_enclosure(w[i], o[0], o[1]);
}

Orientations::Cross Orientations::cross(std::uint32_t j, std::uint32_t k) const {
  const I bx(w_[j].fx), by(w_[j].fy), bt(tau_[j][0], tau_[j][1]);
  const I cx(w_[k].fx), cy(w_[k].fy), ct(tau_[k][0], tau_[k][1]);
  const I x = by * ct - bt * cy, y = bt * cx - bx * ct, z = bx * cy - by * cx;
  return {{x.inf(), y.inf(), z.inf()}, {x.sup(), y.sup(), z.sup()}};
}

int Orientations::filtered_sign(const Cross& c, std::uint32_t i) const {
  const I d = I(w_[i].fx) * I(c.lo[0], c.hi[0]) + I(w_[i].fy) * I(c.lo[1], c.hi[1]) +
              I(tau_[i][0], tau_[i][1]) * I(c.lo[2], c.hi[2]);
  return d.inf() > 0 ? 1 : d.sup() < 0 ? -1 : (d.inf() == 0 && d.sup() == 0) ? 0 : 2;
}

int Orientations::exact_sign(std::uint32_t i, std::uint32_t j, std::uint32_t k, SignStats& stats) const {
  // two equal force parts (contacts on one side of a polygon): det(w_i, w_j, w_k) = (τ_i − τ_j)·(f_j × f_k) after
  // subtracting row j from row i; both factors are signed exactly and cheaply (sign_cross2, sign_difference)
  const int s = equal_force_sign(w_, tau_, i, j, k);
  if (s != 2) {
    ++stats.equal_forces;
    stage_add(&StageTally::error_free);
    return s;
  }
  ++stats.fallbacks;
  stage_add(&StageTally::mpzf);
  return orientation_mpzf(w_[i], w_[j], w_[k]);
}

SignTable::SignTable(const std::vector<PlanarWrenchExpr>& w) : n_(static_cast<std::uint32_t>(w.size())) {
  c2_.resize(n_ + 1);
  c3_.resize(n_ + 1);
  for (std::uint32_t i = 0; i <= n_; ++i) {
    c2_[i] = binom(i, 2);
    c3_[i] = binom(i, 3);
  }
  s_.assign(binom(n_, 3), 0);
  const Orientations orient(w);
  // the signs in rank order (k, then j, then i): one cross product w_j × w_k serves every i < j; the fast stage
  // runs under filtered_batch's rounding guard, the exact one tallies its own stages (error-free, Mpzf)
  std::uint32_t i = 0, j = 1, k = 2;
  Orientations::Cross c{};
  if (n_ >= 3) {
    CGAL::Protect_FPU_rounding<true> guard;
    c = orient.cross(j, k);  // det(w_i, w_j, w_k) = w_i · (w_j × w_k)
  }
  filtered_batch(
      s_.size(),
      [&](std::uint64_t r) {
        const int s = orient.filtered_sign(c, i);
        s_[r] = static_cast<std::int8_t>(s);
        if (++i == j) {  // the next (j, k): a new cross product
          i = 0;
          if (++j == k) j = 1, ++k;
          if (k < n_) c = orient.cross(j, k);
        }
        return s != 2;
      },
      [&](std::uint64_t r) {
        const auto [a, b, d] = unrank3(r);
        s_[r] = static_cast<std::int8_t>(orient.exact_sign(a, b, d, stats_));
      },
      nullptr);
  stats_.signs = s_.size();

}

// Every quadruple in colex order, decided from its four signs by decide(S_012, S_013, S_023, S_123) (positions in
// the quadruple); a zero S_123 answers false in both rules below, so its run of i is written at once.
template <class Decide>
void SignTable::run_all_by(BitVec& out, const Progress& progress, Decide decide) const {
  BitWriter bits(out);
  for (std::uint32_t l = 3; l < n_; ++l) {
    for (std::uint32_t k = 2; k < l; ++k) {
      const std::int8_t* s_ikl = &s_[c3_[l] + c2_[k]];
      for (std::uint32_t j = 1; j < k; ++j) {
        const int s_jkl = s_[c3_[l] + c2_[k] + j];
        const std::int8_t* s_ijl = &s_[c3_[l] + c2_[j]];
        const std::int8_t* s_ijk = &s_[c3_[k] + c2_[j]];
        if (s_jkl == 0) {
          for (std::uint32_t i = 0; i < j; ++i) bits.push(false);
          continue;
        }
        for (std::uint32_t i = 0; i < j; ++i) bits.push(decide(s_ijk[i], s_ijl[i], s_ikl[i], s_jkl));
      }
    }
    progress(quad_count(l + 1), quad_count(n_));
  }
}

void SignTable::run_all(BitVec& out, const Progress& progress) const { run_all_by(out, progress, SpanRule{}); }

void SignTable::run_all_naive(bool corrected, BitVec& out, const Progress& progress) const {
  run_all_by(out, progress, NaiveRule{corrected});
}

LexSignTable::LexSignTable(const std::vector<PlanarWrenchExpr>& w) : n_(static_cast<std::uint32_t>(w.size())) {
  c2_.resize(n_ + 1);
  c3_.resize(n_ + 1);
  for (std::uint32_t i = 0; i <= n_; ++i) c2_[i] = binom(i, 2), c3_[i] = binom(i, 3);
  s_.assign(binom(n_, 3), 0);
  if (n_ < 3) return;
  const Orientations orient(w);
  parallel_for(n_ - 2, [&](std::size_t ai) {
    const auto a = static_cast<std::uint32_t>(ai);
    for (std::uint32_t b = a + 1; b + 1 < n_; ++b) {
      std::int8_t* r = const_cast<std::int8_t*>(row(a, b));
      Orientations::Cross c{};
      {
        CGAL::Protect_FPU_rounding<true> guard;
        c = orient.cross(a, b);
      }
      SignStats unused;
      filtered_batch(
          n_ - b - 1,
          [&](std::uint64_t x) {
            const auto cc = static_cast<std::uint32_t>(b + 1 + x);
            const int s = orient.filtered_sign(c, cc);
            r[cc] = static_cast<std::int8_t>(s);
            return s != 2;
          },
          [&](std::uint64_t x) {
            const auto cc = static_cast<std::uint32_t>(b + 1 + x);
            r[cc] = static_cast<std::int8_t>(orient.exact_sign(a, b, cc, unused));
          },
          nullptr);
    }
  }, 1);
}

// The quadruples of one shard in lexicographic order, decided by decide(S_012, S_013, S_023, S_123): for an anchor
// (i, j) and each k, the rows (i, j), (i, k) and (j, k) give the signs of every l > k in sequence.
template <class Decide>
void LexSignTable::run_shard_by(Shard shard, BitVec& out, const Progress& progress, Decide decide) const {
  BitWriter bits(out);
  const std::uint32_t n = n_;
  for_each_anchor(n, false, progress, [&](std::uint32_t i, std::uint32_t j) {
    const std::int8_t* rij = row(i, j);
    for (std::uint32_t k = j + 1; k < n; ++k) {
      const int s012 = rij[k];
      const std::int8_t* rik = k + 1 < n ? row(i, k) : nullptr;
      const std::int8_t* rjk = k + 1 < n ? row(j, k) : nullptr;
      for (std::uint32_t l = k + 1; l < n; ++l) bits.push(decide(s012, rij[l], rik[l], rjk[l]));
    }
  }, shard);
}

void LexSignTable::run_shard(Shard shard, BitVec& out, const Progress& progress) const {
  run_shard_by(shard, out, progress, SpanRule{});
}

void LexSignTable::run_shard_naive(Shard shard, bool corrected, BitVec& out, const Progress& progress) const {
  run_shard_by(shard, out, progress, NaiveRule{corrected});
}

std::shared_ptr<const LexSignTable> lex_sign_table(const std::vector<PlanarWrenchExpr>& w) {
  return cached_for<LexSignTable>(w);
}

namespace {
std::atomic<int> g_route{0};
}  // namespace

bool lex_table_fits(std::uint64_t n) {
  const int r = g_route.load();
  if (r != 0) return r == 1;
  return binom(n, 3) <= memory_limit() / 4;
}

void force_sign_route(int route) { g_route.store(route); }

void planar_fc_exact_shard(const std::vector<PlanarWrenchExpr>& w, Shard shard, BitVec& out, const Progress& progress) {
  if (lex_table_fits(w.size())) lex_sign_table(w)->run_shard(shard, out, progress);
  else pencils_of(w)->run_shard(shard, out, progress);
}

void naive_exact_shard(const std::vector<PlanarWrenchExpr>& w, bool corrected, Shard shard, BitVec& out,
                       const Progress& progress) {
  if (lex_table_fits(w.size())) lex_sign_table(w)->run_shard_naive(shard, corrected, out, progress);
  else pencils_of(w)->run_shard_naive(shard, corrected, out, progress);
}

bool planar_fc_exact(const ContactSet& cs, const Quad& q) {
  const auto& c = cs.contacts;
  const PlanarWrenchExpr w0 = exact_wrench_expr(c[q[0]]), w1 = exact_wrench_expr(c[q[1]]),
                         w2 = exact_wrench_expr(c[q[2]]), w3 = exact_wrench_expr(c[q[3]]);
  return fc_from_signs(orientation(w1, w2, w3), orientation(w0, w2, w3), orientation(w0, w1, w3),
                       orientation(w0, w1, w2));
}

void planar_fc_exact_all(const std::vector<PlanarWrenchExpr>& w, BitVec& out, const Progress& progress,
                         SignStats* stats) {
  SignTable t(w);
  t.run_all(out, progress);
  if (stats) *stats = t.stats();
}

SignStats orientation_signs_once(const std::vector<PlanarWrenchExpr>& w) {
  const auto n = static_cast<std::uint32_t>(w.size());
  const Orientations orient(w);
  SignStats stats;
  std::vector<std::uint32_t> uncertain;
  for (std::uint32_t k = 2; k < n; ++k)
    for (std::uint32_t j = 1; j < k; ++j) {  // the table's (k, j) order; one cross product per pair
      uncertain.clear();
      {
        CGAL::Protect_FPU_rounding<true> guard;
        const Orientations::Cross c = orient.cross(j, k);
        for (std::uint32_t i = 0; i < j; ++i)
          if (orient.filtered_sign(c, i) == 2) uncertain.push_back(i);
      }
      stage_add(&StageTally::interval, j - uncertain.size());
      for (std::uint32_t i : uncertain) orient.exact_sign(i, j, k, stats);
      stats.signs += j;
    }
  return stats;
}

void planar_fc_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress, SignStats* stats) {
  planar_fc_exact_all(exact_wrench_exprs(cs), out, progress, stats);
}

Method make_exact() {
  Method m = planar_method({"exact", Tier::Exact, Contract::DecidesFC, Domain::PlanarFrictionless,
                        "docs/background.md, seed 004 Lemma 1: memoised filtered exact signs", {"planar-exact", "judge"}},
                       planar_fc_exact,
                       [](const ContactSet& cs, BitVec& out, const Progress& p) { planar_fc_exact_all(cs, out, p); });
  m.decide_shard = [](const ContactSet& cs, Shard shard, BitVec& out, const Progress& p) {
    planar_fc_exact_shard(exact_wrench_exprs(cs), shard, out, p);
  };
  return m;
}
}  // namespace fcv::ex
