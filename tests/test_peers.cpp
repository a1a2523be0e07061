// tests/test_peers.cpp — the Q-distance test and the qhull peers: known verdicts, qhull failures counted apart,
// the exact evaluation of each peer's rule, and repeatable joggling.
#include <gtest/gtest.h>

#include "exact/planar_fc_memo.hpp"
#include "peers/qhull_peer.hpp"
#include "harness/compare.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {
const Quad kQ{0, 1, 2, 3};
ContactSet pinwheel() { return make_planar("fc", {{0.5, -1, 0, 1}, {0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}}); }
ContactSet not_fc() { return make_planar("no", {{0.5, -1, 0, 1}, {-0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}}); }
// all four wrenches (0, ±1, τ): coplanar points, a flat hull
ContactSet flat() { return make_planar("flat", {{0.5, -1, 0, 1}, {-0.25, -1, 0, 1}, {0.6, 1, 0, -1}, {-0.7, 1, 0, -1}}); }
// −w4 on a facet of the cone of the others: the origin lies on a facet of the tetrahedron
ContactSet on_facet() { return make_planar("facet", {{0, -1, 1, 0}, {1, 0, 0, 1}, {-1, 0, -1, -1}, {2, 0, -1, -1}}); }
}  // namespace

TEST(QD, KnownVerdictsAndExactEvaluation) {
  EXPECT_TRUE(decides_fc((*find_method("qd")), pinwheel(), kQ));
  EXPECT_FALSE(decides_fc((*find_method("qd")), not_fc(), kQ));
  EXPECT_FALSE(decides_fc((*find_method("qd")), flat(), kQ));
  EXPECT_FALSE(decides_fc((*find_method("qd")), on_facet(), kQ));
  EXPECT_FALSE((*find_method("qd")).exactly(on_facet(), kQ));
  SplitMix64 rng(8);
  for (int it = 0; it < 5000; ++it) {  // exactly evaluated, QD is the positive-span test
    ContactSet cs;
    for (int k = 0; k < 4; ++k) {
      Contact c;
      c.p = {double(int(rng.below(5)) - 2) / 2, double(int(rng.below(5)) - 2) / 2, 0};
      do c.n = {double(int(rng.below(3)) - 1), double(int(rng.below(3)) - 1), 0};
      while (c.n[0] == 0 && c.n[1] == 0);
      cs.contacts.push_back(c);
    }
    ASSERT_EQ((*find_method("qd")).exactly(cs, kQ), ex::planar_fc_exact(cs, kQ)) << format_contacts(cs);
  }
}

TEST(Peers, KnownVerdictsAndFlatHullsFail) {
  auto st = [](const char* name, const ContactSet& cs) {
    std::vector<Verdict> v;
    find_method(name)->decide(cs, {kQ}, v);
    return v.at(0);
  };
  for (const char* m : {"qhull-graspit", "qhull-openrave", "qhull-simox"}) {
    EXPECT_EQ(st(m, pinwheel()), Verdict::FC);
    EXPECT_EQ(st(m, not_fc()), Verdict::NotFC);
  }
  EXPECT_EQ(st("qhull-graspit", flat()), Verdict::Failed);   // qhull: initial simplex is flat
  EXPECT_EQ(st("qhull-openrave", flat()), Verdict::Failed);
  EXPECT_NE(st("qhull-simox", flat()), Verdict::Failed);     // QJ joggles it into a hull
  // the origin on a facet: GraspIt! counts offset 0 as inside; OpenRAVE rejects |offset| < 1e-15
  EXPECT_EQ(st("qhull-graspit", on_facet()), Verdict::FC);
  EXPECT_EQ(st("qhull-openrave", on_facet()), Verdict::NotFC);
  EXPECT_TRUE((*find_method("qhull-graspit")).exactly(on_facet(), kQ));    // the closed-hull rule, exactly: FC
  EXPECT_FALSE((*find_method("qhull-openrave")).exactly(on_facet(), kQ));
  EXPECT_TRUE((*find_method("qhull-simox")).exactly(on_facet(), kQ));      // within 1e-4
  EXPECT_FALSE(ex::planar_fc_exact(on_facet(), kQ));
}

TEST(Peers, SimoxJoggleRepeats) {
  ContactSet hex;
  for (auto& o : embedded_objects())
    if (o.object == "hexagon") hex = o;
  SplitMix64 rng(4);
  for (int it = 0; it < 2000; ++it) {
    const Quad q = random_quad(rng, 200);
    const bool a = decides_fc(*find_method("qhull-simox"), hex, q);
    EXPECT_EQ(a, decides_fc(*find_method("qhull-simox"), hex, q));
  }
}

TEST(Peers, CompareCountsHullFailuresApart) {
  ContactSet rect;
  for (auto& o : embedded_objects())
    if (o.object == "rectangle") rect = o;
  CompareOptions opt;
  opt.progress = false;
  opt.sample = 3000;
  opt.seed = 5;
  const CompareResult r = compare(rect, {"qhull-graspit", "qhull-openrave", "qhull-simox", "qd"}, opt);
  ASSERT_EQ(r.queries, 3000u);
  const Method* ex = find_method("exact");
  const auto sample = sample_quads(200, 3000, 5);
  for (const auto& m : r.methods) {
    std::uint64_t failed = 0, failed_fc = 0, fp = 0, fn = 0;
    for (const auto& q : sample) {
      const bool truth = decides_fc(*ex, rect, q);
      std::vector<Verdict> v;
      m.method->decide(rect, {q}, v);
      const Verdict st = v.at(0);
      failed += st == Verdict::Failed;
      failed_fc += st == Verdict::Failed && truth;
      fp += st == Verdict::FC && !truth;
      fn += st != Verdict::FC && truth;
    }
    EXPECT_EQ(m.failed, failed) << m.method->name();
    EXPECT_EQ(m.failed_fc, failed_fc) << m.method->name();
    EXPECT_EQ(m.false_positive, fp) << m.method->name();
    EXPECT_EQ(m.false_negative, fn) << m.method->name();
    EXPECT_EQ(m.fp_attr.input + m.fp_attr.rounding + m.fp_attr.algorithmic, fp);
  }
  EXPECT_GT(r.methods[0].failed, 0u);  // rectangles have flat wrench sets: qhull fails on them
  EXPECT_EQ(r.methods[3].failed, 0u);
}
