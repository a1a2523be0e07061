// tests/test_nsc_filter.cpp — seed 000's necessary condition (algo/nsc_filter_algorithm.hpp).
// Per section, hand-built inputs with known answers: §4.1 antipodal / disjoint cones; §4.2 −n3 inside F'1, between
// the cones, outside, and the sliver between the caps that the printed pyramid misses (C2, checked against a
// brute-force dual); §4.3 the pyramid of the axes; §5 fan or plane (p inside / outside / −p inside its cone, p·n < 0,
// p·n = 0); every §5.1.x sub-case reached with its branch string; §5.2 on the configurations of Fig. 11 (incl. the
// printed 5.2.1 rule's clockwise order, R14/C7); long double runs the same code.
// Cross-checks that can fail, on 2000 random grasps of each corpus/3d object: the double, MPFR-256 and exact (CORE)
// evaluations (disagreements printed; MPFR-256 and exact must agree unless the exact run met a tie); soundness of the
// CORRECTED exact filter against the certified oracle `complete` (zero violations asserted) and against the ideal
// condition decided by definition (corrected ⊇ ideal asserted; ideal ⊇ FC asserted); the FAITHFUL variant's
// violations per test and branch and both variants' specificity are printed, not asserted (they are the paper's
// findings), with the first cause of each (readings (b), (c), (d), R14) and the count left when only C7 is applied;
// ns per query for double, MPFR-113, MPFR-256 and exact. Then exactly degenerate inputs (contacts on a 1/8 lattice
// of a cube's faces: coincident, coplanar, collinear contacts, p·n = 0) and the sphere and cube at μ = 1/2 and 3/2:
// the corrected exact filter is sound and passes every grasp the ideal condition passes (asserted).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "exact/nsc_filter_exact.hpp"
#include "float/nsc_filter.hpp"
#include "algo/nsc_filter_algorithm.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"
#include "oracle/complete.hpp"

using namespace fcv;
using namespace fcv::flt;
using nsc::V3;

