// exact/findints_exact.cpp — see findints_exact.hpp.
#include "exact/findints_exact.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "exact/pencils.hpp"
#include "exact/planar_fc_memo.hpp"
#include "model/filtered.hpp"
#include "model/stage_tally.hpp"
#include "algo/box_search.hpp"
#include "model/wrench.hpp"

namespace fcv::ex {

namespace {

using I = CGAL::Interval_nt<false>;
using M = CGAL::Mpzf;

class Engine {
 public:
  Engine(const ContactSet& cs, bool faithful)
      : faithful_(faithful),
        w_(exact_wrench_exprs(cs)),
        n_(static_cast<std::uint32_t>(w_.size())),
        pencils_(w_),
        search_(static_cast<std::uint32_t>(cs.size())) {
    for (const auto& e : w_) {
      exact_.push_back({M(e.fx), M(e.fy), M(e.a) * M(e.b) - M(e.c) * M(e.d)});
    }
    gram_.resize(static_cast<std::size_t>(n_) * n_);
    std::vector<std::array<double, 2>> tau;
    for (const auto& e : w_) tau.push_back(torque_enclosure(e));
    {
      CGAL::Protect_FPU_rounding<true> guard;
      std::vector<std::array<I, 3>> wi;
      for (std::uint32_t i = 0; i < n_; ++i) wi.push_back({I(w_[i].fx), I(w_[i].fy), I(tau[i][0], tau[i][1])});
      for (std::uint32_t i = 0; i < n_; ++i)
        for (std::uint32_t j = 0; j < n_; ++j) {
          const I g = wi[i][0] * wi[j][0] + wi[i][1] * wi[j][1] + wi[i][2] * wi[j][2];
          gram_[static_cast<std::size_t>(i) * n_ + j] = {g.inf(), g.sup()};
        }
    }
    stride_ = n_ + 8;
    ka_.resize(7 * stride_), kb_.resize(7 * stride_), idx_.resize(7 * stride_);
    flags_.resize(n_);
  }

  // built from these wrenches, in this reading (EnginePool)
  bool same(const std::vector<PlanarWrenchExpr>& w, bool faithful) const {
    return faithful == faithful_ && w.size() == w_.size() &&
           std::memcmp(w.data(), w_.data(), w.size() * sizeof(PlanarWrenchExpr)) == 0;
  }

  // anchors in lexicographic order (streams), or colexicographic (bit vectors; fcv::for_each_anchor)
  template <class Sink>
  void run(Sink& sink, const Progress& progress, bool colex = false, Shard shard = {}) {
    for_each_anchor(n_, colex, progress, [&](std::uint32_t i, std::uint32_t j) { findints(i, j, sink); }, shard);
  }

 private:
  // The pencils of the apexes (exact/pencils.hpp): sign det(w_c, w_x, w_y) = h_x · h_y · sign(pos_y − pos_x).
  std::uint32_t pos(std::uint32_t c, std::uint32_t x) const { return pencils_.pos(c, x); }
  int h(std::uint32_t c, std::uint32_t x) const { return pencils_.h(c, x); }

