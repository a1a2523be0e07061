// model/quad.hpp — quadruples of contacts, their colex ranks, and verdict bit vectors.
// Every "all quadruples" run in fcv visits i<j<k<l in colex order (l outermost, i innermost): the colex rank
// C(l,4)+C(k,3)+C(j,2)+i is then a running counter, so a verdict per quadruple is one bit of a dense vector.
// Quadruple lists (docs/formats.md) are written in lexicographic order; quad_rank converts.
#pragma once
#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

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

// The storage of large bit vectors: 2 MiB-aligned and, on Linux, advised onto transparent huge pages (the kernel
// may decline; nothing else changes). FINDINTS sets its bits all over a vector of C(n, 4) bits (8 MB at n = 200),
// and with 4 KiB pages most such writes also miss the TLB.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{1} << 21;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge) return std::allocator<T>{}.allocate(n);
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__)
    madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kHuge) return std::allocator<T>{}.deallocate(p, n);
    std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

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
  using Words = std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>>;
  Words& words() { return w_; }
  const Words& words() const { return w_; }
  bool operator==(const BitVec& o) const { return n_ == o.n_ && w_ == o.w_; }

 private:
  std::uint64_t n_ = 0;
  Words w_;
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

// A sink of FINDINTS results into a colex-ranked verdict vector (float findints and findints-exact). Besides one
// quadruple at a time it takes a whole range-search answer: pairs(a, b, p, t, m, mask) sets the bits of
// (a, b, min(p, t[x]), max(p, t[x])) for every set bit x of mask, where t[0 … m) is ascending (a FINDINTS bucket
// is filled in index order) and a < b < p, t[x]. The points below p are then a prefix of t, so each half of the
// mask has one rank formula: C(p,4) + C(t,3) below p, C(t,4) + C(p,3) above, plus C(b,2) + a.
class ColexBitSink {
 public:
  ColexBitSink(BitVec& out, std::uint32_t n) : out_(out), c2_(n + 1), c3_(n + 1), c4_(n + 1) {
    for (std::uint32_t i = 0; i <= n; ++i) c2_[i] = binom(i, 2), c3_[i] = binom(i, 3), c4_[i] = binom(i, 4);
  }
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
    out_.set(c4_[l] + c3_[k] + c2_[j] + i, true);
  }
  void pairs(std::uint32_t a, std::uint32_t b, std::uint32_t p, const std::uint32_t* t, std::uint32_t m,
             std::uint64_t mask) {
    std::uint32_t cut = 0;  // t[x] < p for x < cut
    for (std::uint32_t step = 64; step; step >>= 1)
      if (cut + step <= m && t[cut + step - 1] < p) cut += step;
    const std::uint64_t below = cut == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << cut) - 1;
    const std::uint64_t base = c2_[b] + a;
    const std::uint64_t* c3 = c3_.data();
    const std::uint64_t* c4 = c4_.data();
    std::uint64_t* w = out_.words().data();
    auto set = [w](std::uint64_t r) { w[r >> 6] |= std::uint64_t{1} << (r & 63); };
    for (std::uint64_t bits = mask & below, r = base + c4[p]; bits; bits &= bits - 1)
      set(r + c3[t[std::countr_zero(bits)]]);
    for (std::uint64_t bits = mask & ~below, r = base + c3[p]; bits; bits &= bits - 1)
      set(r + c4[t[std::countr_zero(bits)]]);
  }

 private:
  BitVec& out_;
  std::vector<std::uint64_t> c2_, c3_, c4_;
};

// Hands a range-search answer to a sink: through sink.pairs when it has one (ColexBitSink), else one quadruple
// at a time.
template <class Sink>
inline void emit_pairs(Sink& sink, std::uint32_t a, std::uint32_t b, std::uint32_t p, const std::uint32_t* t,
                       std::uint32_t m, std::uint64_t mask) {
  if constexpr (requires { sink.pairs(a, b, p, t, m, mask); }) {
    sink.pairs(a, b, p, t, m, mask);
  } else {
    for (; mask; mask &= mask - 1) {
      const std::uint32_t x = t[std::countr_zero(mask)];
      sink(a, b, x < p ? x : p, x < p ? p : x);
    }
  }
}

