// tests/test_exact_geometry.cpp — the third reference (docs/exact-geometry.md) on the embedded exact-geometry
// corpus: a frictionless circle and donut have no FC grasp, the whole-set boundary classification equals the
// per-quadruple one (indexing of the sign and containment tables), hand-made boundary grasps, and compare's
// geometry reference. The counts are checked against rational Carathéodory in tests/python/test_exact_geometry.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exact/planar_boundary.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/compare.hpp"
#include "harness/embedded_corpus.hpp"
#include "fuzz/generators.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {
ContactSet planar(std::vector<std::array<double, 4>> rows) {
  ContactSet cs;
  cs.object = "hand";
  for (const auto& r : rows) cs.contacts.push_back({{r[0], r[1], 0}, {r[2], r[3], 0}});
  return cs;
}
}  // namespace

TEST(ExactGeometry, EmbeddedPairsAreComplete) {
  const auto xs = embedded_exact_objects();
  ASSERT_EQ(xs.size(), 9u);
  for (const auto& x : xs) {
    EXPECT_EQ(x.exact.size(), 200u);
    EXPECT_EQ(x.unit.object, x.exact.object + "-unit");
    for (std::size_t i = 0; i < x.exact.size(); ++i) {
      EXPECT_EQ(x.exact.contacts[i].p, x.unit.contacts[i].p);
    }
  }
}

TEST(ExactGeometry, FrictionlessCircleAndDonutHaveNoFcGrasp) {
  for (const auto& x : embedded_exact_objects()) {
    if (x.exact.object != "circle-exact" && x.exact.object != "donut-exact") continue;
    BitVec fc(quad_count(x.exact.size())), hull(quad_count(x.exact.size()));
    ex::planar_fc_exact_all(x.exact, fc, {});
    EXPECT_EQ(fc.count(), 0u) << x.exact.object;
    ex::planar_in_hull_all(x.exact, hull, {});
    EXPECT_GT(hull.count(), 0u) << x.exact.object;  // many grasps balance: the normals span the plane positively
    // the twin's rounding residue makes FC grasps out of nothing
    BitVec twin(quad_count(x.unit.size()));
    ex::planar_fc_exact_all(x.unit, twin, {});
    EXPECT_GT(twin.count(), 0u) << x.unit.object;
  }
}

TEST(ExactGeometry, WholeSetBoundaryEqualsPerQuadruple) {
  for (const auto& x : embedded_exact_objects()) {
    for (const ContactSet* cs : {&x.exact, &x.unit}) {
      const std::uint64_t q = quad_count(cs->size());
      BitVec hull(q), fc(q);
      ex::planar_in_hull_all(*cs, hull, {});
      ex::planar_fc_exact_all(*cs, fc, {});
      EXPECT_EQ(fc.count_and_not(hull), 0u) << cs->object;  // FC lies in the hull
      for (std::uint64_t r = 0; r < q; r += 7919) {  // a prime stride through the colex order
        const Quad quad = quad_unrank(r);
        ASSERT_EQ(hull.get(r), ex::planar_in_hull(*cs, quad)) << cs->object << " rank " << r;
      }
    }
  }
}

TEST(ExactGeometry, HandMadeBoundaryGrasps) {
  // two opposite pairs on the parallel sides y = ±1/2 of a rectangle, at the same x: equilibrium, no closure
  const ContactSet par = planar({{-0.25, -0.5, 0, 1}, {0.25, -0.5, 0, 1}, {-0.25, 0.5, 0, -1}, {0.25, 0.5, 0, -1}});
  EXPECT_FALSE(ex::planar_fc_exact(par, {0, 1, 2, 3}));
  EXPECT_TRUE(ex::planar_in_hull(par, {0, 1, 2, 3}));
  // four contacts of a unit disk centred at the origin, normals to the centre, spanning the plane: balance only
  const ContactSet disk = planar({{1, 0, -1, 0}, {0, 1, 0, -1}, {-1, 0, 1, 0}, {0, -1, 0, 1}});
  EXPECT_FALSE(ex::planar_fc_exact(disk, {0, 1, 2, 3}));
  EXPECT_TRUE(ex::planar_in_hull(disk, {0, 1, 2, 3}));
  // the same four normals all on one side: no balance at all
  const ContactSet side = planar({{1, 0, -1, 0}, {0, 1, 0, -1}, {0.5, 0, -1, 0}, {0, 0.5, 0, -1}});
  EXPECT_FALSE(ex::planar_in_hull(side, {0, 1, 2, 3}));
  // a square grasped on all four sides, each pair of opposite contacts offset against the other pair's torque:
  // force closure, interior
  const ContactSet pin = planar({{0.25, -0.5, 0, 1}, {-0.25, 0.5, 0, -1}, {-0.5, 0.25, 1, 0}, {0.5, -0.25, -1, 0}});
  EXPECT_TRUE(ex::planar_fc_exact(pin, {0, 1, 2, 3}));
  EXPECT_TRUE(ex::planar_in_hull(pin, {0, 1, 2, 3}));
}

