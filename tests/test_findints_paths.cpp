// tests/test_findints_paths.cpp — the speed paths of FINDINTS give the bits of the plain code: the vector kernels
// (AVX-512, AVX2) against the scalar loops, the batched bit-vector sink against one quadruple at a time, the
// colexicographic anchor order of bit-vector runs against the lexicographic order of streams, and fatan2's
// y = ±0 shortcut against C's atan2. Every path this processor has is run; the ones it lacks are named in the
// output as not run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "exact/findints_exact.hpp"
#include "exact/planar_fc_memo.hpp"
#include "algo/angle.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "algo/box_masks.hpp"
#include "model/quad.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {

// Restores the processor's own level when a test ends.
struct SimdCap {
  explicit SimdCap(Simd cap) { set_simd_cap(cap); }
  ~SimdCap() { set_simd_cap(Simd::avx512); }
};

const char* name(Simd s) { return s == Simd::avx512 ? "AVX-512" : s == Simd::avx2 ? "AVX2" : "scalar"; }

// The levels to compare: every one this processor runs (a cap above the processor's level runs its level).
const std::vector<Simd>& levels() {
  static const std::vector<Simd> out = [] {
    std::vector<Simd> v{Simd::none};
    set_simd_cap(Simd::avx512);
    const Simd top = simd_level();
    for (Simd s : {Simd::avx2, Simd::avx512}) {
      if (s <= top) v.push_back(s);
      else std::printf("  (%s not run: this processor lacks it)\n", name(s));
    }
    return v;
  }();
  return out;
}

}  // namespace

TEST(BoxMasks, EveryPathEqualsThePredicates) {
  SplitMix64 r(11);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t boxes = 0, hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::uint32_t m = trial < 65 ? static_cast<std::uint32_t>(trial) : r.below(65);
    // small integer values (ties with the bounds are common), sometimes NaN inside, NaN padding to a multiple of 8
    std::vector<double> a(m + 8, nan), b(m + 8, nan);
    for (std::uint32_t x = 0; x < m; ++x) {
      a[x] = r.below(50) == 0 ? nan : double(r.below(9)) - 4;
      b[x] = double(r.below(9)) - 4;
    }
    const std::uint32_t nq = 1 + r.below(20);
    std::vector<double> ba(nq), bb(nq);
    for (std::uint32_t i = 0; i < nq; ++i) ba[i] = double(r.below(11)) - 5, bb[i] = double(r.below(11)) - 5;
    const std::uint64_t base = r.next() | (r.below(2) ? ~std::uint64_t{0} : 0);
    for (bool upper : {true, false}) {
      std::vector<std::uint64_t> want(nq);
      for (std::uint32_t i = 0; i < nq; ++i)
        for (std::uint32_t x = 0; x < m; ++x) {
          const bool in = upper ? (a[x] < ba[i] && b[x] < bb[i]) : (a[x] > ba[i] && b[x] > bb[i]);
          if (in && ((base >> x) & 1)) want[i] |= std::uint64_t{1} << x;
        }
      for (Simd s : levels()) {
        SimdCap cap(s);
        std::vector<std::uint64_t> got(nq, 0xdeadbeef);
        if (upper) box_masks<true>(a.data(), b.data(), m, base, ba.data(), bb.data(), nq, got.data());
        else box_masks<false>(a.data(), b.data(), m, base, ba.data(), bb.data(), nq, got.data());
        ASSERT_EQ(got, want) << name(s) << " m=" << m << " upper=" << upper;
      }
      boxes += nq;
      for (auto w : want) hits += static_cast<std::uint64_t>(std::popcount(w));
    }
  }
  std::printf("  %llu boxes, %llu points inside, on every path\n", static_cast<unsigned long long>(boxes),
              static_cast<unsigned long long>(hits));
}

// ColexBitSink::pairs sets the same bits as the sink called per quadruple, including the edges of the split at p:
// every tree point below p, every one above, and a full 64-point tree.
TEST(ColexBitSink, PairsEqualsOneQuadrupleAtATime) {
  SplitMix64 r(5);
  const std::uint32_t n = 90;
  for (int trial = 0; trial < 400; ++trial) {
    const std::uint32_t a = r.below(10), b = a + 1 + r.below(10), p = b + 1 + r.below(n - b - 1);
    std::vector<std::uint32_t> t;
    const int shape = trial % 4;  // 0: random, 1: all below p, 2: all above p, 3: 64 points
    for (std::uint32_t x = b + 1; x < n; ++x) {
      if (x == p) continue;
      const bool take = shape == 0 ? r.below(2) : shape == 1 ? x < p : shape == 2 ? x > p : true;
      if (take && t.size() < 64) t.push_back(x);
    }
    const std::uint32_t m = static_cast<std::uint32_t>(t.size());
    const std::uint64_t all = m == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << m) - 1;
    const std::uint64_t mask = (trial % 8 < 4 ? all : r.next()) & all;
    BitVec fast(quad_count(n)), slow(quad_count(n));
    ColexBitSink fs(fast, n), ss(slow, n);
    fs.pairs(a, b, p, t.data(), m, mask);
    for (std::uint32_t x = 0; x < m; ++x)
      if ((mask >> x) & 1) ss(a, b, std::min(p, t[x]), std::max(p, t[x]));
    ASSERT_TRUE(fast == slow) << "trial " << trial << " m=" << m;
    ASSERT_EQ(fast.count(), static_cast<std::uint64_t>(std::popcount(mask)));
  }
}

