// exact/pencils.cpp — see pencils.hpp.
#include "exact/pencils.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <array>

#include "exact/planar_fc_memo.hpp"
#include "exact/wrench_cache.hpp"
#include "model/filtered.hpp"

namespace fcv::ex {

namespace {
using M = CGAL::Mpzf;
}  // namespace

Pencils::Pencils(const std::vector<PlanarWrenchExpr>& w_) : n_(static_cast<std::uint32_t>(w_.size())) {
  // in the default rounding mode: Orientations sets its own for the interval stage
  std::vector<std::array<M, 3>> exact_;
  for (const auto& e : w_) exact_.push_back({M(e.fx), M(e.fy), M(e.a) * M(e.b) - M(e.c) * M(e.d)});
    pos_.assign(static_cast<std::size_t>(n_) * n_, 0);
    h_.assign(static_cast<std::size_t>(n_) * n_, 0);
    groups_.assign(n_, 1);  // (an apex whose every other wrench is parallel to it has no lines: never used)
    if (n_ < 2) return;
    const Orientations orient(w_);
    SignStats stats;
    std::vector<Orientations::Cross> cr(n_);
    std::vector<std::uint32_t> order;
    std::vector<std::int8_t> online(n_);
    for (std::uint32_t c = 0; c < n_; ++c) {
      std::uint32_t* pos = pos_.data() + static_cast<std::size_t>(c) * n_;
      std::int8_t* h = h_.data() + static_cast<std::size_t>(c) * n_;
      auto parallel = [&](std::uint32_t x) {  // w_x ∥ w_c (or equal): the exact cross product is zero
        const auto& u = exact_[c];
        const auto& v = exact_[x];
        return CGAL::sign(u[1] * v[2] - u[2] * v[1]) == 0 && CGAL::sign(u[2] * v[0] - u[0] * v[2]) == 0 &&
               CGAL::sign(u[0] * v[1] - u[1] * v[0]) == 0;
      };
      // sign det(w_c, w_x, w_y) = sign w_y · (w_c × w_x)
      auto det = [&](std::uint32_t x, std::uint32_t y) {
        return filtered([&] { return certain_sign(orient.filtered_sign(cr[x], y)); },
                        [&] { return orient.exact_sign(c, x, y, stats); }, nullptr);
      };
      order.clear();
      {
        CGAL::Protect_FPU_rounding<true> guard;
        for (std::uint32_t x = 0; x < n_; ++x)
          if (x != c) cr[x] = orient.cross(c, x);
      }
      std::uint32_t ref = n_;
      for (std::uint32_t x = 0; x < n_; ++x) {
        if (x == c) continue;
        bool zero_cross;
        {
          CGAL::Protect_FPU_rounding<true> guard;
          zero_cross = cr[x].lo[0] <= 0 && cr[x].hi[0] >= 0 && cr[x].lo[1] <= 0 && cr[x].hi[1] >= 0 &&
                       cr[x].lo[2] <= 0 && cr[x].hi[2] >= 0;
        }
        if (zero_cross && parallel(x)) continue;  // h = 0: no line
        if (ref == n_) ref = x;
        order.push_back(x);
      }
      if (ref == n_) continue;
      for (std::uint32_t x : order) {
        const int s = x == ref ? 0 : det(ref, x);
        online[x] = s == 0;
        if (s != 0) {
          h[x] = static_cast<std::int8_t>(s);
        } else {  // on the reference line: the sign of g_x · g_r = (w_c × w_x)·(w_c × w_r)
          const auto& u = exact_[c];
          auto cross = [&](std::uint32_t y) {
            const auto& v = exact_[y];
            return std::array<M, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
          };
          const auto gx = cross(x), gr = cross(ref);
          h[x] = static_cast<std::int8_t>(CGAL::sign(gx[0] * gr[0] + gx[1] * gr[1] + gx[2] * gr[2]));
        }
      }
      // u_x before u_y: angle 0 (the reference line) first, then h_x h_y det(w_c, w_x, w_y) > 0
      auto before = [&](std::uint32_t x, std::uint32_t y) {
        if (online[x] || online[y]) return online[x] && !online[y];
        return h[x] * h[y] * det(x, y) > 0;
      };
      std::sort(order.begin(), order.end(), before);
      std::uint32_t rank = 0;
      for (std::size_t i = 0; i < order.size(); ++i) {
        if (i > 0 && before(order[i - 1], order[i])) ++rank;
        pos[order[i]] = rank;
      }
      groups_[c] = rank + 1;
    }
}

// The quadruples of one shard in lexicographic order, decided by decide(S_012, S_013, S_023, S_123)
// (exact/planar_fc_memo.hpp SpanRule, NaiveRule): S_ijk, S_ijl and S_ikl from the pencil of i, S_jkl from j's.
template <class Decide>
void Pencils::run_shard_by(Shard shard, BitVec& out, const Progress& progress, Decide decide) const {
  BitWriter bits(out);
  const std::uint32_t n = n_;
  for_each_anchor(n, false, progress, [&](std::uint32_t i, std::uint32_t j) {
    const std::uint32_t* pi = pos_.data() + static_cast<std::size_t>(i) * n;
    const std::uint32_t* pj = pos_.data() + static_cast<std::size_t>(j) * n;
    const std::int8_t* hi = h_.data() + static_cast<std::size_t>(i) * n;
    const std::int8_t* hj = h_.data() + static_cast<std::size_t>(j) * n;
    auto sg = [](std::uint32_t a, std::uint32_t b) { return a > b ? 1 : a < b ? -1 : 0; };  // sign(a − b)
    for (std::uint32_t k = j + 1; k < n; ++k) {
      const int s_ijk = hi[j] * hi[k] * sg(pi[k], pi[j]);
      for (std::uint32_t l = k + 1; l < n; ++l) {
        const int s_jkl = hj[k] * hj[l] * sg(pj[l], pj[k]);
        const int s_ikl = hi[k] * hi[l] * sg(pi[l], pi[k]);
        const int s_ijl = hi[j] * hi[l] * sg(pi[l], pi[j]);
        bits.push(decide(s_ijk, s_ijl, s_ikl, s_jkl));
      }
    }
  }, shard);
}

void Pencils::run_shard(Shard shard, BitVec& out, const Progress& progress) const {
  run_shard_by(shard, out, progress, SpanRule{});
}

void Pencils::run_shard_naive(Shard shard, bool corrected, BitVec& out, const Progress& progress) const {
  run_shard_by(shard, out, progress, NaiveRule{corrected});
}

std::shared_ptr<const Pencils> pencils_of(const std::vector<PlanarWrenchExpr>& w) { return cached_for<Pencils>(w); }

}  // namespace fcv::ex