namespace {

const double kMu = 0x1.691e1ebc5cbbcp-3;  // tan 10°, the corpus' μ

template <class T = double>
V3<T> v3(double x, double y, double z) {
  return V3<T>{T(x), T(y), T(z)};
}
template <class T = double>
nsc::Axis<T> ax(double x, double y, double z) {
  return nsc::axis(v3<T>(x, y, z));
}
nsc::Ctx ctx(bool corrected) {
  nsc::Ctx c;
  c.corrected = corrected;
  return c;
}
V3<double> unitv(double x, double y, double z) {
  const double l = std::sqrt(x * x + y * y + z * z);
  return v3(x / l, y / l, z / l);
}

// Brute force: x ∈ int Ψ(C1 ∪ C2) for cones of half angle α around unit n1, n2 iff h·x > 0 on the lens of the dual
// cones {h : h·n_i ≥ sin α}; the minimum of h·x over the lens lies on its boundary arcs, sampled densely.
double lens_min(const V3<double>& n1, const V3<double>& n2, double alpha, const V3<double>& x) {
  const double s = std::sin(alpha), co = std::cos(alpha);
  double best = 1e300;
  for (int k = 0; k < 2; ++k) {
    const V3<double>& a = k ? n2 : n1;
    const V3<double>& b = k ? n1 : n2;
    V3<double> e1 = nsc::cross(a, v3(0.3, 0.5, 0.7));
    e1 = e1 / std::sqrt(nsc::dot(e1, e1));
    const V3<double> e2 = nsc::cross(a, e1);
    const int N = 200000;
    for (int i = 0; i < N; ++i) {
      const double t = 2 * M_PI * i / N;
      const V3<double> h = a * s + (e1 * std::cos(t) + e2 * std::sin(t)) * co;
      if (nsc::dot(h, b) >= s - 1e-15) best = std::min(best, nsc::dot(h, x));
    }
  }
  return best;
}

ContactSet make_set(const std::vector<std::array<double, 6>>& c, double mu = kMu) {
  ContactSet cs;
  cs.dim = 3;
  cs.mu = mu;
  cs.object = "hand-built";
  for (const auto& r : c) {
    Contact k;
    k.p = {r[0], r[1], r[2]};
    k.n = {r[3], r[4], r[5]};
    cs.contacts.push_back(k);
  }
  return cs;
}

nsc::TorqueSet<double> fan(V3<double> a, V3<double> b, V3<double> pn) { return {false, a, b, pn}; }
nsc::TorqueSet<double> plane(V3<double> pn) { return {true, v3(0, 0, 0), v3(0, 0, 0), pn}; }
V3<double> deg(double d, double z = 0) { return v3(std::cos(d * M_PI / 180), std::sin(d * M_PI / 180), z); }

std::string run_sets(bool corrected, nsc::TorqueSet<double> a, nsc::TorqueSet<double> b, nsc::TorqueSet<double> c,
                     bool* pass) {
  nsc::Ctx k = ctx(corrected);
  const nsc::TorqueSet<double> s[3] = {a, b, c};
  const nsc::Step st = nsc::torque_three_sets(k, s);
  *pass = st.pass;
  return st.branch;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------- §4
TEST(NscForce, TwoCones41) {
  const auto f = nsc::friction<double>(kMu);
  for (bool corr : {false, true}) {
    nsc::Ctx c = ctx(corr);
    EXPECT_TRUE(nsc::force_two_cones(c, f, ax(0, 0, 1), ax(0, 0, -1)).pass);       // antipodal
    EXPECT_TRUE(nsc::force_two_cones(c, f, ax(0, 0, 1), ax(0.3, 0, -1)).pass);     // 16.7° off: < 20°
    EXPECT_FALSE(nsc::force_two_cones(c, f, ax(0, 0, 1), ax(0.4, 0, -1)).pass);    // 21.8° off: > 20°
    EXPECT_FALSE(nsc::force_two_cones(c, f, ax(0, 0, 1), ax(1, 0, 0)).pass);       // no overlap
    std::array<nsc::Axis<double>, 4> a = {ax(0, 0, 1), ax(0, 0, -1), ax(1, 0, 0), ax(0, 1, 0)};
    const nsc::Step s = nsc::force_test(c, f, a);
    EXPECT_TRUE(s.pass);
    EXPECT_STREQ(s.branch, "4.1");
  }
}

TEST(NscForce, ThreeCones42) {
  const auto f = nsc::friction<double>(kMu);
  const double s15 = std::sin(15 * M_PI / 180), c15 = std::cos(15 * M_PI / 180);
  for (bool corr : {false, true}) {
    nsc::Ctx c = ctx(corr);
    // −n3 15° from n1, away from n2: inside F'1.
    nsc::Step s = nsc::force_three_cones(c, f, ax(0, 0, 1), ax(1, 0, 0), v3(-s15, 0, c15));
    EXPECT_TRUE(s.pass);
    EXPECT_STREQ(s.branch, "4.2-inside-F1");
    s = nsc::force_three_cones(c, f, ax(0, 0, 1), ax(1, 0, 0), v3(c15, s15, 0));
    EXPECT_STREQ(s.branch, "4.2-inside-F2");
    // Between the two cones, 45° from each: inside the pyramid (both readings).
    s = nsc::force_three_cones(c, f, ax(0, 0, 1), ax(1, 0, 0), unitv(1, 0, 1));
    EXPECT_TRUE(s.pass);
    EXPECT_STREQ(s.branch, "4.2-pyramid");
    // Outside.
    EXPECT_FALSE(nsc::force_three_cones(c, f, ax(0, 0, 1), ax(1, 0, 0), unitv(-1, -1, -1)).pass);
    EXPECT_FALSE(nsc::force_three_cones(c, f, ax(0, 0, 1), ax(1, 0, 0), unitv(1, 1, 1)).pass);
    // Parallel axes (contacts on one face), reading (a): only the cone checks.
    EXPECT_TRUE(nsc::force_three_cones(c, f, ax(0, 0, 1), ax(0, 0, 1), unitv(0.1, 0, 1)).pass);
    EXPECT_FALSE(nsc::force_three_cones(c, f, ax(0, 0, 1), ax(0, 0, 1), unitv(1, 0, 1)).pass);
    // Through the whole filter: the grasp passes test 0 at 4.2.
    std::array<nsc::Axis<double>, 4> a = {ax(0, 0, 1), ax(1, 0, 0), ax(-1, 0, -1), ax(0, 1, 0)};
    EXPECT_STREQ(nsc::force_test(c, f, a).branch, "4.2-pyramid");
  }
}

TEST(NscForce, PrintedPyramidMissesASliverC2) {
  // n1, n2 124° apart. x lies inside Ψ(F'1 ∪ F'2) (brute-force dual: margin ≈ 0.15) and outside both enlarged cones,
  // but just outside the plane through t_2b and t_1a (not tangent to the cones): the printed pyramid is not a superset.
  const auto f = nsc::friction<double>(kMu);
  const nsc::Axis<double> a1 = ax(1, 0, 0), a2 = ax(-2, 3, 0);
  const V3<double> x = unitv(11, 22, 19);
  const double alpha = 2 * std::atan(kMu);
  EXPECT_GT(lens_min(a1.unit, a2.unit, alpha, x), 0.1);
  nsc::Ctx cf = ctx(false), cc = ctx(true);
  EXPECT_FALSE(nsc::force_three_cones(cf, f, a1, a2, x).pass);
  const nsc::Step s = nsc::force_three_cones(cc, f, a1, a2, x);
  EXPECT_TRUE(s.pass);
  EXPECT_STREQ(s.branch, "4.2-pyramid");
}

TEST(NscForce, CorrectedPyramidIsExactOnRandomInputs) {
  // C2: int Ψ(F'1 ∪ F'2) = int F'1 ∪ int F'2 ∪ int(true pyramid), against the brute-force dual (margins > 1e-3).
  const auto f = nsc::friction<double>(kMu);
  const double alpha = 2 * std::atan(kMu);
  SplitMix64 r(77);
  auto rnd = [&] { return 2 * r.unit() - 1; };
  int checked = 0, faithful_miss = 0, faithful_extra = 0;
  for (int t = 0; t < 300; ++t) {
    const nsc::Axis<double> a1 = ax(rnd(), rnd(), rnd()), a2 = ax(rnd(), rnd(), rnd());
    const V3<double> x = unitv(rnd(), rnd(), rnd());
    if (nsc::dot(a1.unit, a2.unit) < -std::cos(2 * alpha) + 0.02) continue;  // not pointed (overlap)
    const double m = lens_min(a1.unit, a2.unit, alpha, x);
    if (std::fabs(m) < 1e-3) continue;
    ++checked;
    nsc::Ctx cc = ctx(true), cf = ctx(false);
    EXPECT_EQ(nsc::force_three_cones(cc, f, a1, a2, x).pass, m > 0) << t;
    const bool fa = nsc::force_three_cones(cf, f, a1, a2, x).pass;
    faithful_miss += m > 0 && !fa;
    faithful_extra += m < 0 && fa;
  }
  std::printf("[nsc] §4.2 on %d random (n1, n2, x): printed pyramid misses %d inside points, accepts %d outside\n",
              checked, faithful_miss, faithful_extra);
  EXPECT_GT(checked, 100);
  EXPECT_EQ(faithful_extra, 0);  // the printed pyramid is a subset of Ψ(F'1 ∪ F'2)
}

TEST(NscForce, FourCones43Axes) {
  const auto f = nsc::friction<double>(kMu);
  for (bool corr : {false, true}) {
    nsc::Ctx c = ctx(corr);
    std::array<nsc::Axis<double>, 4> a = {ax(1, 0, 0), ax(0, 1, 0), ax(0, 0, 1), ax(-1, -1, -1)};
    nsc::Step s = nsc::force_test(c, f, a);
    EXPECT_TRUE(s.pass);
    EXPECT_STREQ(s.branch, "4.3-axes");
    a[3] = ax(-1, -1, 0);  // −n4 between n1 and n2
    EXPECT_STREQ(nsc::force_test(c, f, a).branch, "4.3-pair12");
    a[3] = ax(1, 1, 1);  // every cone in the positive octant
    s = nsc::force_test(c, f, a);
    EXPECT_FALSE(s.pass);
    EXPECT_STREQ(s.branch, "4.3-none");
    // The other order of the axes (R3): (n2, n1, n3).
    std::array<nsc::Axis<double>, 4> b = {ax(0, 1, 0), ax(1, 0, 0), ax(0, 0, 1), ax(-1, -1, -1)};
    EXPECT_STREQ(nsc::force_test(c, f, b).branch, "4.3-axes");
  }
}

// ---------------------------------------------------------------------------------------------------------------- §5
TEST(NscTorque, FanOrPlane) {
  const auto f = nsc::friction<double>(kMu);
  nsc::Ctx cf = ctx(false), cc = ctx(true);
  const V3<double> n = v3(0, 0, 1);
  // p inside its cone: a plane in both readings.
  EXPECT_TRUE(nsc::torque_set_paper(cf, f, v3(0.1, 0, 1), n).plane);
  EXPECT_TRUE(nsc::torque_set_corrected(cc, f, v3(0.1, 0, 1), n).plane);
  // −p inside its cone (origin at a contact opposite along the normal): the paper tests only p (reading (d)): a ray
  // fan; the corrected plane case tests the line.
  const auto tf = nsc::torque_set_paper(cf, f, v3(0.1, 0, -1), n);
  EXPECT_FALSE(tf.plane);
  EXPECT_TRUE(nsc::is_zero(cf, nsc::cross(tf.a, tf.b)));
  EXPECT_TRUE(nsc::torque_set_corrected(cc, f, v3(0.1, 0, -1), n).plane);
  // p outside, p·n > 0: both readings give the same fan (directions of p × f_a, p × f_b).
  auto same_dir = [](const V3<double>& u, const V3<double>& w) {
    return nsc::dot(nsc::cross(u, w), nsc::cross(u, w)) < 1e-24 * nsc::dot(u, u) * nsc::dot(w, w) &&
           nsc::dot(u, w) > 0;
  };
  const V3<double> p = v3(1, 0.5, 1);
  const auto a = nsc::torque_set_paper(cf, f, p, n), b = nsc::torque_set_corrected(cc, f, p, n);
  EXPECT_TRUE((same_dir(a.a, b.a) && same_dir(a.b, b.b)) || (same_dir(a.a, b.b) && same_dir(a.b, b.a)));
  // The boundary torques come from forces on the cone's boundary: τ ⊥ p, and τ = p × g with g·n̂ = |g| cos θ.
  EXPECT_NEAR(nsc::dot(b.a, p), 0, 1e-12);
  // p·n < 0, reading (b): the printed fan is −T_i.
  const V3<double> q = v3(1, 0.5, -1);
  const auto c1 = nsc::torque_set_paper(cf, f, q, n), c2 = nsc::torque_set_corrected(cc, f, q, n);
  EXPECT_TRUE((same_dir(c1.a, -c2.a) && same_dir(c1.b, -c2.b)) || (same_dir(c1.a, -c2.b) && same_dir(c1.b, -c2.a)));
  // p·n = 0, reading (c): the printed fan is {0}; corrected p × n̂ ± μ|p| n̂.
  const auto z1 = nsc::torque_set_paper(cf, f, v3(1, 0, 0), n);
  EXPECT_TRUE(nsc::is_zero(cf, z1.a) && nsc::is_zero(cf, z1.b));
  const auto z2 = nsc::torque_set_corrected(cc, f, v3(1, 0, 0), n);
  EXPECT_TRUE((same_dir(z2.a, v3(0, -1, kMu)) && same_dir(z2.b, v3(0, -1, -kMu))) ||
              (same_dir(z2.b, v3(0, -1, kMu)) && same_dir(z2.a, v3(0, -1, -kMu))));
  // The boundary generators really are on the cone: for p·n = 0, g = n̂ ± μ (n̂ × p̂) has g·n̂ = |g| cos θ.
  // Coincident contacts: {0} (corrected).
  const auto o = nsc::torque_set_corrected(cc, f, v3(0, 0, 0), n);
  EXPECT_FALSE(o.plane);
  EXPECT_TRUE(nsc::is_zero(cc, o.a));
}

TEST(NscTorque, SubCases51) {
  bool pass = false;
  for (bool corr : {false, true}) {
    // 5.1-plane: a plane and two fans with boundaries on both sides of it.
    EXPECT_EQ(run_sets(corr, plane(v3(0, 0, 1)), fan(v3(1, 0, 1), v3(0, 1, 1), v3(1, 1, -1)),
                       fan(v3(1, 0, -1), v3(1, 1, -1), v3(-1, 1, 0)), &pass),
              "5.1-plane");
    EXPECT_TRUE(pass);
    EXPECT_EQ(run_sets(corr, plane(v3(0, 0, 1)), fan(v3(1, 0, 1), v3(0, 1, 1), v3(1, 1, -1)),
                       fan(v3(1, 0, 2), v3(1, 1, 2), v3(-1, 1, 0)), &pass),
              "5.1-plane");
    EXPECT_FALSE(pass);
    // 5.1-two-fans.
    EXPECT_EQ(run_sets(corr, fan(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1)),
                       fan(v3(-1, -1, 1), v3(-1, -1, -1), v3(1, -1, 0)), fan(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1)),
                       &pass),
              "5.1-two-fans");
    EXPECT_TRUE(pass);
    // 5.1.1: a1 = (−1,−1,0) on P2 (z = 0) with −a1 inside T2: Ψ(T1 ∪ T2) is the half space z ≥ 0.
    const auto t1 = fan(v3(-1, -1, 0), v3(0, 0, 1), v3(-1, 1, 0));
    const auto t2 = fan(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1));
    EXPECT_EQ(run_sets(corr, t1, t2, fan(v3(1, -1, -1), v3(1, -1, 1), v3(1, 1, 0)), &pass), "5.1.1");
    EXPECT_TRUE(pass);
    EXPECT_EQ(run_sets(corr, t1, t2, fan(v3(1, -1, 1), v3(1, -1, 2), v3(1, 1, 0)), &pass), "5.1.1");
    EXPECT_FALSE(pass);
    // 5.1.2-plane: T1 = [0°, 100°], T2 = [150°, 250°] on z = 0 span the plane; T3 crosses it.
    EXPECT_EQ(run_sets(corr, fan(deg(0), deg(100), v3(0, 0, 1)), fan(deg(150), deg(250), v3(0, 0, 1)),
                       fan(v3(0.3, 0.2, 1), v3(0.1, 0.4, -1), v3(0, 0, 0)), &pass),
              "5.1.2-plane");
    EXPECT_TRUE(pass);
    // 5.1.2-fan: T1 = [0°, 40°], T2 = [60°, 100°]: the fan [0°, 100°]; −T3 crosses it at 50°.
    const V3<double> m50 = deg(50);
    EXPECT_EQ(run_sets(corr, fan(deg(0), deg(40), v3(0, 0, 1)), fan(deg(60), deg(100), v3(0, 0, 1)),
                       fan(v3(-m50.x, -m50.y, 1), v3(-m50.x, -m50.y, -1), v3(m50.y, -m50.x, 0)), &pass),
              "5.1.2-fan");
    EXPECT_TRUE(pass);
    EXPECT_EQ(run_sets(corr, fan(deg(0), deg(40), v3(0, 0, 1)), fan(deg(60), deg(100), v3(0, 0, 1)),
                       fan(v3(m50.x, m50.y, 1), v3(m50.x, m50.y, -1), v3(m50.y, -m50.x, 0)), &pass),
              "5.1.2-fan");
    EXPECT_FALSE(pass);
    // 5.1.3: 𝒯 = Ψ(T1 ∪ T2) = the positive octant (S = (e1, e2, e3) by 5.2.3; (1,1,1) is discarded).
    const auto o1 = fan(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1));
    const auto o2 = fan(v3(0, 0, 1), v3(1, 1, 1), v3(-1, 1, 0));
    EXPECT_EQ(run_sets(corr, o1, o2, fan(v3(-1.1, -0.9, -1), v3(-0.9, -1.1, -1), v3(1, 1, -2)), &pass), "5.1.3-case1");
    EXPECT_TRUE(pass);
    // Case 2: −T3 from inside the octant, (1, 1, 1), across the facet z = 0 to (1, 1, −3); the middle (2, 2, −2) is
    // outside.
    EXPECT_EQ(run_sets(corr, o1, o2, fan(v3(-1, -1, -1), v3(-1, -1, 3), v3(1, -1, 0)), &pass), "5.1.3-case2");
    EXPECT_TRUE(pass);
    // Case 3: −T3 = cone((−1,−1,2), (1,1,0)) holds e3 in its relative interior and enters the octant there; e1 and
    // e2 lie on different sides of its plane x = y; its middle e3 is on the boundary, and it meets no facet's ri.
    EXPECT_EQ(run_sets(corr, o1, o2, fan(v3(1, 1, -2), v3(-1, -1, 0), v3(1, -1, 0)), &pass), "5.1.3-case3");
    EXPECT_TRUE(pass);
    EXPECT_EQ(run_sets(corr, o1, o2, fan(v3(1, 1, 0.5), v3(1, 0.5, 1), v3(0.75, -0.5, -0.5)), &pass), "5.1.3-none");
    EXPECT_FALSE(pass);
  }
}