TEST(ExactGeometry, CompareGeometryReference) {
  for (const auto& x : embedded_exact_objects()) {
    if (x.exact.object != "rectangle-exact") continue;
    CompareOptions co;
    co.progress = false;
    co.geometry = &x.exact;
    co.sample = 30000;
    const CompareResult r = compare(x.unit, {"naive", "exact"}, co);
    ASSERT_TRUE(r.geometry.present);
    // the rectangle's unit normals are exact (axis-parallel): its twin's judge is the truth
    EXPECT_EQ(r.geometry.input_false_positive + r.geometry.input_false_negative, 0u);
    EXPECT_GT(r.geometry.boundary, 0u);
    for (const auto& m : r.methods) EXPECT_LE(m.geo_boundary_fc, m.geo_false_positive);
    ContactSet other = x.exact;
    other.contacts.pop_back();
    co.geometry = &other;
    EXPECT_THROW(compare(x.unit, {"naive"}, co), std::invalid_argument);
  }
}

namespace {
struct Words : fuzz::WordSource {
  SplitMix64 rng{12345};
  std::uint64_t next() override { return rng.next(); }
};
int ulps_apart(double a, double b) {
  int k = 0;
  while (a != b && k < 10) a = std::nextafter(a, b), ++k;
  return a == b ? k : -1;
}
}  // namespace

// The fuzz classes exact-geometry and exact-geometry-Kulp: contacts of a corpus/2d-exact object, and then exactly
// one coordinate of one contact K ulps away from the stored one.
TEST(ExactGeometry, FuzzClassesNudgeOneCoordinateByKUlps) {
  const auto xs = embedded_exact_objects();
  const auto& classes = fuzz::generator_classes();
  for (int K = 0; K <= 4; ++K) {
    const std::string name = K ? "exact-geometry-" + std::to_string(K) + "ulp" : "exact-geometry";
    auto it = std::find_if(classes.begin(), classes.end(), [&](const auto& c) { return name == c.name; });
    ASSERT_NE(it, classes.end()) << name;
    Words w;
    for (int rep = 0; rep < 200; ++rep) {
      const ContactSet cs = it->make(w);
      ASSERT_GE(cs.size(), 4u);
      ASSERT_LE(cs.size(), 7u);
      const ContactSet* src = nullptr;
      for (const auto& x : xs)
        if (x.exact.object == cs.object) src = &x.exact;
      ASSERT_NE(src, nullptr) << cs.object;
      int changed = 0, by = 0;
      for (const auto& c : cs.contacts) {
        // a stored contact equal to c, or else one that differs in exactly one coordinate
        bool found = false;
        int best = 5, d_best = -1;
        for (const auto& s : src->contacts) {
          const double a[4] = {c.p[0], c.p[1], c.n[0], c.n[1]}, b[4] = {s.p[0], s.p[1], s.n[0], s.n[1]};
          int diff = 0, d = 0;
          for (int i = 0; i < 4; ++i)
            if (a[i] != b[i]) ++diff, d = ulps_apart(a[i], b[i]);
          if (diff < best && (diff == 0 || d > 0)) best = diff, d_best = d;
        }
        found = best <= 1;
        if (best == 1) ++changed, by = d_best;
        ASSERT_TRUE(found) << name << " rep " << rep;
      }
      EXPECT_EQ(changed, K ? 1 : 0) << name << " rep " << rep;
      if (K) EXPECT_EQ(by, K) << name << " rep " << rep;
    }
  }
}

// libFuzzer's words run out (zeros from then on): every planar class must still decode, in bounded time. The
// exact-geometry classes once looped forever drawing distinct contact indices from a stream of zeros.
TEST(ExactGeometry, EveryPlanarClassDecodesFromExhaustedWords) {
  const std::uint8_t few[3] = {1, 2, 3};
  for (const auto& c : fuzz::generator_classes()) {
    fuzz::ByteWords none(nullptr, 0), short_input(few, sizeof few);
    EXPECT_GE(c.make(none).size(), 4u) << c.name;
    EXPECT_GE(c.make(short_input).size(), 4u) << c.name;
  }
}
