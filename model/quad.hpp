// model/quad.hpp — quadruples of contacts, their colex ranks, and verdict bit vectors.
// Every "all quadruples" run in fcv visits i<j<k<l in colex order (l outermost, i innermost): the colex rank
// C(l,4)+C(k,3)+C(j,2)+i is then a running counter, so a verdict per quadruple is one bit of a dense vector.
// Quadruple lists (DESIGN.md §4) are written in lexicographic order; quad_rank converts.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace fcv {

using Quad = std::array<std::uint32_t, 4>;  // i < j < k < l, 0-based

// C(n, k) for small k; saturates at UINT64_MAX instead of overflowing.
inline std::uint64_t binom(std::uint64_t n, unsigned k) {
  if (n < k) return 0;
  unsigned __int128 r = 1;
  for (unsigned i = 1; i <= k; ++i) {
    r = r * (n - k + i) / i;  // exact: r·(n−k+i) is divisible by i at every step
    if (r > ~std::uint64_t{0}) return ~std::uint64_t{0};
  }
  return static_cast<std::uint64_t>(r);
}

inline std::uint64_t quad_rank(const Quad& q) {
  return binom(q[3], 4) + binom(q[2], 3) + binom(q[1], 2) + q[0];
}

inline std::uint64_t quad_count(std::uint64_t n) { return binom(n, 4); }

class BitVec {
 public:
  BitVec() = default;
  explicit BitVec(std::uint64_t n) : n_(n), w_((n + 63) / 64, 0) {}
  std::uint64_t size() const { return n_; }
  bool get(std::uint64_t i) const { return (w_[i >> 6] >> (i & 63)) & 1u; }
  void set(std::uint64_t i, bool v) {
    const std::uint64_t m = std::uint64_t{1} << (i & 63);
    if (v) w_[i >> 6] |= m;
    else w_[i >> 6] &= ~m;
  }
  std::uint64_t count() const {
    std::uint64_t c = 0;
    for (auto x : w_) c += static_cast<std::uint64_t>(__builtin_popcountll(x));
    return c;
  }
  // Number of positions where this is 1 and other is 0.
  std::uint64_t count_and_not(const BitVec& o) const {
    std::uint64_t c = 0;
    for (std::size_t i = 0; i < w_.size(); ++i) c += static_cast<std::uint64_t>(__builtin_popcountll(w_[i] & ~o.w_[i]));
    return c;
  }
  std::vector<std::uint64_t>& words() { return w_; }
  const std::vector<std::uint64_t>& words() const { return w_; }
  bool operator==(const BitVec& o) const { return n_ == o.n_ && w_ == o.w_; }

 private:
  std::uint64_t n_ = 0;
  std::vector<std::uint64_t> w_;
};

// Sequential writer used by the colex loops: packs 64 verdicts per word store.
class BitWriter {
 public:
  explicit BitWriter(BitVec& v) : v_(v) {}
  void push(bool b) {
    cur_ |= static_cast<std::uint64_t>(b) << fill_;
    if (++fill_ == 64) flush();
  }
  void flush() {
    if (fill_ == 0) return;
    v_.words()[word_++] = cur_;
    cur_ = 0;
    fill_ = 0;
  }
  ~BitWriter() { flush(); }

 private:
  BitVec& v_;
  std::uint64_t cur_ = 0;
  unsigned fill_ = 0;
  std::size_t word_ = 0;
};

// Progress of a long run, reported by the callee as done/total; may be empty.
struct Progress {
  void (*fn)(void* ctx, std::uint64_t done, std::uint64_t total) = nullptr;
  void* ctx = nullptr;
  void operator()(std::uint64_t done, std::uint64_t total) const {
    if (fn) fn(ctx, done, total);
  }
};

// The r-th quadruple (from 0) of n indices in lexicographic order, r < C(n, 4): how the libFuzzer targets turn an
// input word into one quadruple of a small decoded set (a walk, O(n⁴); their sets have at most 7 contacts).
inline Quad lex_quad(std::uint32_t n, std::uint64_t r) {
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k)
        for (std::uint32_t l = k + 1; l < n; ++l)
          if (r-- == 0) return Quad{i, j, k, l};
  return Quad{0, 1, 2, 3};
}

// Colex rank from precomputed binomial tables (for enumerators that report quadruples out of colex order).
class ColexRanker {
 public:
  explicit ColexRanker(std::uint32_t n) : c2_(n + 1), c3_(n + 1), c4_(n + 1) {
    for (std::uint32_t i = 0; i <= n; ++i) {
      c2_[i] = binom(i, 2);
      c3_[i] = binom(i, 3);
      c4_[i] = binom(i, 4);
    }
  }
  std::uint64_t operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) const {
    return c4_[l] + c3_[k] + c2_[j] + i;
  }

 private:
  std::vector<std::uint64_t> c2_, c3_, c4_;
};

// A stream of quadruples (i < j < k < l). Enumerators call it grouped by anchor (i, j), anchors in lexicographic
// order, so a consumer that sorts each anchor's group writes a lexicographically sorted list.
struct QuadSink {
  void (*fn)(void* ctx, const Quad& q) = nullptr;
  void* ctx = nullptr;
  void operator()(const Quad& q) const { fn(ctx, q); }
};

// Visits every quadruple i<j<k<l of n indices in colex order (so the k-th call has colex rank k) and reports
// progress once per value of l. f(i, j, k, l) returns the verdict, which is appended to out.
template <class F>
void for_each_quad_colex(std::uint32_t n, BitVec& out, const Progress& progress, F&& f) {
  BitWriter bits(out);
  for (std::uint32_t l = 3; l < n; ++l) {
    for (std::uint32_t k = 2; k < l; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i) bits.push(f(i, j, k, l));
    progress(quad_count(l + 1), quad_count(n));
  }
}

}  // namespace fcv
