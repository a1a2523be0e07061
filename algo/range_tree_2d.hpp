// algo/range_tree_2d.hpp — a static two-dimensional range tree (Willard 1985; de Berg et al. ch. 5) over items
// with two keys, with open-box queries given as monotone predicates. Shared infrastructure with no arithmetic of
// its own: the float FINDINTS compares double angles, the exact one compares by exact orientation predicates.
//
// Items are sorted by the first key (order `less_a`); the tree is implicit over that array (a segment tree), and
// every node keeps its items sorted by the second key (`less_b`), built by merging, so construction is
// O(m lg m) comparisons and O(m lg m) space. A query reports every item with
//     a_above(x) && a_below(x) && b_above(x) && b_below(x)
// where a_above is false-then-true and a_below true-then-false along the first-key order (and likewise for the
// second key), i.e. an open box lo < a < hi, lo < b < hi: O(lg² m + K).
//
// Small trees (m ≤ 64 items: every FINDINTS tree up to a few hundred contacts) are a single bit-parallel leaf
// instead: the items sorted by the first key, a permutation sorting them by the second, and for every prefix of the
// second order the set of its items as a 64-bit mask over first-key positions. A query finds its two first-key
// bounds and its two second-key bounds by four binary searches (O(lg m) predicate calls, where the full tree makes
// O(lg² m)), intersects a contiguous run of bits with the difference of two prefix masks, and reports the set bits
// in first-key order: O(lg m + K). Same predicates, same answer set; the tests compare both layouts with brute force.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace fcv {

template <class Item>
class RangeTree2D {
 public:
  // Rebuilding reuses the previous build's storage (FINDINTS builds three trees per anchor pair).
  // leaf_limit: the largest m built as a bit-parallel leaf (at most 64; 0 always builds the full tree)
  explicit RangeTree2D(std::size_t leaf_limit = 64) : leaf_limit_(std::min<std::size_t>(leaf_limit, 64)) {}

  template <class LessA, class LessB>
  void build(const std::vector<Item>& items, LessA less_a, LessB less_b) {
    by_a_.assign(items.begin(), items.end());
    std::sort(by_a_.begin(), by_a_.end(), less_a);
    m_ = by_a_.size();
    nlevels_ = 0;
    if (m_ == 0) return;
    leaf_ = m_ <= leaf_limit_;
    if (leaf_) {
      perm_.resize(m_);
      for (std::size_t i = 0; i < m_; ++i) perm_[i] = static_cast<std::uint8_t>(i);
      std::sort(perm_.begin(), perm_.end(),
                [&](std::uint8_t x, std::uint8_t y) { return less_b(by_a_[x], by_a_[y]); });
      prefix_.resize(m_ + 1);
      prefix_[0] = 0;
      for (std::size_t j = 0; j < m_; ++j) prefix_[j + 1] = prefix_[j] | (std::uint64_t{1} << perm_[j]);
      return;
    }
    // level 0: runs of length 1; level L: runs of length 2^L, each sorted by b (bottom-up merge sort)
    level(0).assign(by_a_.begin(), by_a_.end());
    for (std::size_t width = 1; width < m_; width *= 2) {
      std::vector<Item>& next = level(nlevels_);
      const std::vector<Item>& prev = levels_[nlevels_ - 2];
      next.resize(m_);
      for (std::size_t s = 0; s < m_; s += 2 * width) {
        const std::size_t mid = std::min(s + width, m_), end = std::min(s + 2 * width, m_);
        std::merge(prev.begin() + s, prev.begin() + mid, prev.begin() + mid, prev.begin() + end, next.begin() + s,
                   less_b);
      }
    }
  }

  std::size_t size() const { return m_; }

  template <class AAbove, class ABelow, class BAbove, class BBelow, class Report>
  void query(AAbove a_above, ABelow a_below, BAbove b_above, BBelow b_below, Report report) const {
    if (m_ == 0) return;
    const std::size_t lo = static_cast<std::size_t>(std::partition_point(by_a_.begin(), by_a_.end(),
                                                    [&](const Item& x) { return !a_above(x); }) - by_a_.begin());
    const std::size_t hi = static_cast<std::size_t>(std::partition_point(by_a_.begin() + lo, by_a_.end(),
                                                    [&](const Item& x) { return a_below(x); }) - by_a_.begin());
    if (leaf_) {
      if (lo >= hi) return;
      const std::size_t jlo = static_cast<std::size_t>(
          std::partition_point(perm_.begin(), perm_.end(), [&](std::uint8_t x) { return !b_above(by_a_[x]); }) -
          perm_.begin());
      const std::size_t jhi = static_cast<std::size_t>(
          std::partition_point(perm_.begin() + jlo, perm_.end(), [&](std::uint8_t x) { return b_below(by_a_[x]); }) -
          perm_.begin());
      const std::uint64_t run = (hi - lo == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << (hi - lo)) - 1)) << lo;
      std::uint64_t bits = run & prefix_[jhi] & ~prefix_[jlo];
      while (bits) {
        report(by_a_[static_cast<std::size_t>(std::countr_zero(bits))]);
        bits &= bits - 1;
      }
      return;
    }
    // decompose [lo, hi) into aligned runs of the levels (canonical nodes), widest first
    std::size_t s = lo;
    while (s < hi) {
      std::size_t level = 0;
      while (level + 1 < nlevels_) {
        const std::size_t w = std::size_t{1} << (level + 1);
        if (s % w != 0 || s + w > hi) break;
        ++level;
      }
      const std::size_t w = std::size_t{1} << level;
      const std::size_t e = std::min(s + w, hi);
      report_run(levels_[level], s, e, b_above, b_below, report);
      s = e;
    }
  }

 private:
  std::vector<Item>& level(std::size_t L) {  // the storage of level L; levels past nlevels_ are kept for reuse
    if (levels_.size() <= L) levels_.resize(L + 1);
    nlevels_ = L + 1;
    return levels_[L];
  }

  template <class BAbove, class BBelow, class Report>
  static void report_run(const std::vector<Item>& lvl, std::size_t s, std::size_t e, BAbove& b_above,
                         BBelow& b_below, Report& report) {
    auto first = std::partition_point(lvl.begin() + s, lvl.begin() + e, [&](const Item& x) { return !b_above(x); });
    for (auto it = first; it != lvl.begin() + e && b_below(*it); ++it) report(*it);
  }

  std::size_t leaf_limit_;
  bool leaf_ = false;
  std::vector<std::uint8_t> perm_;      // leaf: first-key positions in second-key order
  std::vector<std::uint64_t> prefix_;   // leaf: prefix_[j] = the first j of perm_, as a mask
  std::size_t m_ = 0;
  std::vector<Item> by_a_;
  std::vector<std::vector<Item>> levels_;
  std::size_t nlevels_ = 0;
};

}  // namespace fcv
