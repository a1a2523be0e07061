// tests/test_lp.cpp — the exact LP oracle decides positive spanning for any count and dimension. Checked on known
// sets, and against a brute-force supporting-half-space test (written here, exact over mpq) in R² and R³.
#include <gtest/gtest.h>

#include "exact/planar_fc_memo.hpp"
#include "model/sample.hpp"
#include "oracle/positive_span_lp.hpp"

using namespace fcv;
using V = std::vector<std::vector<mpq_class>>;

namespace {
V pm_basis(std::size_t d) {
  V v;
  for (std::size_t i = 0; i < d; ++i)
    for (int s : {1, -1}) {
      std::vector<mpq_class> e(d, 0);
      e[i] = s;
      v.push_back(e);
    }
  return v;
}

// Brute force, d = 2 or 3: V fails to positively span iff rank < d or some closed half-space {u·x <= 0} through the
// origin contains V; such a u can be rotated until its boundary holds d−1 independent members of V.
bool brute_positive_span(const V& v, std::size_t d) {
  if (orc::exact_rank(v) < d) return false;
  std::vector<std::vector<mpq_class>> normals;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (d == 2) normals.push_back({-v[i][1], v[i][0]});
    else
      for (std::size_t j = i + 1; j < v.size(); ++j)
        normals.push_back({v[i][1] * v[j][2] - v[i][2] * v[j][1], v[i][2] * v[j][0] - v[i][0] * v[j][2],
                           v[i][0] * v[j][1] - v[i][1] * v[j][0]});
  }
  for (const auto& u : normals)
    for (int s : {1, -1}) {
      bool all = true;
      for (const auto& x : v) {
        mpq_class dot = 0;
        for (std::size_t k = 0; k < d; ++k) dot += u[k] * x[k];
        if (s * sgn(dot) > 0) { all = false; break; }
      }
      bool zero = true;
      for (const auto& c : u) zero = zero && sgn(c) == 0;
      if (all && !zero) return false;
    }
  return true;
}
}  // namespace

TEST(LP, KnownSets) {
  for (std::size_t d = 1; d <= 6; ++d) {
    V v = pm_basis(d);
    EXPECT_TRUE(orc::positively_spans(v, d)) << d;
    v.pop_back();
    EXPECT_FALSE(orc::positively_spans(v, d)) << d;
    // simplex: e_1..e_d and −(e_1+..+e_d)
    V s;
    for (std::size_t i = 0; i < d; ++i) {
      std::vector<mpq_class> e(d, 0);
      e[i] = 1;
      s.push_back(e);
    }
    s.push_back(std::vector<mpq_class>(d, -1));
    EXPECT_TRUE(orc::positively_spans(s, d)) << d;
    s.back()[0] = 1;  // now everything has x_0 >= 0
    EXPECT_FALSE(orc::positively_spans(s, d)) << d;
  }
  // v and −v only: a positive null vector but rank 1 < 2
  EXPECT_FALSE(orc::positively_spans({{1, 2}, {-1, -2}}, 2));
  EXPECT_FALSE(orc::positively_spans({{1, 2}, {-1, -2}, {2, 4}}, 2));
  // three vectors at 120°, rational
  EXPECT_TRUE(orc::positively_spans({{2, 0}, {-1, 2}, {-1, -2}}, 2));
  // fewer than d+1 vectors
  EXPECT_FALSE(orc::positively_spans({{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}}, 3));
  // six-dimensional wrench-like set with a huge and a tiny coordinate
  V w = pm_basis(6);
  w[0][1] = mpq_class(1, 1000000007);
  w[3][5] = mpq_class("123456789012345678901234567890");
  EXPECT_TRUE(orc::positively_spans(w, 6));
}

TEST(LP, AgreesWithBruteForceInR2AndR3) {
  SplitMix64 rng(5);
  int spans = 0, total = 0;
  for (std::size_t d : {2u, 3u})
    for (int it = 0; it < 1500; ++it) {
      const std::size_t m = d + 1 + rng.below(4);  // 3..5 in R², 4..6 in R³
      V v(m, std::vector<mpq_class>(d));
      for (auto& x : v)
        for (auto& c : x) c = mpq_class(static_cast<int>(rng.below(5)) - 2, 1 + rng.below(3));
      const bool lp = orc::positively_spans(v, d);
      ASSERT_EQ(lp, brute_positive_span(v, d)) << "d " << d << " it " << it;
      spans += lp;
      ++total;
    }
  EXPECT_GT(spans, 100);
  EXPECT_LT(spans, total - 100);
}

TEST(LP, PlanarAdaptorAgreesWithExactOnRandomQuadruples) {
  SplitMix64 rng(11);
  int fc = 0;
  for (int it = 0; it < 3000; ++it) {
    ContactSet cs;
    for (int k = 0; k < 4; ++k) {
      Contact c;
      c.p = {static_cast<double>(static_cast<int>(rng.below(7)) - 3) / 2, rng.unit() - 0.5, 0};
      c.n = {static_cast<double>(static_cast<int>(rng.below(3)) - 1), rng.unit() - 0.5, 0};
      cs.contacts.push_back(c);
    }
    const Quad q{0, 1, 2, 3};
    const bool e = ex::planar_fc_exact(cs, q);
    ASSERT_EQ(orc::lp_planar_fc(cs, q), e) << it;
    fc += e;
  }
  EXPECT_GT(fc, 50);
}
