// exact/planar_fc_memo.cpp — see planar_fc_memo.hpp.
#include "exact/planar_fc_memo.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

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

}  // namespace

int orientation(const PlanarWrenchExpr& a, const PlanarWrenchExpr& b, const PlanarWrenchExpr& c, SignStats* stats) {
  int s;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    s = orientation_interval(a, b, c);
  }
  if (stats) ++stats->signs;
  if (s != 2) return s;
  if (stats) ++stats->fallbacks;
  return orientation_mpzf(a, b, c);
}

SignTable::SignTable(const std::vector<PlanarWrenchExpr>& w) : n_(static_cast<std::uint32_t>(w.size())) {
  c2_.resize(n_ + 1);
  c3_.resize(n_ + 1);
  for (std::uint32_t i = 0; i <= n_; ++i) {
    c2_[i] = binom(i, 2);
    c3_[i] = binom(i, 3);
  }
  s_.assign(binom(n_, 3), 0);
  std::vector<std::uint64_t> undecided;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    std::uint64_t r = 0;
    for (std::uint32_t k = 2; k < n_; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i, ++r) {
          const int s = orientation_interval(w[i], w[j], w[k]);
          if (s == 2) undecided.push_back(r);
          s_[r] = static_cast<std::int8_t>(s);
        }
  }
  stats_.signs = s_.size();
  stats_.fallbacks = undecided.size();
  // Exact fallback with the default rounding mode restored; recover (i, j, k) from the colex rank. Each wrench's
  // exact torque is computed once.
  std::vector<M> torque;
  if (!undecided.empty())
    for (const auto& e : w) torque.push_back(torque_mpzf(e));
  for (std::uint64_t r : undecided) {
    std::uint32_t k = 2;
    while (c3_[k + 1] <= r) ++k;
    std::uint64_t rest = r - c3_[k];
    std::uint32_t j = 1;
    while (c2_[j + 1] <= rest) ++j;
    const std::uint32_t i = static_cast<std::uint32_t>(rest - c2_[j]);
    const M d = det3<M>(M(w[i].fx), M(w[i].fy), torque[i], M(w[j].fx), M(w[j].fy), torque[j], M(w[k].fx),
                        M(w[k].fy), torque[k]);
    s_[r] = static_cast<std::int8_t>(CGAL::sign(d));
  }
}

void SignTable::run_all(BitVec& out, const Progress& progress) const {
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
        for (std::uint32_t i = 0; i < j; ++i)
          bits.push((s_ikl[i] == -s_jkl) & (s_ijl[i] == s_jkl) & (s_ijk[i] == -s_jkl));
      }
    }
    progress(quad_count(l + 1), quad_count(n_));
  }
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

void planar_fc_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress, SignStats* stats) {
  planar_fc_exact_all(exact_wrench_exprs(cs), out, progress, stats);
}

}  // namespace fcv::ex
