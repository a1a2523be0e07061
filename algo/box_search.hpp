// algo/box_search.hpp — the 2D range searches of FINDINTS (thesis ch. IV §4.3.1, §4.3.3), shared by the float
// `findints` (keys: its double angles α, β) and `findints-exact` (keys: integer ranks of exact angular orders, held
// as doubles). Shared infrastructure with no arithmetic of its own, only strict comparisons.
//
// A search reports every point x of a "tree" bucket inside the open box of each query point of another bucket,
// as the quadruples (a, b, min(p, x), max(p, x)) of the anchor (a, b). Up to box_leaf() (1024) points the tree is a
// leaf, compared whole with each box (fcv::box_masks, 64 points per mask; written by emit_pairs); above that it is
// fcv::RangeTree2D, O(lg² m + K) per query, with the same comparisons as predicates.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "algo/box_masks.hpp"
#include "model/quad.hpp"
#include "algo/range_tree_2d.hpp"

namespace fcv {

template <class T>
struct BoxItem {
  T a, b;
  std::uint32_t idx;
};

template <class T>
class BoxSearch {
 public:
  explicit BoxSearch(std::uint32_t n) : bound_a(n), bound_b(n), masks_(n) {}

  // The two bounds of each query's box that depend on the query point; the caller fills [0, nq).
  std::vector<T> bound_a, bound_b;

  // Tree: coordinates ta, tb of m points (readable, NaN-padded, up to m rounded up to a multiple of 8) and their
  // indices ti (ascending); queries: the indices qi of nq points. The box of query i:
  //   Upper:   fixed < a < bound_a[i],  fixed < b < bound_b[i];
  //   !Upper:  bound_a[i] < a < fixed,  bound_b[i] < b < fixed.
  template <bool Upper, class Sink>
  void run(Sink& sink, std::uint32_t a, std::uint32_t b, const T* ta, const T* tb, const std::uint32_t* ti,
           std::uint32_t m, const std::uint32_t* qi, std::uint32_t nq, T fixed) {
    if (!m || !nq) return;
    if (m <= box_leaf()) {
      for (std::uint32_t c0 = 0; c0 < m; c0 += 64) {  // 64 points per mask
        const std::uint32_t mc = std::min<std::uint32_t>(64, m - c0);
        std::uint64_t base = 0;  // the bounds every query shares, once per tree
        for (std::uint32_t x = 0; x < mc; ++x)
          base |= std::uint64_t{Upper ? (ta[c0 + x] > fixed && tb[c0 + x] > fixed)
                                      : (ta[c0 + x] < fixed && tb[c0 + x] < fixed)}
                  << x;
        box_masks<Upper>(ta + c0, tb + c0, mc, base, bound_a.data(), bound_b.data(), nq, masks_.data());
        for (std::uint32_t i = 0; i < nq; ++i)
          if (masks_[i]) emit_pairs(sink, a, b, qi[i], ti + c0, mc, masks_[i]);
      }
      return;
    }
    items_.clear();
    for (std::uint32_t x = 0; x < m; ++x) items_.push_back(BoxItem<T>{ta[x], tb[x], ti[x]});
    tree_.build(items_, [](const BoxItem<T>& x, const BoxItem<T>& y) { return x.a < y.a; },
                [](const BoxItem<T>& x, const BoxItem<T>& y) { return x.b < y.b; });
    for (std::uint32_t i = 0; i < nq; ++i) {
      const T la = Upper ? fixed : bound_a[i], ha = Upper ? bound_a[i] : fixed;
      const T lb = Upper ? fixed : bound_b[i], hb = Upper ? bound_b[i] : fixed;
      const std::uint32_t p = qi[i];
      tree_.query([&](const BoxItem<T>& x) { return x.a > la; }, [&](const BoxItem<T>& x) { return x.a < ha; },
                  [&](const BoxItem<T>& x) { return x.b > lb; }, [&](const BoxItem<T>& x) { return x.b < hb; },
                  [&](const BoxItem<T>& x) { sink(a, b, std::min(p, x.idx), std::max(p, x.idx)); });
    }
  }

 private:
  std::vector<std::uint64_t> masks_;
  std::vector<BoxItem<T>> items_;
  RangeTree2D<BoxItem<T>> tree_;
};

}  // namespace fcv
