// tests/test_harness.cpp — colex ranks, bit vectors, and the compare runner's counts and attribution sums.
#include <gtest/gtest.h>

#include "harness/compare.hpp"
#include "harness/compare_render.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/sample.hpp"

using namespace fcv;

TEST(Harness, ColexRankIsTheLoopCounter) {
  std::uint64_t r = 0;
  for (std::uint32_t l = 3; l < 25; ++l)
    for (std::uint32_t k = 2; k < l; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i, ++r) {
          const Quad q{i, j, k, l};
          ASSERT_EQ(quad_rank(q), r);
          ASSERT_EQ(quad_unrank(r), q);
        }
  EXPECT_EQ(r, quad_count(25));
  const Quad big{1000, 5000, 70000, 99999};
  EXPECT_EQ(quad_unrank(quad_rank(big)), big);
}

TEST(Harness, BitWriterPacks) {
  BitVec v(130);
  {
    BitWriter w(v);
    for (int i = 0; i < 130; ++i) w.push(i % 3 == 0);
  }
  for (int i = 0; i < 130; ++i) EXPECT_EQ(v.get(static_cast<std::uint64_t>(i)), i % 3 == 0);
  EXPECT_EQ(v.count(), 44u);
}

TEST(Harness, CompareCountsMatchBruteForce) {
  ContactSet hex;
  for (auto& o : embedded_objects())
    if (o.object == "hexagon") hex = o;
  ContactSet cs = hex;
  cs.contacts.resize(36);
  for (std::size_t i = 0; i < 36; ++i) cs.contacts[i] = hex.contacts[i * 5 + 3];
  CompareOptions opt;
  opt.progress = false;
  // the judge is `exact` (its sign table); the brute force below judges with exact-gmp's rational cofactors, one
  // quadruple at a time (no code shared with the table), so the oracle's own count is checked too
  const CompareResult r = compare(cs, {"naive", "naive-corrected", "exact-gmp", "quickhull"}, opt);
  ASSERT_EQ(r.queries, quad_count(36));
  const Method* ref = find_method("exact-gmp");
  std::uint64_t oracle_fc = 0;
  for (std::uint64_t k = 0; k < r.queries; ++k) oracle_fc += decides_fc(*ref, cs, quad_unrank(k));
  EXPECT_EQ(r.oracle_fc, oracle_fc);
  EXPECT_GT(oracle_fc, 0u);
  for (const auto& m : r.methods) {
    std::uint64_t fc = 0, fp = 0, fn = 0;
    for (std::uint64_t k = 0; k < r.queries; ++k) {
      const Quad q = quad_unrank(k);
      const bool said = decides_fc(*m.method, cs, q), truth = decides_fc(*ref, cs, q);
      fc += said;
      fp += said && !truth;
      fn += !said && truth;
    }
    EXPECT_EQ(m.fc, fc) << m.method->name();
    EXPECT_EQ(m.false_positive, fp) << m.method->name();
    EXPECT_EQ(m.false_negative, fn) << m.method->name();
    if (m.attributed) {
      EXPECT_EQ(m.fp_attr.input + m.fp_attr.rounding + m.fp_attr.algorithmic, fp);
      EXPECT_EQ(m.fn_attr.input + m.fn_attr.rounding + m.fn_attr.algorithmic, fn);
    }
  }
  // exact-gmp and quickhull: no faults; naive has the algorithmic flat-cone faults on a hexagon, naive-corrected none
  EXPECT_EQ(r.methods[2].faults(), 0u);
  EXPECT_EQ(r.methods[3].faults(), 0u);
  EXPECT_GT(r.methods[0].fp_attr.algorithmic, 0u);
  EXPECT_EQ(r.methods[1].fp_attr.algorithmic, 0u);
  Json j;
  compare_json(j, r);
  for (const char* key : {"\"input\":{\"file\"", "\"object\"", "\"dim\"", "\"n\"", "\"mu\"", "\"queries\"",
                          "\"oracle\":\"exact\"", "\"tier\"", "\"contract\"", "\"fc\"", "\"false_positive\"",
                          "\"false_negative\"", "\"fault_ratio\"", "\"seconds\""})
    EXPECT_NE(j.str().find(key), std::string::npos) << key;
}

TEST(Harness, UnknownMethodOrWrongInputIsRejected) {
  ContactSet cs = make_planar("x", {{0, 0, 1, 0}, {0, 0, 0, 1}, {0, 0, -1, 0}, {0, 0, 0, -1}});
  CompareOptions opt;
  opt.progress = false;
  EXPECT_THROW(compare(cs, {"no-such"}, opt), std::invalid_argument);
  cs.mu = 0.5;
  EXPECT_THROW(compare(cs, {"naive"}, opt), std::invalid_argument);
}