// On every corpus object, findints and findints-corrected give the same bit vector on every vector path, and
// their streams (lexicographic anchors) equal their bit vectors (colexicographic anchors); findints-exact too.
TEST(Findints, EveryPathGivesTheSameBits) {
  for (const auto& cs : embedded_objects()) {
    const auto n = static_cast<std::uint32_t>(cs.size());
    for (const auto* m : {find_method("findints"), find_method("findints-corrected")}) {
      BitVec ref;
      for (Simd s : levels()) {
        SimdCap cap(s);
        BitVec v(quad_count(n));
        m->decide_all(cs, v, Progress{});
        if (s == Simd::none) ref = v;
        else EXPECT_TRUE(v == ref) << cs.object << ": " << name(s) << " differs from the scalar path";
      }
      BitVec streamed(quad_count(n));
      QuadSink sink{[](void* c, const Quad& q) { static_cast<BitVec*>(c)->set(quad_rank(q), true); }, &streamed};
      m->enumerate(cs, sink, Progress{}, Shard{});
      EXPECT_TRUE(streamed == ref) << cs.object << ": stream differs from the bit vector";
    }
    BitVec ex_bits(quad_count(n)), ex_scalar(quad_count(n)), ex_stream(quad_count(n));
    ex::findints_exact_all(cs, ex_bits, Progress{});
    {
      SimdCap cap(Simd::none);
      ex::findints_exact_all(cs, ex_scalar, Progress{});
    }
    QuadSink sink{[](void* c, const Quad& q) { static_cast<BitVec*>(c)->set(quad_rank(q), true); }, &ex_stream};
    ex::findints_exact_stream(cs, sink, Progress{}, Shard{});
    EXPECT_TRUE(ex_bits == ex_scalar) << cs.object << ": findints-exact, vector and scalar box masks differ";
    EXPECT_TRUE(ex_bits == ex_stream) << cs.object << ": findints-exact, stream differs from the bit vector";
  }
}

// The range tree (above fcv::kBoxLeaf points) and the leaf scan answer the same: every search sent to the tree.
TEST(Findints, RangeTreeEqualsLeafScan) {
  for (const auto& cs : embedded_objects()) {
    if (cs.object != "hexagon" && cs.object != "circle" && cs.object != "superellipse") continue;
    const auto n = static_cast<std::uint32_t>(cs.size());
    BitVec leaf(quad_count(n)), tree(quad_count(n)), leaf_x(quad_count(n)), tree_x(quad_count(n));
    (*find_method("findints")).decide_all(cs, leaf, Progress{});
    ex::findints_exact_all(cs, leaf_x, Progress{});
    set_box_leaf(0);
    (*find_method("findints")).decide_all(cs, tree, Progress{});
    ex::findints_exact_all(cs, tree_x, Progress{});
    set_box_leaf(kBoxLeaf);
    EXPECT_TRUE(leaf == tree) << cs.object << ": findints";
    EXPECT_TRUE(leaf_x == tree_x) << cs.object << ": findints-exact";
  }
}

// fatan2 answers y = ±0 (finite x ≠ 0) itself, with C's exact values; the other special arguments still go to
// std::atan2. Compared bit for bit, one at a time and in pairs.
TEST(Angle, ZeroYAnswersAsCAtan2) {
  const double xs[] = {1.0, -1.0, 1e-310, -1e-310, 3.5e300, -3.5e300, 0.7, -0.7, 0.0, -0.0, HUGE_VAL, -HUGE_VAL};
  for (double y : {0.0, -0.0})
    for (double x : xs) {
      const double want = std::atan2(y, x);
      const double got = flt::fatan2(y, x);
      EXPECT_EQ(std::memcmp(&want, &got, sizeof want), 0) << "fatan2(" << y << ", " << x << ") = " << got;
      double p0, p1;
      flt::fatan2_pair(y, x, 0.5, 0.25, p0, p1);
      EXPECT_EQ(std::memcmp(&want, &p0, sizeof want), 0) << "fatan2_pair(" << y << ", " << x << ")";
    }
}

// Above 511 points an anchor's bucket filling runs in several runs of packed counters. 520 contacts: 40 random
// ones in general position, and between them 480 copies of one more (an anchor of two copies is degenerate, and
// a quadruple with two copies is not FC, so the run stays short). Anchor (0, 1) has 518 points, the last seven
// random ones in a second run. The float stream equals the exact one (count and order-free checksum).
TEST(Findints, MoreThan511PointsPerAnchor) {
  SplitMix64 r(2024);
  auto random_contact = [&] {
    Contact c;
    c.p = {2 * r.unit() - 1, 2 * r.unit() - 1, 0};
    const double a = 6.283185307179586 * r.unit();
    c.n = {std::cos(a), std::sin(a), 0};
    return c;
  };
  ContactSet cs;
  cs.dim = 2;
  for (int i = 0; i < 2; ++i) cs.contacts.push_back(random_contact());
  const Contact copy = random_contact();
  for (int i = 0; i < 480; ++i) cs.contacts.push_back(copy);
  for (int i = 0; i < 38; ++i) cs.contacts.push_back(random_contact());
  struct Tally {
    std::uint64_t n = 0, sum = 0;
  };
  auto sink_of = [](Tally& t) {
    return QuadSink{[](void* c, const Quad& q) {
                      auto* x = static_cast<Tally*>(c);
                      ++x->n;
                      x->sum += (quad_rank(q) + 1) * 0x9e3779b97f4a7c15ULL;
                    },
                    &t};
  };
  Tally f, e;
  (*find_method("findints")).enumerate(cs, sink_of(f), Progress{}, Shard{});
  ex::findints_exact_stream(cs, sink_of(e), Progress{}, Shard{});
  EXPECT_GT(e.n, 0u);
  EXPECT_EQ(f.n, e.n);
  EXPECT_EQ(f.sum, e.sum);
  std::printf("  n = 520: %llu FC quadruples, findints = findints-exact\n", static_cast<unsigned long long>(e.n));
}
