// tests/test_naive.cpp — the faithful §4.4.1 float test and its variants.
#include <gtest/gtest.h>

#include "exact/planar_fc_memo.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {
ContactSet object(const std::string& name) {
  for (auto& o : embedded_objects())
    if (o.object == name) return o;
  throw std::runtime_error("no object " + name);
}
}  // namespace

TEST(Naive, ClearCases) {
  const Quad q{0, 1, 2, 3};
  const ContactSet fc = make_planar("fc", {{0.5, -1, 0, 1}, {0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}});
  const ContactSet no = make_planar("no", {{0.5, -1, 0, 1}, {-0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}});
  for (const auto* m : {find_method("naive"), find_method("naive-corrected"), find_method("naive-ld")}) {
    EXPECT_TRUE(decides_fc(*m, fc, q));
    EXPECT_FALSE(decides_fc(*m, no, q));
  }
}

// Away from degeneracies the faithful algorithm is right: evaluated exactly it matches the oracle on random
// (generic) quadruples; with exact arithmetic the corrected variant matches everywhere it was tried.
TEST(Naive, ExactEvaluationMatchesOracleOnGenericInput) {
  SplitMix64 rng(3);
  int fc = 0;
  for (int it = 0; it < 20000; ++it) {
    ContactSet cs;
    for (int k = 0; k < 4; ++k) {
      Contact c;
      c.p = {2 * rng.unit() - 1, 2 * rng.unit() - 1, 0};
      c.n = {2 * rng.unit() - 1, 2 * rng.unit() - 1, 0};
      cs.contacts.push_back(c);
    }
    const Quad q{0, 1, 2, 3};
    const bool o = ex::planar_fc_exact(cs, q);
    ASSERT_EQ((*find_method("naive")).exactly(cs, q), o);
    ASSERT_EQ((*find_method("naive-corrected")).exactly(cs, q), o);
    fc += o;
  }
  EXPECT_GT(fc, 500);
}

TEST(Naive, BatchAndSingleAgree) {
  const ContactSet hex = object("hexagon");
  ContactSet cs = hex;
  cs.contacts.resize(30);
  for (std::size_t i = 0; i < 30; ++i) cs.contacts[i] = hex.contacts[i * 6 + 1];
  for (const auto* m : {find_method("naive"), find_method("naive-fma"), find_method("naive-corrected"), find_method("naive-ld")}) {
    if (!m->is_available()) continue;
    BitVec b(quad_count(30));
    m->decide_all(cs, b, Progress{});
    for (std::uint64_t r = 0; r < b.size(); ++r) {
      Quad q{};
      // colex unrank by search (test-local, independent of the harness)
      std::uint64_t rest = r;
      for (int k = 4; k >= 1; --k) {
        std::uint32_t x = static_cast<std::uint32_t>(k) - 1;
        while (binom(x + 1, static_cast<unsigned>(k)) <= rest) ++x;
        q[static_cast<std::size_t>(k - 1)] = x;
        rest -= binom(x, static_cast<unsigned>(k));
      }
      ASSERT_EQ(b.get(r), decides_fc(*m, cs, q)) << r;
    }
  }
}

// naive-fma is really compiled with contraction: on the hexagon (slanted sides) its verdicts differ from naive's.
TEST(Naive, FmaVariantDiffersFromPlainDouble) {
  if (!(*find_method("naive-fma")).is_available()) GTEST_SKIP() << "CPU without FMA: naive-fma is unavailable (reported as such)";
  // torques on the circle (on the hexagon one product is exact, n_y being 0 or ±1/2, so contraction cannot show)
  const ContactSet circle = object("circle");
  const auto w0 = (*find_method("naive")).rounded_wrenches(circle);
  const auto w1 = (*find_method("naive-fma")).rounded_wrenches(circle);
  int torque_differs = 0;
  for (std::size_t i = 0; i < w0.size(); ++i) torque_differs += w0[i].t != w1[i].t;
  EXPECT_GT(torque_differs, 0) << "FMA contraction changed no torque";
  const ContactSet hex = object("hexagon");
  ContactSet cs = hex;
  cs.contacts.resize(60);
  for (std::size_t i = 0; i < 60; ++i) cs.contacts[i] = hex.contacts[i * 3 + 2];
  BitVec a(quad_count(60)), b(quad_count(60));
  (*find_method("naive")).decide_all(cs, a, Progress{});
  (*find_method("naive-fma")).decide_all(cs, b, Progress{});
  EXPECT_FALSE(a == b);
}

// The float wrenches are the IEEE-rounded torques: the torque of naive (double) is fl(fl(px ny) − fl(py nx)).
TEST(Naive, FloatWrenchesAreTheRoundedOnes) {
  const ContactSet c = object("circle");
  const auto w = (*find_method("naive")).rounded_wrenches(c);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& k = c.contacts[i];
    volatile double a = k.p[0] * k.n[1];
    volatile double b = k.p[1] * k.n[0];
    EXPECT_EQ(w[i].t, a - b);
    EXPECT_EQ(w[i].fx, k.n[0]);
    EXPECT_EQ(w[i].fy, k.n[1]);
  }
}
