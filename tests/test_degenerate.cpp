// tests/test_degenerate.cpp — hand-built exact degeneracies with known verdicts. Every exact tier (`exact` fast
// path, `exact-gmp`, `quickhull`, `lp`) must give the expected verdict under all 24 orders of the contacts; the
// corrected naive algorithm evaluated exactly must too; the faithful naive algorithm's known gap (flat cones) shows.
#include <gtest/gtest.h>

#include <gmpxx.h>

#include <algorithm>

#include "exact/planar_fc_memo.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"

using namespace fcv;

namespace {

struct Case {
  const char* name;
  std::vector<std::array<double, 4>> contacts;  // px py nx ny
  bool fc;
};

// A contact whose wrench is exactly (fx, fy, t); needs fy != 0 and t/fy exact.
std::array<double, 4> from_wrench(double fx, double fy, double t) { return {t / fy, 0.0, fx, fy}; }

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      // Rectangle [-1,1]²: bottom x=.5 (τ .5), top x=.6 (τ -.6), left y=-.5 (τ .5), right y=.1 (τ .1): λ = (6,6,1,1).
      {"pinwheel on a rectangle", {{0.5, -1, 0, 1}, {0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}}, true},
      {"the same, one torque sign flipped", {{0.5, -1, 0, 1}, {-0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}},
       false},
      // three contacts on the bottom side: their wrenches (0, 1, x) are exactly coplanar (f_x = 0)
      {"three contacts on one side of a rectangle", {{-0.5, -1, 0, 1}, {0.25, -1, 0, 1}, {0.75, -1, 0, 1}, {1, 0.5, -1, 0}},
       false},
      {"three on the bottom, one on the top", {{-0.5, -1, 0, 1}, {0.25, -1, 0, 1}, {0.75, -1, 0, 1}, {0, 1, 0, -1}}, false},
      {"concurrent lines of action through the origin", {{1, 0, -1, 0}, {0, 1, 0, -1}, {-1, 0, 1, 0}, {0, -1, 0, 1}}, false},
      {"concurrent lines through (0.5, 0.25)",
       {{1.5, 0.25, -1, 0}, {0.5, 1.25, 0, -1}, {-0.5, 0.25, 1, 0}, {0.5, -0.75, 0, 1}}, false},
      {"concurrent, unequal normals", {{0.5 + 3, 0.25, -3, 0}, {0.5, 0.25 + 0.5, 0, -0.5}, {0.5 - 2, 0.25 - 2, 2, 2},
                                      {0.5 + 0.125, 0.25 - 0.25, -0.125, 0.25}}, false},
      {"parallel normals", {{0, 0, 0, 1}, {1, 0, 0, 1}, {-1, 3, 0, 1}, {2, 5, 0, 2}}, false},
      {"parallel and opposite normals", {{0, -1, 0, 1}, {1, -1, 0, 1}, {0.5, 1, 0, -1}, {-0.5, 1, 0, -1}}, false},
      {"antipodal pairs on two lines", {{0, -1, 0, 1}, {0, 1, 0, -1}, {-1, 0, 1, 0}, {1, 0, -1, 0}}, false},
      {"duplicate contacts of a closure triple", {{0.5, -1, 0, 1}, {0.5, -1, 0, 1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}},
       false},
      {"a closure grasp with one contact repeated", {{0.5, -1, 0, 1}, {0.6, 1, 0, -1}, {0.6, 1, 0, -1}, {1, 0.1, -1, 0}},
       false},
      // w3 = w1 + w2 exactly: (1,0,0), (0,1,0), (1,1,0) from contacts at the origin
      {"exactly coplanar wrench triple (w3 = w1 + w2)", {{0, 0, 1, 0}, {0, 0, 0, 1}, {0, 0, 1, 1}, {0.5, -1, -1, -1}},
       false},
      // −w4 = w1 + w2 exactly on a facet of cone(w1, w2, w3)
      {"-w4 on a facet of the cone of the others",
       {{0, -1, 1, 0}, {1, 0, 0, 1}, {-1, 0, -1, -1}, {2, 0, -1, -1}}, false},
      {"-w4 strictly inside the cone of the others", {{0, -1, 1, 0}, {1, 0, 0, 1}, {-1, 0, -1, -1}, {3, 0, -1, -1}},
       true},
      // wrenches built directly: a positive null vector of rank 3, with tiny dyadic coordinates
      {"tiny but exact closure", {from_wrench(0x1p-40, 0x1p-40, 0x1p-60), from_wrench(-0x1p-40, 0x1p-40, 0x1p-60),
                                  from_wrench(0, -0x1p-40, 0x1p-60), from_wrench(0, 0x1p-41, -0x1p-58)},
       true},
      {"duplicate contacts with inexact torques",
       {{0.1, 0.2, 0.3, 0.7}, {0.1, 0.2, 0.3, 0.7}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}}, false},
  };
  return c;
}