  I gram_i(std::uint32_t i, std::uint32_t j) const {
    const auto& g = gram_[static_cast<std::size_t>(i) * n_ + j];
    return I(g[0], g[1]);
  }
  M dot_exact(std::uint32_t i, std::uint32_t j) const {
    const auto& a = exact_[i];
    const auto& b = exact_[j];
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  // sign((w_a·w)‖w_b‖ + (w_b·w)‖w_a‖): interval filter (caller holds the rounding guard); 2 = undecided
  int flag_filtered(std::uint32_t a, std::uint32_t b, std::uint32_t q, const I& norm_a, const I& norm_b) const {
    const I v = gram_i(a, q) * norm_b + gram_i(b, q) * norm_a;
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
    return 2;
  }
  int flag_exact(std::uint32_t a, std::uint32_t b, std::uint32_t q) const {
    const M x = dot_exact(a, q), y = dot_exact(b, q);
    const int sx = CGAL::sign(x), sy = CGAL::sign(y);
    if (sx >= 0 && sy >= 0) return (sx > 0 || sy > 0) ? 1 : 0;
    if (sx <= 0 && sy <= 0) return -1;
    // x√B + y√A with x, y of opposite signs: the sign of the larger square wins
    const M lhs = x * x * dot_exact(b, b), rhs = y * y * dot_exact(a, a);
    const int c = CGAL::sign(lhs - rhs);
    if (c == 0) return 0;
    return c > 0 ? sx : sy;
  }

  template <class Sink>
  void findints(std::uint32_t a, std::uint32_t b, Sink& sink) {
    const int hab = h(a, b);
    if (hab == 0) return;  // w_b ∥ w_a: every point is on the f'_y axis
    const std::uint32_t pab = pos(a, b), pba = pos(b, a), ga = pencils_.groups(a), gb = pencils_.groups(b);
    undecided_.clear();  // the contacts whose flag the filter decides: not on the axis
    for (std::uint32_t q = b + 1; q < n_; ++q) {
      if (pos(a, q) == pab || h(a, q) == 0) flags_[q] = 3;  // det(w_a, w_b, w_q) = 0: on the axis
      else undecided_.push_back(q);
    }
    I norm_a, norm_b;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      norm_a = CGAL::sqrt(gram_i(a, a)), norm_b = CGAL::sqrt(gram_i(b, b));
    }
    filtered_batch(
        undecided_.size(),
        [&](std::uint64_t k) {
          const std::uint32_t q = undecided_[k];
          flags_[q] = static_cast<std::int8_t>(flag_filtered(a, b, q, norm_a, norm_b));
          return flags_[q] != 2;
        },
        [&](std::uint64_t k) { flags_[undecided_[k]] = static_cast<std::int8_t>(flag_exact(a, b, undecided_[k])); },
        &StageTally::mpzf);
    // Buckets (0 L−, 1 R−, 2 L+, 3 R+, 4 L0, 5 R0, 6 on the axis) with two integer coordinates per point, in which
    // every comparison FINDINTS makes is a comparison of numbers. The cyclic ranks of q's lines about w_a and w_b,
    // counted from the axis line span(w_a, w_b):
    //   ka = (pos_a(q) − pos_a(b)) mod G_a,   kb = (pos_b(q) − pos_b(a)) mod G_b   (both in (0, G)).
    // The orientation of dual points X, Y seen from A (a point's representative ±Tw has v_z > 0) is
    //   O(A, X, Y) = side_X · side_Y · sign(ka_Y − ka_X), and from B: side_X · side_Y · sign(kb_Y − kb_X),
    // side = ±1 for right/left of the axis (from det(w_a, w_b, w) = h_a(b) h_a(w) sign(pos_a(w) − pos_a(b)) and
    // the flag). So with  A = ka, B = −kb on the right and  A = −ka, B = kb on the left, α order is A order and β
    // order is B order on both sides, and the chapter's boxes become:
    //   negative–negative (x ∈ V_R⁻, p ∈ V_L⁻), α_x < π − α_p, β_x < π − β_p:  A_x < −A_p, B_x < −B_p;
    //   negative–positive (x ∈ V_S⁺, p ∈ V_S⁻), α_p < α_x, β_p < β_x:          A_x > A_p,  B_x > B_p;
    //   negative–zero (x ∈ V⁰ of the other side), O(A,X,P), O(B,X,P) as above: A_x < −A_p, B_x < −B_p;
    // α > 0, β > 0, α < π and β < π hold for every point off the axis.
    std::uint32_t cnt[7] = {};
    for (std::uint32_t q = b + 1; q < n_; ++q) {
      const int f = flags_[q];
      std::uint32_t bucket = 6;
      double A = 0, B = 0;
      if (f != 3) {
        const std::int8_t rep = f > 0 ? 1 : f < 0 ? -1 : (faithful_ ? 1 : -1);
        const int s = hab * h(a, q) * (pos(a, q) > pab ? 1 : -1);  // sign det(w_a, w_b, w_q)
        const bool left = s * rep < 0;  // sign of f'_x of the represented point
        bucket = f < 0 ? (left ? 0 : 1) : f > 0 ? (left ? 2 : 3) : (left ? 4 : 5);
        const std::uint32_t pa = pos(a, q), pb = pos(b, q);
        const double ka = static_cast<double>(pa > pab ? pa - pab : pa + ga - pab);
        const double kb = static_cast<double>(pb > pba ? pb - pba : pb + gb - pba);
        A = left ? -ka : ka, B = left ? kb : -kb;
      }
      const std::uint32_t at = bucket * stride_ + cnt[bucket]++;
      ka_[at] = A, kb_[at] = B, idx_[at] = q;
    }
    for (std::uint32_t c = 0; c < 7; ++c) {
      m_[c] = cnt[c];
      for (std::uint32_t x = cnt[c]; x < cnt[c] + 8; ++x)
        ka_[c * stride_ + x] = kb_[c * stride_ + x] = std::numeric_limits<double>::quiet_NaN();
    }
    // every point of bucket tc in the box of each point of bucket qc (fcv::BoxSearch); every bound here depends on
    // the query point, so the shared one is ∓∞
    auto search = [&]<bool Upper>(std::uint32_t tc, std::uint32_t qc) {
      for (std::uint32_t i = 0; i < m_[qc]; ++i) {
        const double pa = ka_[qc * stride_ + i], pb = kb_[qc * stride_ + i];
        search_.bound_a[i] = Upper ? -pa : pa, search_.bound_b[i] = Upper ? -pb : pb;
      }
      const double inf = std::numeric_limits<double>::infinity();
      search_.template run<Upper>(sink, a, b, ka_.data() + tc * stride_, kb_.data() + tc * stride_,
                                  idx_.data() + tc * stride_, m_[tc], idx_.data() + qc * stride_, m_[qc],
                                  Upper ? -inf : inf);
    };
    search.template operator()<true>(1, 0);   // negative–negative: tree V_R⁻, queries V_L⁻
    search.template operator()<false>(2, 0);  // negative–positive, left: tree V_L⁺, queries V_L⁻
    search.template operator()<false>(3, 1);  // negative–positive, right: tree V_R⁺, queries V_R⁻
    search.template operator()<true>(5, 0);   // negative–zero: V_R⁰ with V_L⁻
    search.template operator()<true>(4, 1);   // negative–zero: V_L⁰ with V_R⁻
  }

