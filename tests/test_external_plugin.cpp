// tests/test_external_plugin.cpp — the plugin path (peers/plugin.cpp, docs/external-methods.md §Plugin ABI): fcv's
// own `naive` behind the C ABI (bench/naive_plugin.cpp) gives verdicts identical to the in-tree method on every
// quadruple of every planar corpus object, through the harness's batch path (compare's decide batches, run
// concurrently), and compare() judges it with its declared boundary convention.
#include <gtest/gtest.h>

#include "harness/compare.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/external.hpp"
#include "harness/queries.hpp"
#include "harness/registry.hpp"

namespace {

using namespace fcv;

const Method& plugin() {
  static const Method& m = [] () -> const Method& {
    ExternalDecl d = parse_method_spec(std::string("plugin:naive-plugin=") + FCV_NAIVE_PLUGIN);
    set_declaration(d, "boundary", "either");
    return register_external(d);
  }();
  return m;
}

TEST(ExternalPlugin, VerdictsEqualNaiveOnEveryQuadrupleOfTheCorpus) {
  const Method& naive = *find_method("naive");
  const Method& p = plugin();
  for (const ContactSet& cs : embedded_objects()) {
    const BitVec want = run_method(naive, cs, false);
    const std::uint64_t q = quad_count(cs.size());
    Queries qs;
    qs.count = q;
    std::uint64_t differ = 0, fc = 0;
    std::vector<Quad> batch;
    std::vector<Verdict> v;
    for (std::uint64_t i0 = 0; i0 < q; i0 += 1 << 20) {
      const std::uint64_t i1 = std::min<std::uint64_t>(q, i0 + (1 << 20));
      qs.slice(i0, i1, batch);
      p.decide(cs, batch, v);
      ASSERT_EQ(v.size(), batch.size());
      for (std::uint64_t i = i0; i < i1; ++i) {
        const bool said = v[i - i0] == Verdict::FC;
        fc += said;
        differ += said != want.get(i);
      }
    }
    EXPECT_EQ(differ, 0u) << cs.object;
    EXPECT_EQ(fc, want.count()) << cs.object;
  }
}

TEST(ExternalPlugin, CompareCountsItLikeNaiveOutsideTheBoundary) {
  ContactSet cs;
  for (auto& o : embedded_objects())
    if (o.object == "hexagon") cs = o;  // parallel sides: many boundary grasps
  ASSERT_EQ(cs.object, "hexagon");
  plugin();
  CompareOptions co;
  co.progress = false;
  co.sample = 50000;
  const CompareResult r = compare(cs, {"naive", "naive-plugin"}, co);
  const MethodResult &n = r.methods[0], &p = r.methods[1];
  EXPECT_EQ(p.fc, n.fc);
  EXPECT_TRUE(p.boundary_declared);
  EXPECT_GT(p.boundary_grasps, 0u);
  EXPECT_EQ(p.boundary_faults, 0u);  // convention "either"
  // the boundary grasps naive says FC on are its false positives, and the plugin's boundary FC answers
  EXPECT_EQ(n.false_positive, p.false_positive + p.boundary_fc);
  EXPECT_EQ(n.false_negative, p.false_negative);
  EXPECT_EQ(r.boundary_grasps, p.boundary_grasps);
}

}  // namespace