ContactSet set_of(const Case& c, const std::array<int, 4>& order) {
  std::vector<std::array<double, 4>> v;
  for (int i : order) v.push_back(c.contacts[static_cast<std::size_t>(i)]);
  return make_planar("case", v);
}

}  // namespace

TEST(Degenerate, ExactTiersGiveTheKnownVerdictInEveryOrder) {
  const char* names[] = {"exact", "exact-gmp", "quickhull", "lp", "naive-corrected"};
  for (const auto& c : cases()) {
    std::array<int, 4> order{0, 1, 2, 3};
    do {
      const ContactSet cs = set_of(c, order);
      const Quad q{0, 1, 2, 3};
      for (const char* n : names) {
        const Method* m = find_method(n);
        ASSERT_NE(m, nullptr);
        const bool v = m->exactly ? m->exactly(cs, q) : decides_fc(*m, cs, q);
        EXPECT_EQ(v, c.fc) << c.name << " / " << n << " order " << order[0] << order[1] << order[2] << order[3];
      }
      // batch path (sign table) on the same four contacts
      BitVec b(1);
      ex::planar_fc_exact_all(cs, b, Progress{});
      EXPECT_EQ(b.get(0), c.fc) << c.name << " (sign table)";
    } while (std::next_permutation(order.begin(), order.end()));
  }
}

TEST(Degenerate, FaithfulNaiveHasTheFlatConeGap) {
  // Three coplanar wrenches (contacts on the bottom side) in angular order: the faithful §4.4.1 algorithm keeps
  // w_a × w_b unflipped when the third wrench lies on the plane, and in exact arithmetic it answers FC here; the
  // oracle says not FC. This is the algorithmic fault the report attributes; naive-corrected does not have it.
  const ContactSet cs = make_planar("gap", {{-0.5, -1, 0, 1}, {0.25, -1, 0, 1}, {0.75, -1, 0, 1}, {1, 0.5, -1, 0}});
  const Quad q{0, 1, 2, 3};
  EXPECT_FALSE(decides_fc(*find_method("exact"), cs, q));
  EXPECT_TRUE(find_method("naive")->exactly(cs, q));
  EXPECT_TRUE(decides_fc(*find_method("naive"), cs, q));
  EXPECT_FALSE(decides_fc(*find_method("naive-corrected"), cs, q));
  EXPECT_FALSE(find_method("naive-corrected")->exactly(cs, q));
}

TEST(Degenerate, OrientationSignIsExactOnNearCancellation) {
  // torque p_x n_y − p_y n_x with p_x n_y = p_y n_x in exact arithmetic but not in double rounding
  const PlanarWrenchExpr a = exact_wrench_expr(Contact{{0.1, 0.3, 0}, {0.3, 0.1 * 3, 0}});
  const PlanarWrenchExpr b = given_wrench_expr(1, 0, 0);
  const PlanarWrenchExpr c = given_wrench_expr(0, 1, 0);
  // det(a, b, c) = torque(a)·det2(b, c)... = torque(a)
  const mpq_class t = mpq_class(0.1) * mpq_class(0.1 * 3) - mpq_class(0.3) * mpq_class(0.3);
  EXPECT_EQ(ex::orientation(a, b, c), sgn(t));
  EXPECT_NE(sgn(t), 0);
}
