// exact/findints_exact.cpp — see findints_exact.hpp.
#include "exact/findints_exact.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "exact/planar_fc_memo.hpp"
#include "model/range_tree_2d.hpp"
#include "model/wrench.hpp"

namespace fcv::ex {

namespace {

using I = CGAL::Interval_nt<false>;
using M = CGAL::Mpzf;

struct Item {
  std::uint32_t idx;
  std::int8_t rep;  // +1: the point is Ω(Tw) itself; −1: represented by −Tw (negative, or corrected zero)
};

class Engine {
 public:
  Engine(const ContactSet& cs, bool faithful)
      : faithful_(faithful), w_(exact_wrench_exprs(cs)), n_(static_cast<std::uint32_t>(w_.size())) {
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
    build_cube();  // in the default rounding mode: it sets its own for the interval stage
  }

  template <class Sink>
  void run(Sink& sink, const Progress& progress) {
    for (std::uint32_t i = 0; i < n_; ++i) {
      for (std::uint32_t j = i + 1; j + 2 < n_; ++j) findints(i, j, sink);
      progress(quad_count(n_) - quad_count(n_ - i - 1), quad_count(n_));
    }
  }

 private:
  // The signs every anchor asks for, det(w_x, w_p, w_q) with x < p, q, laid out per apex x as a dense
  // (n−x−1)² block (both orders of p, q), computed in that order (w_q · (w_x × w_p), one cross product per row):
  // an anchor's look-ups then stay inside two blocks of at most n² bytes. n³/3 bytes; above kMaxCube contacts the
  // colex SignTable (n³/6 bytes) is used instead.
  static constexpr std::uint32_t kMaxCube = 600;
  void build_cube() {
    if (n_ > kMaxCube) {
      table_.emplace(w_);
      return;
    }
    if (n_ < 3) return;
    cube_off_.resize(n_);
    std::uint64_t off = 0;
    for (std::uint32_t x = 0; x < n_; ++x) {
      cube_off_[x] = off;
      off += static_cast<std::uint64_t>(n_ - x - 1) * (n_ - x - 1);
    }
    cube_.assign(off, 0);
    const Orientations orient(w_);
    std::vector<std::array<std::uint32_t, 3>> undecided;  // (x, p, q)
    {
      CGAL::Protect_FPU_rounding<true> guard;
      for (std::uint32_t x = 0; x + 2 < n_; ++x) {
        const std::uint32_t m = n_ - x - 1;
        std::int8_t* blk = cube_.data() + cube_off_[x];
        for (std::uint32_t p = x + 1; p + 1 < n_; ++p) {
          const Orientations::Cross c = orient.cross(x, p);  // det(w_x, w_p, w_q) = w_q · (w_x × w_p)
          std::int8_t* row = blk + static_cast<std::uint64_t>(p - x - 1) * m;
          for (std::uint32_t q = p + 1; q < n_; ++q) {
            const int sg = orient.filtered_sign(c, q);
            if (sg == 2) undecided.push_back({x, p, q});
            row[q - x - 1] = static_cast<std::int8_t>(sg);
            blk[static_cast<std::uint64_t>(q - x - 1) * m + (p - x - 1)] = static_cast<std::int8_t>(-sg);
          }
        }
      }
    }
    SignStats stats;
    for (const auto& [x, p, q] : undecided) {
      const std::uint32_t m = n_ - x - 1;
      const int sg = orient.exact_sign(x, p, q, stats);
      std::int8_t* blk = cube_.data() + cube_off_[x];
      blk[static_cast<std::uint64_t>(p - x - 1) * m + (q - x - 1)] = static_cast<std::int8_t>(sg);
      blk[static_cast<std::uint64_t>(q - x - 1) * m + (p - x - 1)] = static_cast<std::int8_t>(-sg);
    }
  }
  // sign det(w_x, w_p, w_q), x < p, q, p ≠ q
  [[gnu::always_inline]] int det_apex(std::uint32_t x, std::uint32_t p, std::uint32_t q) const {
    if (cube_.empty()) return det(x, p, q);
    return cube_[cube_off_[x] + static_cast<std::uint64_t>(p - x - 1) * (n_ - x - 1) + (q - x - 1)];
  }
  // sign det(w_i, w_j, w_k) for distinct indices in any order
  int det(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    int s = 1;
    if (i > j) std::swap(i, j), s = -s;
    if (j > k) std::swap(j, k), s = -s;
    if (i > j) std::swap(i, j), s = -s;
    return s * table_->sign(i, j, k);
  }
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
    // 0 L−, 1 R−, 2 L+, 3 R+, 4 L0, 5 R0 (sides of the representative)
    for (auto& bk : buckets_) bk.clear();
    flags_.resize(n_);
    undecided_.clear();
    {
      CGAL::Protect_FPU_rounding<true> guard;
      const I norm_a = CGAL::sqrt(gram_i(a, a)), norm_b = CGAL::sqrt(gram_i(b, b));
      for (std::uint32_t q = b + 1; q < n_; ++q) {
        if (det_apex(a, b, q) == 0) { flags_[q] = 3; continue; }  // on the f'_y axis (or degenerate anchor)
        const int f = flag_filtered(a, b, q, norm_a, norm_b);
        flags_[q] = static_cast<std::int8_t>(f);
        if (f == 2) undecided_.push_back(q);
      }
    }
    for (std::uint32_t q : undecided_) flags_[q] = static_cast<std::int8_t>(flag_exact(a, b, q));
    for (std::uint32_t q = b + 1; q < n_; ++q) {
      const int f = flags_[q];
      if (f == 3) continue;
      const std::int8_t rep = f > 0 ? 1 : f < 0 ? -1 : (faithful_ ? 1 : -1);
      const int side = det_apex(a, b, q) * rep;  // sign of f'_x of the represented point
      const bool left = side < 0;
      const int bucket = f < 0 ? (left ? 0 : 1) : f > 0 ? (left ? 2 : 3) : (left ? 4 : 5);
      buckets_[bucket].push_back(Item{q, rep});
    }
    // orientation of dual points (apex = anchor a or b, represented by +Tw), P, Q
    auto orient = [&](std::uint32_t apex, const Item& p, const Item& q) {
      return p.rep * q.rep * det_apex(apex, p.idx, q.idx);
    };
    auto emit = [&](std::uint32_t k, std::uint32_t l) {  // min/max, not a branch: the order is data
      sink(a, b, std::min(k, l), std::max(k, l));
    };
    // α increases counter-clockwise on the right of the axis, clockwise on the left; β the other way round
    auto less_alpha = [&](bool right) {
      return [&, right](const Item& x, const Item& y) { return right ? orient(a, x, y) > 0 : orient(a, x, y) < 0; };
    };
    auto less_beta = [&](bool right) {
      return [&, right](const Item& x, const Item& y) { return right ? orient(b, x, y) < 0 : orient(b, x, y) > 0; };
    };
    auto always = [](const Item&) { return true; };
    // negative–negative: tree of V_R⁻ queried from V_L⁻: α_q < π − α_p ⇔ O(A,Q,P) < 0, β_q < π − β_p ⇔ O(B,Q,P) > 0
    if (!buckets_[0].empty() && !buckets_[1].empty()) {
      tree_.build(buckets_[1], less_alpha(true), less_beta(true));
      for (const Item& p : buckets_[0])
        tree_.query(always, [&](const Item& x) { return orient(a, x, p) < 0; }, always,
                    [&](const Item& x) { return orient(b, x, p) > 0; }, [&](const Item& x) { emit(p.idx, x.idx); });
    }
    // negative–positive on each side: α_p < α_q, β_p < β_q
    for (int side = 0; side < 2; ++side) {
      const bool right = side == 1;
      if (buckets_[side].empty() || buckets_[2 + side].empty()) continue;
      tree_.build(buckets_[2 + side], less_alpha(right), less_beta(right));
      for (const Item& p : buckets_[side]) {
        auto a_above = [&](const Item& x) { return right ? orient(a, p, x) > 0 : orient(a, p, x) < 0; };
        auto b_above = [&](const Item& x) { return right ? orient(b, p, x) < 0 : orient(b, p, x) > 0; };
        tree_.query(a_above, always, b_above, always, [&](const Item& x) { emit(p.idx, x.idx); });
      }
    }
    // negative–zero: zero points of the other side, sorted by α, binary search between the two bounds
    for (int side = 0; side < 2; ++side) {
      const bool p_right = side == 1;
      auto& zero = buckets_[5 - side];
      if (buckets_[side].empty() || zero.empty()) continue;
      std::sort(zero.begin(), zero.end(), less_alpha(!p_right));
      for (const Item& p : buckets_[side]) {
        // lower bound (β_q < π − β_p, false-then-true along α), upper bound (α_q < π − α_p, true-then-false)
        auto lower = [&](const Item& x) { return p_right ? orient(b, x, p) < 0 : orient(b, x, p) > 0; };
        auto upper = [&](const Item& x) { return p_right ? orient(a, x, p) > 0 : orient(a, x, p) < 0; };
        auto it = std::partition_point(zero.begin(), zero.end(), [&](const Item& x) { return !lower(x); });
        for (; it != zero.end() && upper(*it); ++it) emit(p.idx, it->idx);
      }
    }
  }

