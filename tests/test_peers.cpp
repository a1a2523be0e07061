// tests/test_peers.cpp — the Q-distance test and the qhull peers: known verdicts, qhull failures counted apart,
// the exact evaluation of each peer's rule, and repeatable joggling.
#include <gtest/gtest.h>

#include "exact/planar_fc_memo.hpp"
#include "float/qhull_peer.hpp"
#include "harness/compare.hpp"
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
  EXPECT_TRUE(flt::qd.decide(pinwheel(), kQ));
  EXPECT_FALSE(flt::qd.decide(not_fc(), kQ));
  EXPECT_FALSE(flt::qd.decide(flat(), kQ));
  EXPECT_FALSE(flt::qd.decide(on_facet(), kQ));
  EXPECT_FALSE(flt::qd.decide_exactly(on_facet(), kQ));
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
    ASSERT_EQ(flt::qd.decide_exactly(cs, kQ), ex::planar_fc_exact(cs, kQ)) << format_contacts(cs);
  }
}

TEST(Peers, KnownVerdictsAndFlatHullsFail) {
  using flt::kFC;
  using flt::kHullFailed;
  using flt::kNotFC;
  for (auto st : {flt::qhull_graspit_status, flt::qhull_openrave_status, flt::qhull_simox_status}) {
    EXPECT_EQ(st(pinwheel(), kQ), kFC);
    EXPECT_EQ(st(not_fc(), kQ), kNotFC);
  }
  EXPECT_EQ(flt::qhull_graspit_status(flat(), kQ), kHullFailed);   // qhull: initial simplex is flat
  EXPECT_EQ(flt::qhull_openrave_status(flat(), kQ), kHullFailed);
  EXPECT_NE(flt::qhull_simox_status(flat(), kQ), kHullFailed);     // QJ joggles it into a hull
  // the origin on a facet: GraspIt! counts offset 0 as inside; OpenRAVE rejects |offset| < 1e-15
  EXPECT_EQ(flt::qhull_graspit_status(on_facet(), kQ), kFC);
  EXPECT_EQ(flt::qhull_openrave_status(on_facet(), kQ), kNotFC);
  EXPECT_TRUE(flt::qhull_graspit.decide_exactly(on_facet(), kQ));    // the closed-hull rule, exactly: FC
  EXPECT_FALSE(flt::qhull_openrave.decide_exactly(on_facet(), kQ));
  EXPECT_TRUE(flt::qhull_simox.decide_exactly(on_facet(), kQ));      // within 1e-4
  EXPECT_FALSE(ex::planar_fc_exact(on_facet(), kQ));
}

TEST(Peers, SimoxJoggleRepeats) {
  ContactSet hex;
  for (auto& o : embedded_objects())
    if (o.object == "hexagon") hex = o;
  SplitMix64 rng(4);
  for (int it = 0; it < 2000; ++it) {
    const Quad q = random_quad(rng, 200);
    const auto a = flt::qhull_simox_status(hex, q);
    EXPECT_EQ(a, flt::qhull_simox_status(hex, q));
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
      const bool truth = ex->decide(rect, q);
      const std::uint8_t st = m.method->status ? m.method->status(rect, q) : (m.method->decide(rect, q) ? 1 : 0);
      failed += st == flt::kHullFailed;
      failed_fc += st == flt::kHullFailed && truth;
      fp += st == flt::kFC && !truth;
      fn += st != flt::kFC && truth;
    }
    EXPECT_EQ(m.hull_failed, failed) << m.method->name;
    EXPECT_EQ(m.hull_failed_fc, failed_fc) << m.method->name;
    EXPECT_EQ(m.false_positive, fp) << m.method->name;
    EXPECT_EQ(m.false_negative, fn) << m.method->name;
    EXPECT_EQ(m.fp_attr.input + m.fp_attr.rounding + m.fp_attr.algorithmic, fp);
  }
  EXPECT_GT(r.methods[0].hull_failed, 0u);  // rectangles have flat wrench sets: qhull fails on them
  EXPECT_EQ(r.methods[3].hull_failed, 0u);
}