// A stream of quadruples (i < j < k < l). Enumerators call it grouped by anchor (i, j), anchors in lexicographic
// order, so a consumer that sorts each anchor's group writes a lexicographically sorted list.
struct QuadSink {
  void (*fn)(void* ctx, const Quad& q) = nullptr;
  void* ctx = nullptr;
  void operator()(const Quad& q) const { fn(ctx, q); }
};

// A deterministic share of an all-quadruple run (`fcv enumerate --shard K/N`): the anchor pairs (i, j) in
// lexicographic order, anchor (i, j) weighing its C(n − 1 − j, 2) quadruples, and shard K holding the anchors whose
// first quadruple has lexicographic position p with ⌊p·N / C(n,4)⌋ = K. The shards partition the anchors; each is a
// contiguous run of the lexicographic order of quadruples, so the shards' outputs concatenated in order K = 0…N−1
// are the unsharded output.
struct Shard {
  std::uint32_t k = 0, count = 1;
  bool all() const { return count == 1; }
  std::uint32_t of(std::uint64_t position, std::uint64_t total) const {
    return total ? static_cast<std::uint32_t>(static_cast<unsigned __int128>(position) * count / total) : 0;
  }
};

// The anchor pairs (i, j), i < j, j + 2 < n, of the FINDINTS enumerators (thesis Algorithm 1), each once, with
// progress after each outer step: in lexicographic order (i outer: the order quadruple streams promise) or, with
// `colex`, colexicographic (j outer): into a colex-ranked bit vector every quadruple (·, j, k, l) of one j then
// lands in the j-th run of its (k, l) block, so the writes of one j stay in C(n − j − 1, 2) cache lines.
template <class F>
void for_each_anchor(std::uint32_t n, bool colex, const Progress& progress, F&& f, Shard shard = {}) {
  if (!shard.all() && !colex) {  // lexicographic, this shard's anchors only; progress over the shard's quadruples
    const std::uint64_t total = quad_count(n);
    std::uint64_t mine = 0, p = 0, done = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j + 2 < n; p += binom(n - 1 - j, 2), ++j) mine += shard.of(p, total) == shard.k ? binom(n - 1 - j, 2) : 0;
    p = 0;
    for (std::uint32_t i = 0; i < n && shard.of(p, total) <= shard.k; ++i) {
      for (std::uint32_t j = i + 1; j + 2 < n; ++j) {
        const std::uint64_t w = binom(n - 1 - j, 2);
        if (shard.of(p, total) == shard.k) f(i, j), done += w;
        p += w;
      }
      progress(done, mine);
    }
    return;
  }
  if (colex) {
    std::uint64_t done = 0;
    for (std::uint32_t j = 1; j + 2 < n; ++j) {
      for (std::uint32_t i = 0; i < j; ++i) f(i, j);
      done += std::uint64_t{j} * (std::uint64_t{n - j - 1} * (n - j - 2) / 2);
      progress(done, quad_count(n));
    }
    progress(quad_count(n), quad_count(n));
    return;
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j + 2 < n; ++j) f(i, j);
    progress(quad_count(n) - quad_count(n - i - 1), quad_count(n));
  }
}