  bool faithful_;
  std::vector<PlanarWrenchExpr> w_;
  std::uint32_t n_;
  std::optional<SignTable> table_;  // only above kMaxCube contacts
  std::vector<std::uint64_t> cube_off_;
  std::vector<std::int8_t> cube_;
  std::vector<std::array<M, 3>> exact_;
  std::vector<std::array<double, 2>> gram_;
  std::vector<Item> buckets_[6];
  std::vector<std::int8_t> flags_;
  std::vector<std::uint32_t> undecided_;
  RangeTree2D<Item> tree_;
};

struct BitSink {
  BitVec& out;
  ColexRanker rank;
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { out.set(rank(i, j, k, l), true); }
};

void all(const ContactSet& cs, bool faithful, BitVec& out, const Progress& progress) {
  std::fill(out.words().begin(), out.words().end(), 0);
  BitSink s{out, ColexRanker(static_cast<std::uint32_t>(cs.size()))};
  Engine(cs, faithful).run(s, progress);
}

}  // namespace

void findints_exact_enumerate(const ContactSet& cs, bool faithful, const QuadSink& sink, const Progress& progress) {
  auto s = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { sink(Quad{i, j, k, l}); };
  Engine(cs, faithful).run(s, progress);
}

void findints_exact_stream(const ContactSet& cs, const QuadSink& sink, const Progress& progress) {
  findints_exact_enumerate(cs, false, sink, progress);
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

}  // namespace fcv::ex