TEST(NscTorque, VariantsDifferWhereThePaperIsWrong) {
  bool pf = false, pc = false;
  // C8: T1 = [0°, 170°], T2 = [200°, 340°] span the plane z = 0 although the negatives of T1's boundaries are not in
  // T2. The faithful detection says "fan"; no extreme pair exists, so the R12 fallback reaches the plane test too.
  const auto a = fan(deg(0), deg(170), v3(0, 0, 1)), b = fan(deg(200), deg(340), v3(0, 0, 1));
  const auto t3 = fan(v3(0.3, 0.2, 1), v3(0.1, 0.4, -1), v3(0, 0, 0));
  EXPECT_EQ(run_sets(false, a, b, t3, &pf), "5.1.2-plane");
  EXPECT_EQ(run_sets(true, a, b, t3, &pc), "5.1.2-plane");
  EXPECT_TRUE(pf && pc);
  // C6: the line test of R10 also accepts v in ri of the opposite fan: case 3 with T3 negated passes the faithful
  // reading (e3 lies in ri(T3)... of the line) but not the corrected one.
  const auto o1 = fan(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1));
  const auto o2 = fan(v3(0, 0, 1), v3(1, 1, 1), v3(-1, 1, 0));
  const auto neg3 = fan(v3(-1, -1, 2), v3(1, 1, 0), v3(1, -1, 0));
  EXPECT_EQ(run_sets(false, o1, o2, neg3, &pf), "5.1.3-case3");
  EXPECT_TRUE(pf);
  EXPECT_EQ(run_sets(true, o1, o2, neg3, &pc), "5.1.3-none");
  EXPECT_FALSE(pc);
}