// Lexicographic positions of quadruples of n indices (the order of quadruple lists and of shards):
// pos(i, j, k, l) = C(n,4) − C(n−i,4) + C(n−1−i,3) − C(n−j,3) + C(n−1−j,2) − C(n−k,2) + (l − k − 1), the quadruples
// before i, then those of i before anchor (i, j), then the pairs (k', l') of anchor (i, j) before (k, l).
class LexRanker {
 public:
  explicit LexRanker(std::uint32_t n) : n_(n), c2_(n + 1), c3_(n + 1), c4_(n + 1) {
    for (std::uint32_t x = 0; x <= n; ++x) c2_[x] = binom(x, 2), c3_[x] = binom(x, 3), c4_[x] = binom(x, 4);
  }
  std::uint64_t anchor(std::uint32_t i, std::uint32_t j) const {  // the position of (i, j, j+1, j+2)
    return c4_[n_] - c4_[n_ - i] + c3_[n_ - 1 - i] - c3_[n_ - j];
  }
  std::uint64_t operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) const {
    return anchor(i, j) + c2_[n_ - 1 - j] - c2_[n_ - k] + (l - k - 1);
  }
  // The two parts of that sum for a sink that ranks many pairs of one anchor: pos = pairs_base(i, j) − tail(k) +
  // (l − k − 1), tail(k) = C(n − k, 2).
  std::uint64_t pairs_base(std::uint32_t i, std::uint32_t j) const { return anchor(i, j) + c2_[n_ - 1 - j]; }
  std::uint64_t tail(std::uint32_t k) const { return c2_[n_ - k]; }
  // The quadruple at lexicographic position p < C(n, 4): a binary search per index.
  Quad unrank(std::uint64_t p) const {
    Quad q{};
    std::uint32_t lo = 0;
    auto search = [&](std::uint32_t first, std::uint32_t last, auto&& pos) {  // largest x in [first, last] with pos(x) <= p
      while (first < last) {
        const std::uint32_t mid = first + (last - first + 1) / 2;
        if (pos(mid) <= p) first = mid;
        else last = mid - 1;
      }
      return first;
    };
    q[0] = search(0, n_ - 4, [&](std::uint32_t i) { return c4_[n_] - c4_[n_ - i]; });
    lo = q[0];
    q[1] = search(lo + 1, n_ - 3, [&](std::uint32_t j) { return anchor(lo, j); });
    const std::uint64_t a = anchor(q[0], q[1]);
    const std::uint32_t j = q[1];
    q[2] = search(j + 1, n_ - 2, [&](std::uint32_t k) { return a + c2_[n_ - 1 - j] - c2_[n_ - k]; });
    q[3] = static_cast<std::uint32_t>(p - (a + c2_[n_ - 1 - j] - c2_[n_ - q[2]])) + q[2] + 1;
    return q;
  }

 private:
  std::uint32_t n_;
  std::vector<std::uint64_t> c2_, c3_, c4_;
};

// Where a shard lies in the lexicographic order of the C(n, 4) quadruples: positions [start, start + count).
struct ShardSpan {
  std::uint64_t start = 0, count = 0;
};
inline ShardSpan shard_span(std::uint32_t n, Shard shard) {
  const std::uint64_t total = quad_count(n);
  if (shard.all()) return {0, total};
  ShardSpan s;
  bool seen = false;
  std::uint64_t p = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j + 2 < n; ++j) {
      const std::uint64_t w = binom(n - 1 - j, 2);
      const std::uint32_t k = shard.of(p, total);
      if (k == shard.k) {
        if (!seen) s.start = p, seen = true;
        s.count += w;
      }
      p += w;
    }
  if (!seen) s.start = 0;
  return s;
}

// A sink of an enumerator's quadruples of one shard into a bit vector indexed by lexicographic position within the
// shard (the shard form of ColexBitSink).
class ShardBitSink {
 public:
  ShardBitSink(BitVec& out, std::uint32_t n, std::uint64_t start) : out_(out), rank_(n), start_(start) {}
  void operator()(const Quad& q) { (*this)(q[0], q[1], q[2], q[3]); }
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
    set(rank_(i, j, k, l) - start_);
  }
  // A range search's answer (emit_pairs): the quadruples (a, b, min(x, p), max(x, p)) for the points x = t[bit] of
  // mask, ranked from the anchor's base without a call per quadruple.
  void pairs(std::uint32_t a, std::uint32_t b, std::uint32_t p, const std::uint32_t* t, std::uint32_t,
             std::uint64_t mask) {
    const std::uint64_t base = rank_.pairs_base(a, b) - start_, below = base - rank_.tail(p) - p - 1;
    for (; mask; mask &= mask - 1) {
      const std::uint32_t x = t[std::countr_zero(mask)];
      set(x < p ? base - rank_.tail(x) + (p - x - 1) : below + x);
    }
  }

 private:
  void set(std::uint64_t r) { out_.words()[r >> 6] |= std::uint64_t{1} << (r & 63); }
  BitVec& out_;
  LexRanker rank_;
  std::uint64_t start_;
};

// Every quadruple of one shard (shard.count > 1) in lexicographic order (so the k-th call has position start + k),
// progress per first index; f(i, j, k, l) returns the verdict, appended to out (sized shard_span(n, shard).count).
template <class F>
void for_each_quad_lex(std::uint32_t n, Shard shard, BitVec& out, const Progress& progress, F&& f) {
  BitWriter bits(out);
  for_each_anchor(n, false, progress, [&](std::uint32_t i, std::uint32_t j) {
    for (std::uint32_t k = j + 1; k < n; ++k)
      for (std::uint32_t l = k + 1; l < n; ++l) bits.push(f(i, j, k, l));
  }, shard);
}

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