  bool faithful_;
  std::vector<PlanarWrenchExpr> w_;
  std::uint32_t n_;
  Pencils pencils_;  // built in the default rounding mode, before the Gram bounds
  std::vector<std::array<M, 3>> exact_;
  std::vector<std::array<double, 2>> gram_;
  std::uint32_t stride_ = 0;
  std::vector<double> ka_, kb_;  // per bucket (at bucket·stride_): the coordinates A, B; NaN after the last
  std::vector<std::uint32_t> idx_;
  std::uint32_t m_[7] = {};
  std::vector<std::int8_t> flags_;
  std::vector<std::uint32_t> undecided_;
  BoxSearch<double> search_;
};

void all(const ContactSet& cs, bool faithful, BitVec& out, const Progress& progress) {
  std::fill(out.words().begin(), out.words().end(), 0);
  ColexBitSink s(out, static_cast<std::uint32_t>(cs.size()));
  Engine(cs, faithful).run(s, progress, /*colex=*/true);
}

}  // namespace

namespace {

// Engines kept for the next shard of the same contacts (a sharded compare runs one per shard, and building the
// pencils is O(n² lg n) exact signs): an engine is lent to one caller at a time; at most kKept stay idle.
class EnginePool {
 public:
  struct Lease {  // the engine goes back when the lease ends
    EnginePool& pool;
    std::unique_ptr<Engine> engine;
    ~Lease() { pool.give_back(std::move(engine)); }
  };
  std::unique_ptr<Engine> take(const ContactSet& cs, bool faithful) {
    const auto w = exact_wrench_exprs(cs);
    {
      std::lock_guard<std::mutex> lock(mu_);
      for (auto it = idle_.begin(); it != idle_.end(); ++it)
        if ((*it)->same(w, faithful)) {
          std::unique_ptr<Engine> e = std::move(*it);
          idle_.erase(it);
          return e;
        }
    }
    return std::make_unique<Engine>(cs, faithful);
  }
  void give_back(std::unique_ptr<Engine> e) {
    std::lock_guard<std::mutex> lock(mu_);
    idle_.insert(idle_.begin(), std::move(e));
    if (idle_.size() > kKept) idle_.pop_back();
  }