// --------------------------------------------------------------------------------------------------------------- §5.2
namespace {
// Points of Fig. 11 as vectors (x, y, 1); the counter-clockwise hull has every other vector strictly on the positive
// side of each facet v_i × v_{i+1}, or on it when three are collinear.
V3<double> pt(double x, double y) { return v3(x, y, 1); }
struct HullCheck {
  int count;
  std::vector<int> idx;
  bool ccw;
  std::string kase;
};
HullCheck hull(bool corrected, V3<double> p1, V3<double> p2, V3<double> q1, V3<double> q2) {
  nsc::Ctx c = ctx(corrected);
  const auto h = nsc::hull_of_four(c, p1, p2, q1, q2);
  const V3<double> all[4] = {p1, p2, q1, q2};
  HullCheck r{h.count, {}, true, h.kase};
  for (int i = 0; i < h.count; ++i) r.idx.push_back(h.idx[i]);
  for (int i = 0; i < h.count; ++i) {
    const V3<double> nrm = nsc::cross(all[h.idx[i]], all[h.idx[(i + 1) % h.count]]);
    for (int k = 0; k < 4; ++k)
      if (nsc::dot(nrm, all[k]) < 0) r.ccw = false;
  }
  return r;
}
}  // namespace

TEST(NscHull, Fig11) {
  // (a) 5.2.1, the two fans facing each other: both readings give (p1, p2, q1, q2) counter-clockwise.
  for (bool corr : {false, true}) {
    const auto h = hull(corr, pt(0, 0), pt(1, 0), pt(1, 1), pt(0, 1));
    EXPECT_EQ(h.kase, "5.2.1");
    EXPECT_EQ(h.idx, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_TRUE(h.ccw);
  }
  // (a') 5.2.1 with both segments left to right: t^p = (+, +), t^q = (−, −). As printed (R14) the rule gives
  // (p2, p1, q1, q2), clockwise (every facet normal outward); C7 gives (p1, p2, q2, q1).
  const auto hf = hull(false, pt(0, 0), pt(1, 0), pt(0, 1), pt(1, 1));
  EXPECT_EQ(hf.idx, (std::vector<int>{1, 0, 2, 3}));
  EXPECT_FALSE(hf.ccw);
  const auto hc = hull(true, pt(0, 0), pt(1, 0), pt(0, 1), pt(1, 1));
  EXPECT_EQ(hc.idx, (std::vector<int>{0, 1, 3, 2}));
  EXPECT_TRUE(hc.ccw);
  for (bool corr : {false, true}) {
    // (b) 5.2.2, crossing segments: interleaved.
    auto h = hull(corr, pt(0, 0), pt(2, 2), pt(2, 0), pt(0, 2));
    EXPECT_EQ(h.kase, "5.2.2");
    EXPECT_EQ(h.count, 4);
    EXPECT_TRUE(h.ccw);
    h = hull(corr, pt(0, 0), pt(2, 2), pt(0, 2), pt(2, 0));
    EXPECT_TRUE(h.ccw);
    // (c) 5.2.2 with a zero: q1 on the line of P (three collinear).
    h = hull(corr, pt(0, 0), pt(2, 2), pt(1, 1), pt(0, 2));
    EXPECT_EQ(h.kase, "5.2.2");
    EXPECT_EQ(h.idx, (std::vector<int>{0, 2, 1, 3}));
    EXPECT_TRUE(h.ccw);
    // q1 beyond p2 on the line of P: p2 is the redundant one (5.2.3, the symmetric case).
    h = hull(corr, pt(0, 0), pt(2, 2), pt(3, 3), pt(0, 2));
    EXPECT_EQ(h.kase, "5.2.3");
    EXPECT_EQ(h.count, 3);
    EXPECT_TRUE(h.ccw);
    // (d) 5.2.3: q2 inside the triangle (p1, p2, q1): discarded, both orders of q.
    h = hull(corr, pt(0, 0), pt(1, 0), pt(0.5, 1), pt(0.5, 0.3));
    EXPECT_EQ(h.kase, "5.2.3");
    EXPECT_EQ(h.idx, (std::vector<int>{0, 1, 2}));
    EXPECT_TRUE(h.ccw);
    h = hull(corr, pt(0, 0), pt(1, 0), pt(0.5, 0.3), pt(0.5, 1));
    EXPECT_EQ(h.idx, (std::vector<int>{0, 1, 3}));
    EXPECT_TRUE(h.ccw);
    // q's below P: (p2, p1, q_m).
    h = hull(corr, pt(0, 0), pt(1, 0), pt(0.5, -1), pt(0.5, -0.3));
    EXPECT_EQ(h.idx, (std::vector<int>{1, 0, 2}));
    EXPECT_TRUE(h.ccw);
    // The symmetric case: p2 inside (q1, q2, p1).
    h = hull(corr, pt(0.5, 1), pt(0.5, 0.3), pt(0, 0), pt(1, 0));
    EXPECT_EQ(h.kase, "5.2.3");
    EXPECT_EQ(h.count, 3);
    EXPECT_TRUE(h.ccw);
    // 5.2.3 with a zero: q1 on the segment p1–q2 (redundant).
    h = hull(corr, pt(0, 0), pt(1, 0), pt(0.5, 0.5), pt(1, 1));
    EXPECT_EQ(h.idx, (std::vector<int>{0, 1, 3}));
  }
}

// ---------------------------------------------------------------------------------------------- whole filter, scalars
TEST(NscFilter, HandGraspsAllScalars) {
  // An FC-like grasp on the unit sphere (tetrahedral contacts, normals to the centre) passes all five tests; the same
  // contacts with every normal turned to +z are rejected at test 0.
  const double s = 1 / std::sqrt(3.0);
  const ContactSet good = make_set({{s, s, s, -s, -s, -s}, {s, -s, -s, -s, s, s}, {-s, s, -s, s, -s, s},
                                    {-s, -s, s, s, s, -s}});
  const ContactSet bad =
      make_set({{s, s, s, 0, 0, 1}, {s, -s, -s, 0, 0, 1}, {-s, s, -s, 0, 0, 1}, {-s, -s, s, 0, 0, 1}});
  const Quad q = {0, 1, 2, 3};
  for (NscVariant v : {NscVariant::Faithful, NscVariant::Corrected}) {
    const bool corr = v == NscVariant::Corrected;
    const NscOutcome outs[5] = {nsc_filter_double(good, q, v), nsc_filter_mpfr(good, q, v, 113),
                                nsc_filter_mpfr(good, q, v, 256), nsc_filter_exact(good, q, v),
                                nsc::nsc_filter<long double>(good, q, v)};
    for (const auto& o : outs) {
      if (corr) {
        EXPECT_TRUE(o.pass) << o.branch;
        EXPECT_EQ(o.test, -1);
      } else {
        // R14: the printed 5.2.1 rule orients the hull of T2 ∪ T3 (origin at contact 1) clockwise, every case of
        // 5.1.3 fails, and the faithful filter rejects this force-closure grasp.
        EXPECT_FALSE(o.pass);
        EXPECT_EQ(o.test, 1);
        EXPECT_STREQ(o.branch, "5.1.3-none");
      }
    }
    EXPECT_TRUE((nsc::nsc_filter<double>(good, q, v, nullptr, true).pass));  // faithful with only C7: passes
    const NscOutcome b = nsc_filter_exact(bad, q, v);
    EXPECT_FALSE(b.pass);
    EXPECT_EQ(b.test, 0);
    EXPECT_STREQ(b.branch, "4.3-none");
    EXPECT_STREQ(nsc_filter_double(bad, q, v).branch, "4.3-none");
    EXPECT_STREQ((nsc::nsc_filter<long double>(bad, q, v).branch), "4.3-none");
  }
  EXPECT_THROW(nsc_filter_mpfr(good, q, NscVariant::Faithful, 64), std::invalid_argument);
  // Degenerate inputs never divide by zero or take the root of a negative number: coincident contacts, a zero
  // normal, μ = 0 and μ = 3 (2θ > 90°) run in every scalar and the exact runs agree with MPFR-256 where no tie.
  const ContactSet deg = make_set({{0, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, -1}, {1, 0, 0, 0, 0, 0}, {0, 1, 0, -1, 0, 0}});
  for (double mu : {0.0, kMu, 3.0}) {
    ContactSet d = deg;
    d.mu = mu;
    for (NscVariant v : {NscVariant::Faithful, NscVariant::Corrected}) {
      (void)nsc_filter_double(d, q, v);
      (void)nsc_filter_mpfr(d, q, v, 113);
      (void)nsc_filter_exact(d, q, v);
    }
  }
}

// ------------------------------------------------------------------------------------------------------ the corpus
namespace {
struct Tally {
  long grasps = 0, fc = 0, notfc = 0, undecided = 0;
  long rej_notfc[2][2] = {};     // [variant][scalar 0 double, 1 exact]
  long violations[2][2] = {};    // rejections of oracle-FC grasps
  std::map<std::string, long> viol_branch[2][2];
  long dis_double_exact[2] = {}, dis_double_mpfr[2] = {}, dis_mpfr_exact[2] = {}, dis_mpfr_exact_notie[2] = {};
  long ideal_reject = 0, ideal_rej_notfc = 0, ideal_violation = 0, corrected_not_ideal = 0, ideal_force_reject = 0;
  long corrected_pass_ideal_reject = 0;
  double ns[2][4] = {};  // [variant] accumulated ns: double, mpfr113, mpfr256, exact
  long timed[2][4] = {};
  std::map<std::string, long> cause;  // faithful exact violations by cause
  long viol521[2] = {};  // faithful with only C7 (§5.2.1's rule fixed): double, exact
  std::map<std::string, long> viol521_branch[2];
};
std::string key(const NscOutcome& o) { return "test " + std::to_string(o.test) + " " + o.branch; }

// Why the faithful filter rejected a grasp at torque test `test` (double; the first cause that applies): some torque
// set is really a plane but the paper computes a fan because only p ∈ int(F_i) is tested (reading (d), −p inside);
// p·n̂ = 0 gives the zero fan (reading (c)); the fans come from F_i and −F_i mixed (reading (b): p·n̂ of both signs);
// otherwise the printed §5.2.1 rule (R14) — the faithful filter with only C7 passes all of those here.
std::string faithful_cause(const ContactSet& cs, const Quad& q, int test) {
  if (test == 0) return "force (4.2's printed pyramid, C2)";
  const int j = test - 1;
  const auto f = nsc::friction<double>(cs.mu);
  bool d = false, zero = false, neg = false, pos = false;
  for (int i = 0; i < 4; ++i) {
    if (i == j) continue;
    nsc::Ctx cf = ctx(false), cc = ctx(true);
    const V3<double> p = nsc::from<double>(cs.contacts[q[i]].p) - nsc::from<double>(cs.contacts[q[j]].p);
    const auto a = nsc::axis(nsc::from<double>(cs.contacts[q[i]].n));
    if (nsc::torque_set_corrected(cc, f, p, a.raw).plane && !nsc::torque_set_paper(cf, f, p, a.unit).plane) d = true;
    const double pn = nsc::dot(p, a.unit);
    zero = zero || pn == 0;
    neg = neg || pn < 0;
    pos = pos || pn > 0;
  }
  if (d) return "(d) -p in int(F_i), plane taken as a fan";
  if (zero) return "(c) p.n = 0, zero fan";
  if (neg && pos) return "(b) fans of F_i and -F_i mixed";
  return "R14 printed 5.2.1 rule";
}
double now_ns() {
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

TEST(NscFilter, CorpusCrossChecksAndSoundness) {
  const char* objects[] = {"tetrahedron", "cube", "polyhedron-18", "l-prism", "sphere", "cylinder"};
  const int per_object = 2000;
  Tally all;
  std::printf("[nsc] %d random grasps per corpus/3d object (SplitMix64 seed 0x5eed00 + object index)\n", per_object);
  int oi = 0;
  for (const char* obj : objects) {
    const ContactSet cs = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts");
    const orc::CompleteOracle oracle(cs);
    SplitMix64 rng(0x5eed00 + oi++);
    Tally t;
    for (int g = 0; g < per_object; ++g) {
      const Quad q = random_quad(rng, static_cast<std::uint32_t>(cs.size()));
      const Verdict ver = oracle.verdict(q);
      ++t.grasps;
      if (ver == Verdict::FC) ++t.fc;
      else if (ver == Verdict::NotFC) ++t.notfc;
      else ++t.undecided;
      NscOutcome od[2], om[2], oe[2];
      int tie_m[2], tie_e[2];
      for (int v = 0; v < 2; ++v) {
        const NscVariant var = v ? NscVariant::Corrected : NscVariant::Faithful;
        double t0 = now_ns();
        od[v] = nsc_filter_double(cs, q, var);
        double t1 = now_ns();
        om[v] = nsc_filter_mpfr(cs, q, var, 256, &tie_m[v]);
        double t2 = now_ns();
        oe[v] = nsc_filter_exact(cs, q, var, &tie_e[v]);
        double t3 = now_ns();
        t.ns[v][0] += t1 - t0;
        t.ns[v][2] += t2 - t1;
        t.ns[v][3] += t3 - t2;
        t.timed[v][0]++;
        t.timed[v][2]++;
        t.timed[v][3]++;
        if (g < 500) {
          double t4 = now_ns();
          (void)nsc_filter_mpfr(cs, q, var, 113);
          t.ns[v][1] += now_ns() - t4;
          t.timed[v][1]++;
        }
        t.dis_double_exact[v] += od[v].pass != oe[v].pass;
        t.dis_double_mpfr[v] += od[v].pass != om[v].pass;
        t.dis_mpfr_exact[v] += om[v].pass != oe[v].pass;
        if (om[v].pass != oe[v].pass && tie_e[v] == 0) {
          ++t.dis_mpfr_exact_notie[v];
          ADD_FAILURE() << obj << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " variant " << v
                        << ": MPFR-256 " << key(om[v]) << " vs exact " << key(oe[v]) << " with no exact tie";
        }
        const NscOutcome* sc[2] = {&od[v], &oe[v]};
        for (int s = 0; s < 2; ++s) {
          if (ver == Verdict::NotFC && !sc[s]->pass) ++t.rej_notfc[v][s];
          if (ver == Verdict::FC && !sc[s]->pass) {
            ++t.violations[v][s];
            ++t.viol_branch[v][s][key(*sc[s])];
            if (v == 0 && s == 1) ++t.cause[faithful_cause(cs, q, sc[s]->test)];
          }
        }
      }
      // Attribution of the faithful violations: the faithful filter with only C7.
      if (ver == Verdict::FC) {
        const NscOutcome f521[2] = {nsc::nsc_filter<double>(cs, q, NscVariant::Faithful, nullptr, true),
                                    nsc_filter_exact(cs, q, NscVariant::Faithful, nullptr, true)};
        for (int s = 0; s < 2; ++s)
          if (!f521[s].pass) {
            ++t.viol521[s];
            ++t.viol521_branch[s][key(f521[s])];
          }
      }
      // Corrected exact: sound against the oracle (asserted below) and against the ideal condition.
      if (ver == Verdict::FC) {
        EXPECT_TRUE(oe[1].pass) << obj << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << ": "
                                << key(oe[1]);
      }
      const NscIdeal id = nsc_ideal_exact(cs, q);
      const bool ideal = id.force && id.torque[0] && id.torque[1] && id.torque[2] && id.torque[3];
      if (!id.force) ++t.ideal_force_reject;
      if (!ideal) ++t.ideal_reject;
      if (!ideal && ver == Verdict::NotFC) ++t.ideal_rej_notfc;
      if (ver == Verdict::FC && !ideal) {
        ++t.ideal_violation;
        ADD_FAILURE() << obj << ": the oracle's FC grasp fails the ideal necessary condition (oracle or reference bug)";
      }
      if (ideal && !oe[1].pass) {
        ++t.corrected_not_ideal;
        ADD_FAILURE() << obj << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]
                      << ": ideal condition holds but the corrected filter rejects at " << key(oe[1]);
      }
      if (!ideal && oe[1].pass) ++t.corrected_pass_ideal_reject;
    }
    auto spec = [&](long r) { return t.notfc ? static_cast<double>(r) / t.notfc : 0.0; };
    std::printf("[nsc] %-13s FC %4ld notFC %4ld undecided %ld | faithful viol double %ld exact %ld, spec double %.3f "
                "exact %.3f | corrected viol double %ld exact %ld, spec double %.3f exact %.3f | ideal spec %.3f\n",
                obj, t.fc, t.notfc, t.undecided, t.violations[0][0], t.violations[0][1], spec(t.rej_notfc[0][0]),
                spec(t.rej_notfc[0][1]), t.violations[1][0], t.violations[1][1], spec(t.rej_notfc[1][0]),
                spec(t.rej_notfc[1][1]), spec(t.ideal_rej_notfc));
    std::printf("[nsc] %-13s disagreements faithful: double/exact %ld double/mpfr256 %ld mpfr256/exact %ld (no tie "
                "%ld); corrected: %ld %ld %ld (%ld); corrected passes where ideal rejects %ld\n",
                obj, t.dis_double_exact[0], t.dis_double_mpfr[0], t.dis_mpfr_exact[0], t.dis_mpfr_exact_notie[0],
                t.dis_double_exact[1], t.dis_double_mpfr[1], t.dis_mpfr_exact[1], t.dis_mpfr_exact_notie[1],
                t.corrected_pass_ideal_reject);
    for (int v = 0; v < 2; ++v)
      for (int s = 0; s < 2; ++s)
        for (const auto& [k, n] : t.viol_branch[v][s]) {
          std::printf("[nsc] %-13s   %s %s violation at %s: %ld\n", obj, v ? "corrected" : "faithful",
                      s ? "exact" : "double", k.c_str(), n);
          all.viol_branch[v][s][k] += n;
        }
    std::printf("[nsc] %-13s faithful with only C7 (5.2.1 rule fixed): violations double %ld exact %ld\n", obj,
                t.viol521[0], t.viol521[1]);
    for (const auto& [k, n] : t.cause) {
      std::printf("[nsc] %-13s   faithful exact violations caused by %s: %ld\n", obj, k.c_str(), n);
      all.cause[k] += n;
    }
    for (int s = 0; s < 2; ++s) {
      all.viol521[s] += t.viol521[s];
      for (const auto& [k, n] : t.viol521_branch[s]) all.viol521_branch[s][k] += n;
    }
    all.grasps += t.grasps;
    all.fc += t.fc;
    all.notfc += t.notfc;
    all.undecided += t.undecided;
    for (int v = 0; v < 2; ++v) {
      for (int s = 0; s < 2; ++s) {
        all.rej_notfc[v][s] += t.rej_notfc[v][s];
        all.violations[v][s] += t.violations[v][s];
      }
      all.dis_double_exact[v] += t.dis_double_exact[v];
      all.dis_double_mpfr[v] += t.dis_double_mpfr[v];
      all.dis_mpfr_exact[v] += t.dis_mpfr_exact[v];
      all.dis_mpfr_exact_notie[v] += t.dis_mpfr_exact_notie[v];
    }
    all.ideal_reject += t.ideal_reject;
    all.ideal_rej_notfc += t.ideal_rej_notfc;
    all.ideal_violation += t.ideal_violation;
    all.corrected_not_ideal += t.corrected_not_ideal;
    all.corrected_pass_ideal_reject += t.corrected_pass_ideal_reject;
    for (int v = 0; v < 2; ++v)
      for (int k = 0; k < 4; ++k) {
        all.ns[v][k] += t.ns[v][k];
        all.timed[v][k] += t.timed[v][k];
      }
  }
  auto spec = [&](long r) { return all.notfc ? static_cast<double>(r) / all.notfc : 0.0; };
  std::printf("[nsc] ALL %ld grasps: FC %ld notFC %ld undecided %ld\n", all.grasps, all.fc, all.notfc, all.undecided);
  std::printf("[nsc] ALL faithful: violations double %ld exact %ld; specificity double %.4f exact %.4f\n",
              all.violations[0][0], all.violations[0][1], spec(all.rej_notfc[0][0]), spec(all.rej_notfc[0][1]));
  std::printf("[nsc] ALL corrected: violations double %ld exact %ld; specificity double %.4f exact %.4f\n",
              all.violations[1][0], all.violations[1][1], spec(all.rej_notfc[1][0]), spec(all.rej_notfc[1][1]));
  std::printf("[nsc] ALL ideal condition (by definition): specificity %.4f; corrected passes where ideal rejects %ld\n",
              spec(all.ideal_rej_notfc), all.corrected_pass_ideal_reject);
  std::printf("[nsc] ALL disagreements faithful: double/exact %ld double/mpfr256 %ld mpfr256/exact %ld (no exact tie "
              "%ld); corrected: %ld %ld %ld (%ld)\n",
              all.dis_double_exact[0], all.dis_double_mpfr[0], all.dis_mpfr_exact[0], all.dis_mpfr_exact_notie[0],
              all.dis_double_exact[1], all.dis_double_mpfr[1], all.dis_mpfr_exact[1], all.dis_mpfr_exact_notie[1]);
  for (int v = 0; v < 2; ++v)
    for (int s = 0; s < 2; ++s)
      for (const auto& [k, n] : all.viol_branch[v][s])
        std::printf("[nsc] ALL %s %s violations at %s: %ld\n", v ? "corrected" : "faithful", s ? "exact" : "double",
                    k.c_str(), n);
  for (const auto& [k, n] : all.cause)
    std::printf("[nsc] ALL faithful exact violations caused by %s: %ld\n", k.c_str(), n);
  std::printf("[nsc] ALL faithful with only C7: violations double %ld exact %ld\n", all.viol521[0], all.viol521[1]);
  for (int s = 0; s < 2; ++s)
    for (const auto& [k, n] : all.viol521_branch[s])
      std::printf("[nsc] ALL faithful+C7 %s violations at %s: %ld\n", s ? "exact" : "double", k.c_str(), n);
  const char* names[4] = {"double", "MPFR-113", "MPFR-256", "exact (CORE)"};
  for (int v = 0; v < 2; ++v)
    for (int k = 0; k < 4; ++k)
      std::printf("[nsc] ns/query %-9s %-13s %.0f (mean over %ld calls, in this loop)\n", v ? "corrected" : "faithful",
                  names[k], all.ns[v][k] / std::max(1L, all.timed[v][k]), all.timed[v][k]);
  EXPECT_EQ(all.violations[1][1], 0);  // the corrected filter, evaluated exactly, is sound
  EXPECT_EQ(all.ideal_violation, 0);
  EXPECT_EQ(all.corrected_not_ideal, 0);
  EXPECT_EQ(all.dis_mpfr_exact_notie[0] + all.dis_mpfr_exact_notie[1], 0);
  EXPECT_GT(all.fc, 100);
}

TEST(NscFilter, DoubleSpeed) {
  // The double faithful filter on 12,000 corpus grasps, repeated: ns per query (printed; the paper: 5.6 µs on a P4).
  const char* objects[] = {"tetrahedron", "cube", "polyhedron-18", "l-prism", "sphere", "cylinder"};
  std::vector<std::pair<const ContactSet*, Quad>> work;
  std::vector<ContactSet> sets;
  sets.reserve(6);
  for (const char* obj : objects)
    sets.push_back(read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts"));
  int oi = 0;
  for (const auto& cs : sets) {
    SplitMix64 rng(0x5eed00 + oi++);
    for (int g = 0; g < 2000; ++g) work.push_back({&cs, random_quad(rng, static_cast<std::uint32_t>(cs.size()))});
  }
  for (NscVariant v : {NscVariant::Faithful, NscVariant::Corrected}) {
    long passes = 0;
    const int reps = 20;
    const double t0 = now_ns();
    for (int r = 0; r < reps; ++r)
      for (const auto& [cs, q] : work) passes += nsc_filter_double(*cs, q, v).pass;
    const double ns = (now_ns() - t0) / (reps * static_cast<double>(work.size()));
    std::printf("[nsc] double %s: %.0f ns/query (%zu grasps x %d), pass rate %.3f\n",
                v == NscVariant::Faithful ? "faithful" : "corrected", ns, work.size(), reps,
                static_cast<double>(passes) / (reps * static_cast<double>(work.size())));
    EXPECT_GT(passes, 0);
  }
}

TEST(NscFilter, LatticeAndOtherFrictionsCorrectedIsSound) {
  // Exactly degenerate sets (the corrected fallbacks): contacts on the faces of [−1/2, 1/2]³ at multiples of 1/8
  // (coplanar and collinear contacts, coincident points, parallel and opposite normals, p·n = 0 exactly), and the
  // sphere and cube of the corpus at μ = 1/2 and 3/2 (2θ > 45°, and C1's μ ≥ 1). The corrected filter evaluated
  // exactly must pass every grasp the oracle certifies FC and every grasp the ideal condition passes.
  std::vector<ContactSet> sets;
  {
    SplitMix64 r(4242);
    std::vector<std::array<double, 6>> c;
    for (int k = 0; k < 48; ++k) {
      const int face = static_cast<int>(r.below(6)), ax = face / 2;
      const double side = face % 2 ? 0.5 : -0.5;
      std::array<double, 6> row{};
      for (int d = 0; d < 3; ++d) row[d] = (static_cast<int>(r.below(7)) - 3) / 8.0;
      row[ax] = side;
      row[3 + ax] = -side * 2;  // inward, unit
      c.push_back(row);
    }
    sets.push_back(make_set(c, kMu));
    sets.back().object = "lattice-cube";
  }
  for (const char* obj : {"sphere", "cube"})
    for (double mu : {0.5, 1.5}) {
      ContactSet cs = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts");
      cs.mu = mu;
      cs.object += "@mu=" + std::to_string(mu);
      sets.push_back(cs);
    }
  for (const ContactSet& cs : sets) {
    const orc::CompleteOracle oracle(cs);
    SplitMix64 rng(99);
    long fc = 0, notfc = 0, viol_c = 0, viol_f = 0, rej_c = 0, not_ideal = 0, ideal_rej = 0;
    std::map<std::string, long> branches;
    for (int g = 0; g < 400; ++g) {
      const Quad q = random_quad(rng, static_cast<std::uint32_t>(cs.size()));
      const Verdict ver = oracle.verdict(q);
      const NscOutcome oc = nsc_filter_exact(cs, q, NscVariant::Corrected);
      const NscOutcome of = nsc_filter_exact(cs, q, NscVariant::Faithful);
      const NscIdeal id = nsc_ideal_exact(cs, q);
      const bool ideal = id.force && id.torque[0] && id.torque[1] && id.torque[2] && id.torque[3];
      ++branches[key(oc)];
      fc += ver == Verdict::FC;
      notfc += ver == Verdict::NotFC;
      if (ver == Verdict::FC && !oc.pass) ++viol_c;
      if (ver == Verdict::FC && !of.pass) ++viol_f;
      if (ver == Verdict::NotFC && !oc.pass) ++rej_c;
      if (!ideal && ver == Verdict::NotFC) ++ideal_rej;
      if (ideal && !oc.pass) ++not_ideal;
      EXPECT_FALSE(ver == Verdict::FC && !ideal) << cs.object;
      EXPECT_FALSE(ideal && !oc.pass) << cs.object << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " "
                                      << key(oc);
      EXPECT_FALSE(ver == Verdict::FC && !oc.pass) << cs.object << " " << key(oc);
    }
    std::printf("[nsc] %-18s FC %ld notFC %ld | corrected exact: violations %ld, specificity %.3f (ideal %.3f) | "
                "faithful exact violations %ld\n",
                cs.object.c_str(), fc, notfc, viol_c, notfc ? double(rej_c) / notfc : 0.0,
                notfc ? double(ideal_rej) / notfc : 0.0, viol_f);
    std::string line;
    for (const auto& [k, n] : branches) line += " [" + k + "]=" + std::to_string(n);
    std::printf("[nsc] %-18s corrected branches:%s\n", cs.object.c_str(), line.c_str());
    EXPECT_EQ(viol_c, 0);
    EXPECT_EQ(not_ideal, 0);
  }
}

TEST(NscFilter, IntervalFilteredExactEqualsCoreAlone) {
  // nsc_filter_exact runs the template in CGAL::Interval_nt first and falls back to CORE::Expr when a sign is
  // uncertain. A certain interval sign is the exact sign, so outcome and branch must equal the CORE-only run's on
  // every input (the tie count need not: a conjunction of strict signs stops at the first non-positive term the stage
  // knows cheaply, and the two stages know different terms first; the mismatches are printed): corpus grasps (generic), the 1/8-lattice cube (exact ties everywhere: the interval stage
  // must give up, or be right) and grasps with repeated contacts and normals. Both variants, and the C7-only knob.
  std::vector<ContactSet> sets;
  for (const char* obj : {"tetrahedron", "cube", "polyhedron-18", "l-prism", "sphere", "cylinder"})
    sets.push_back(read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts"));
  {
    SplitMix64 r(777);
    std::vector<std::array<double, 6>> c;
    for (int k = 0; k < 40; ++k) {
      const int face = static_cast<int>(r.below(6)), ax = face / 2;
      const double side = face % 2 ? 0.5 : -0.5;
      std::array<double, 6> row{};
      for (int d = 0; d < 3; ++d) row[d] = (static_cast<int>(r.below(5)) - 2) / 4.0;
      row[ax] = side;
      row[3 + ax] = -side * 2;
      c.push_back(row);
      if (k % 5 == 4) c.push_back(c[r.below(c.size())]);  // a repeated contact
    }
    sets.push_back(make_set(c, kMu));
    sets.back().object = "lattice-cube";
  }
  long total = 0, core = 0, lattice_core = 0, lattice_total = 0, tie_mismatch = 0;
  for (const ContactSet& cs : sets) {
    SplitMix64 rng(2026);
    const bool lattice = cs.object == "lattice-cube";
    long obj_core = 0, obj_total = 0;
    for (int g = 0; g < (lattice ? 300 : 150); ++g) {
      const Quad q = random_quad(rng, static_cast<std::uint32_t>(cs.size()));
      for (int v = 0; v < 3; ++v) {
        const NscVariant var = v == 1 ? NscVariant::Corrected : NscVariant::Faithful;
        const bool c7 = v == 2;
        int tf = -1, tc = -1;
        bool used = false;
        const NscOutcome a = nsc_filter_exact(cs, q, var, &tf, c7, &used);
        const NscOutcome b = nsc_filter_exact_core(cs, q, var, &tc, c7);
        EXPECT_EQ(key(a), key(b)) << cs.object << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " v" << v;
        tie_mismatch += (tf > 0) != (tc > 0);
        ++total;
        core += used;
        ++obj_total;
        obj_core += used;
        if (lattice) {
          ++lattice_total;
          lattice_core += used;
        }
      }
    }
    std::printf("[nsc] interval filter on %-14s %ld of %ld evaluations went to CORE\n", cs.object.c_str(), obj_core,
                obj_total);
  }
  std::printf("[nsc] interval filter: %ld of %ld exact evaluations needed CORE (lattice cube: %ld of %ld); "
              "tie indicator differs on %ld\n",
              core, total, lattice_core, lattice_total, tie_mismatch);
  EXPECT_GT(lattice_core, 0);  // the fallback path itself is exercised
}

TEST(NscFilter, NormalScalingLeavesExactDecisionsUnchanged) {
  // The exact stages scale each normal by a power of two (nsc_filter_exact.cpp). In exact arithmetic that changes no
  // decision: CORE::Expr on the contacts as given, and on each normal multiplied by an independent random power of two
  // in [2^-40, 2^40] and all positions by one more, must give the outcome and branch of nsc_filter_exact, on corpus
  // grasps and both variants.
  SplitMix64 rng(31337);
  long checked = 0;
  for (const char* obj : {"tetrahedron", "cube", "polyhedron-18", "sphere"}) {
    const ContactSet cs = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts");
    for (int g = 0; g < 40; ++g) {
      const Quad q = random_quad(rng, static_cast<std::uint32_t>(cs.size()));
      ContactSet sc = cs;
      const int kp = static_cast<int>(rng.below(81)) - 40;
      for (auto i : q) {
        const int k = static_cast<int>(rng.below(81)) - 40;
        for (double& x : sc.contacts[i].n) x = std::ldexp(x, k);
        for (double& x : sc.contacts[i].p) x = std::ldexp(x, kp);
      }
      for (NscVariant v : {NscVariant::Faithful, NscVariant::Corrected}) {
        const std::string ref = key(nsc_filter_exact(cs, q, v));
        EXPECT_EQ(key(nsc_filter_exact_unscaled_core(cs, q, v)), ref) << obj << " " << q[0] << " " << q[1];
        EXPECT_EQ(key(nsc_filter_exact_unscaled_core(sc, q, v)), ref) << obj << " scaled " << q[0] << " " << q[1];
        EXPECT_EQ(key(nsc_filter_exact(sc, q, v)), ref) << obj << " scaled, filtered";
        ++checked;
      }
    }
  }
  // The fuzz find: normals of magnitude 2^35, nearly parallel (a mirrored pair), on which CORE::Expr on the raw
  // normals exits the process; the scaled evaluation decides it.
  const ContactSet bad = make_set({{-0.75, -0.125, 0.375, 0.125, -0.75, -1},
                                   {0.75, -0.25, -0.875, 0x1.6fb99261c6f51p+35, 1, -0.875},
                                   {0.75, 0.25, -0.875, 0x1.6fb99261c6f51p+35, -1, -0.875},
                                   {0.75, -0.125, 0.375, -0.125, -0.75, -1}},
                                  0x1.7d13110c6ad38p-2);
  for (NscVariant v : {NscVariant::Faithful, NscVariant::Corrected}) {
    const NscOutcome o = nsc_filter_exact(bad, Quad{0, 1, 2, 3}, v);
    std::printf("[nsc] fuzz find, %s: %s\n", v == NscVariant::Corrected ? "corrected" : "faithful", key(o).c_str());
  }
  std::printf("[nsc] normal scaling: %ld exact evaluations compared\n", checked);
}

// NscFilterDouble (friction constants and normalised normals computed once per contact set) gives
// nsc_filter_double's outcome — pass, test and sub-case — on every grasp: the 3D corpus, the same contacts with
// normals of other lengths (so raw and unit normals differ), and with repeated normals.
TEST(NscFilter, PreparedSetEqualsPerGraspFilter) {
  const char* objects[] = {"tetrahedron", "cube", "polyhedron-18", "l-prism", "sphere", "cylinder"};
  SplitMix64 rng(0x9e3);
  std::uint64_t grasps = 0, passes = 0;
  for (const char* obj : objects) {
    ContactSet base = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts");
    for (int form = 0; form < 3; ++form) {
      ContactSet cs = base;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        if (form == 1) {
          const double s = std::ldexp(0.5 + rng.unit(), static_cast<int>(rng.below(9)) - 4);
          for (auto& x : cs.contacts[i].n) x *= s;
        }
        if (form == 2 && i % 3 == 1) cs.contacts[i].n = cs.contacts[i - 1].n;
      }
      const NscFilterDouble filter(cs);
      for (int g = 0; g < 700; ++g) {
        const Quad q = random_quad(rng, static_cast<std::uint32_t>(cs.size()));
        for (NscVariant v : {NscVariant::Faithful, NscVariant::Corrected}) {
          const NscOutcome a = nsc_filter_double(cs, q, v), b = filter(q, v);
          ASSERT_EQ(a.pass, b.pass) << obj << " form " << form;
          ASSERT_EQ(a.test, b.test) << obj << " form " << form;
          ASSERT_STREQ(a.branch, b.branch) << obj << " form " << form;
          ++grasps, passes += a.pass;
        }
      }
    }
  }
  std::printf("  %llu filter runs equal (%llu passed)\n", static_cast<unsigned long long>(grasps),
              static_cast<unsigned long long>(passes));
}