 private:
  static constexpr std::size_t kKept = 4;
  std::mutex mu_;
  std::vector<std::unique_ptr<Engine>> idle_;  // most recently returned first
};

EnginePool& engine_pool() {
  static EnginePool p;
  return p;
}

}  // namespace

void findints_exact_enumerate(const ContactSet& cs, bool faithful, const QuadSink& sink, const Progress& progress,
                              Shard shard) {
  auto s = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { sink(Quad{i, j, k, l}); };
  if (shard.all()) return Engine(cs, faithful).run(s, progress, false, shard);
  const EnginePool::Lease lease{engine_pool(), engine_pool().take(cs, faithful)};
  lease.engine->run(s, progress, false, shard);
}

void findints_exact_shard(const ContactSet& cs, bool faithful, Shard shard, BitVec& out, const Progress& progress) {
  std::fill(out.words().begin(), out.words().end(), 0);
  const auto n = static_cast<std::uint32_t>(cs.size());
  ShardBitSink s(out, n, shard_span(n, shard).start);
  if (shard.all()) return Engine(cs, faithful).run(s, progress, false, shard);
  const EnginePool::Lease lease{engine_pool(), engine_pool().take(cs, faithful)};
  lease.engine->run(s, progress, false, shard);
}

void findints_exact_stream(const ContactSet& cs, const QuadSink& sink, const Progress& progress, Shard shard) {
  findints_exact_enumerate(cs, false, sink, progress, shard);
}

void findints_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress) { all(cs, false, out, progress); }

void findints_faithful_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  all(cs, true, out, progress);
}

bool findints_exact_decide(const ContactSet& cs, const Quad& q) {
  ContactSet four;
  for (auto i : q) four.contacts.push_back(cs.contacts[i]);
  bool found = false;
  auto s = [&](std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t) { found = true; };
  Engine(four, false).run(s, Progress{});
  return found;
}

bool findints_faithful_exactly(const ContactSet& cs, const Quad& q) {
  ContactSet four;
  four.dim = cs.dim;
  for (auto i : q) four.contacts.push_back(cs.contacts[i]);
  BitVec b(1);
  findints_faithful_exact_all(four, b, Progress{});
  return b.get(0);
}

Method make_findints_exact() {
  Method m = planar_method({"findints-exact", Tier::Exact, Contract::DecidesFC, Domain::PlanarFrictionless,
                            "thesis ch. IV FINDINTS, every comparison an exact predicate",
                            {"planar-exact", "enumerator", "report", "family:findints"}},
                           findints_exact_decide, findints_exact_all);
  m.enumerate = findints_exact_stream;
  m.decide_shard = [](const ContactSet& cs, Shard shard, BitVec& out, const Progress& p) {
    findints_exact_shard(cs, false, shard, out, p);
  };
  return m;
}
}  // namespace fcv::ex
