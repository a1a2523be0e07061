// tests/test_agreement.cpp — the exact paths and the quickhull oracle agree:
//  * on all C(40,4) quadruples of every corpus object (every 5th contact of its 200), batch runs compared bit for bit;
//  * on 10^5 random quadruples from four generators (corpus objects, small-integer grids rich in exact
//    degeneracies, random doubles, near-concurrent circles), single-quadruple decisions compared one by one;
//  * the fast path's sign table against rational determinants on every triple.
#include <gtest/gtest.h>

#include <gmpxx.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "exact/planar_fc_gmp.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/sample.hpp"
#include "oracle/quickhull.hpp"

using namespace fcv;

namespace {
ContactSet every_fifth(const ContactSet& cs) {
  ContactSet s = cs;
  s.contacts.clear();
  for (std::size_t i = 0; i < cs.size(); i += 5) s.contacts.push_back(cs.contacts[i]);
  return s;
}
}  // namespace

TEST(Agreement, AllQuadruplesOf40CorpusContacts) {
  std::uint64_t total_fc = 0;
  for (const auto& obj : embedded_objects()) {
    const ContactSet cs = every_fifth(obj);
    ASSERT_EQ(cs.size(), 40u);
    const std::uint64_t q = quad_count(40);
    BitVec fast(q), gmp(q), hull(q);
    ex::planar_fc_exact_all(cs, fast, Progress{});
    ex::planar_fc_gmp_all(cs, gmp, Progress{});
    orc::quickhull_fc_all(cs, hull, Progress{});
    EXPECT_EQ(fast.count(), gmp.count()) << obj.object;
    EXPECT_TRUE(fast == gmp) << obj.object << ": exact vs exact-gmp";
    EXPECT_TRUE(fast == hull) << obj.object << ": exact vs quickhull, " << fast.count() << " vs " << hull.count();
    total_fc += fast.count();
    std::printf("  %-18s C(40,4) = %llu quadruples, %llu FC: exact = exact-gmp = quickhull\n", obj.object.c_str(),
                static_cast<unsigned long long>(q), static_cast<unsigned long long>(fast.count()));
  }
  EXPECT_GT(total_fc, 0u);  // the comparison is not vacuous
}

namespace {
Contact grid_contact(SplitMix64& r) {
  Contact c;
  c.p = {static_cast<double>(static_cast<int>(r.below(5)) - 2), static_cast<double>(static_cast<int>(r.below(5)) - 2), 0};
  do {
    c.n = {static_cast<double>(static_cast<int>(r.below(3)) - 1), static_cast<double>(static_cast<int>(r.below(3)) - 1), 0};
  } while (c.n[0] == 0 && c.n[1] == 0);
  return c;
}
Contact random_contact(SplitMix64& r) {
  Contact c;
  c.p = {2 * r.unit() - 1, 2 * r.unit() - 1, 0};
  c.n = {2 * r.unit() - 1, 2 * r.unit() - 1, 0};
  if (c.n[0] == 0 && c.n[1] == 0) c.n[0] = 1;
  return c;
}
Contact circle_contact(SplitMix64& r) {  // centred at the origin: exact lines of action nearly concurrent
  const double t = 6.283185307179586 * r.unit();
  Contact c;
  c.p = {std::cos(t), std::sin(t), 0};
  c.n = {-std::cos(t), -std::sin(t), 0};
  return c;
}
}  // namespace

TEST(Agreement, HundredThousandRandomQuadruples) {
  const auto objects = embedded_objects();
  SplitMix64 rng(424242);
  std::uint64_t fc = 0, fc_by_generator[4] = {0, 0, 0, 0};
  const Method* ex = find_method("exact");
  const Method* gm = find_method("exact-gmp");
  const Method* qh = find_method("quickhull");
  for (int g = 0; g < 4; ++g) {
    for (int i = 0; i < 25000; ++i) {
      ContactSet cs;
      Quad q{0, 1, 2, 3};
      if (g == 0) {
        cs = objects[static_cast<std::size_t>(i) % objects.size()];
        q = random_quad(rng, 200);
      } else {
        for (int k = 0; k < 4; ++k)
          cs.contacts.push_back(g == 1 ? grid_contact(rng) : g == 2 ? random_contact(rng) : circle_contact(rng));
      }
      const bool e = decides_fc(*ex, cs, q);
      ASSERT_EQ(e, decides_fc(*gm, cs, q)) << "generator " << g << " #" << i;
      ASSERT_EQ(e, decides_fc(*qh, cs, q)) << "generator " << g << " #" << i;
      fc += e;
      fc_by_generator[g] += e;
    }
  }
  // the corpus, grid and random generators yield both verdicts: the agreement is not on one answer only (the
  // near-concurrent circles are, as physics says of a frictionless disk, almost never FC: their count is printed)
  for (int g = 0; g < 3; ++g) {
    EXPECT_GT(fc_by_generator[g], 100u) << "generator " << g;
    EXPECT_LT(fc_by_generator[g], 24900u) << "generator " << g;
  }
  std::printf("  FC per generator: corpus %llu, grid %llu, random %llu, circles %llu (of 25000 each)\n",
              static_cast<unsigned long long>(fc_by_generator[0]), static_cast<unsigned long long>(fc_by_generator[1]),
              static_cast<unsigned long long>(fc_by_generator[2]), static_cast<unsigned long long>(fc_by_generator[3]));
  EXPECT_GT(fc, 1000u);
  EXPECT_LT(fc, 99000u);
  std::printf("  100000 random quadruples, %llu FC: exact = exact-gmp = quickhull\n", static_cast<unsigned long long>(fc));
}

// The fast path's two entry points (sign table and single quadruple) and the batch/single paths of exact-gmp agree.
TEST(Agreement, TableAndSinglePathsAgreeOnSmallSets) {
  SplitMix64 rng(99);
  for (int s = 0; s < 300; ++s) {
    ContactSet cs;
    for (int k = 0; k < 9; ++k) cs.contacts.push_back(s % 2 ? grid_contact(rng) : random_contact(rng));
    BitVec t(quad_count(9)), g(quad_count(9));
    ex::planar_fc_exact_all(cs, t, Progress{});
    ex::planar_fc_gmp_all(cs, g, Progress{});
    ASSERT_TRUE(t == g);
    for (std::uint32_t l = 3; l < 9; ++l)
      for (std::uint32_t k = 2; k < l; ++k)
        for (std::uint32_t j = 1; j < k; ++j)
          for (std::uint32_t i = 0; i < j; ++i) {
            const Quad q{i, j, k, l};
            ASSERT_EQ(t.get(quad_rank(q)), ex::planar_fc_exact(cs, q));
          }
  }
}

// Every sign of the fast path's table (interval filter about the least-squares centre, the equal-force rule, Mpzf)
// equals the sign of the determinant computed here in mpq_class from the contact doubles, on every triple: every
// 2nd contact of each corpus object, and sets built for the rules — contacts sharing normals (one side of a
// polygon, mirrored sides), a circle far from the origin, and extreme exponents where the rules must step aside.
TEST(Agreement, SignTableEqualsRationalDeterminants) {
  auto check = [](const ContactSet& cs, const std::string& name) {
    const auto w = exact_wrench_exprs(cs);
    const ex::SignTable table(w);
    std::vector<std::array<mpq_class, 3>> q;
    for (const auto& e : w)
      q.push_back({mpq_class(e.fx), mpq_class(e.fy), mpq_class(e.a) * mpq_class(e.b) - mpq_class(e.c) * mpq_class(e.d)});
    const std::uint32_t n = static_cast<std::uint32_t>(w.size());
    std::uint64_t zeros = 0;
    for (std::uint32_t k = 2; k < n; ++k)
      for (std::uint32_t j = 1; j < k; ++j) {
        const mpq_class m0 = q[j][1] * q[k][2] - q[j][2] * q[k][1], m1 = q[j][0] * q[k][2] - q[j][2] * q[k][0],
                        m2 = q[j][0] * q[k][1] - q[j][1] * q[k][0];
        for (std::uint32_t i = 0; i < j; ++i) {
          const int want = sgn(mpq_class(q[i][0] * m0 - q[i][1] * m1 + q[i][2] * m2));
          zeros += want == 0;
          ASSERT_EQ(table.sign(i, j, k), want) << name << ": triple " << i << " " << j << " " << k;
        }
      }
    std::printf("  %-28s %u contacts: all %llu signs right (%llu zero; %llu by the equal-force rule, %llu Mpzf)\n",
                name.c_str(), n, static_cast<unsigned long long>(table.stats().signs),
                static_cast<unsigned long long>(zeros), static_cast<unsigned long long>(table.stats().equal_forces),
                static_cast<unsigned long long>(table.stats().fallbacks));
  };
  for (const auto& obj : embedded_objects()) {
    ContactSet s = obj;
    s.contacts.clear();
    for (std::size_t i = 0; i < obj.size(); i += 2) s.contacts.push_back(obj.contacts[i]);
    check(s, obj.object);
  }
  SplitMix64 rng(4242);
  for (int variant = 0; variant < 4; ++variant) {
    ContactSet cs;
    // scales: ordinary, and torques near the ends of the double range (their enclosures and products still exact)
    const double scale = variant == 1 ? 0x1p+600 : variant == 2 ? 0x1p-540 : variant == 3 ? 0x1p-30 : 1.0;
    const double side_n[4][2] = {{0.6, 0.8}, {-0.6, -0.8}, {0.8, -0.6}, {1.0 / 3.0, std::sqrt(8.0) / 3.0}};
    for (int k = 0; k < 24; ++k) {
      Contact c;
      const auto& nn = side_n[rng.below(4)];
      const double t = rng.below(3) ? std::ldexp(static_cast<double>(rng.below(9)), -3) : rng.unit();
      c.n = {nn[0], nn[1], 0};
      c.p = {scale * (nn[1] * t + nn[0]), scale * (-nn[0] * t + nn[1]), 0};  // on the side's line
      cs.contacts.push_back(c);
      if (rng.below(5) == 0) cs.contacts.push_back(c);  // a repeated contact
    }
    for (int k = 0; k < 12; ++k) {  // a circle of radius 3/4 about (5, −3), scaled
      const double a = 6.283185307179586 * rng.unit();
      Contact c;
      c.n = {-std::cos(a), -std::sin(a), 0};
      c.p = {scale * (5 + 0.75 * std::cos(a)), scale * (-3 + 0.75 * std::sin(a)), 0};
      cs.contacts.push_back(c);
    }
    check(cs, "sides+circle scale 2^" + std::to_string(std::ilogb(scale)));
  }
  // normals scaled too: each normal by its own 2^e, e from -1074 to 1023 (sides keep one bit-identical normal, so
  // the equal-force rule meets products that underflow or are near the top), and single components made subnormal
  // (mixed exponents within a normal). The pre-fix sign_cross2, which took an underflowed product for an exact 0,
  // fails here.
  for (int variant = 0; variant < 6; ++variant) {
    ContactSet cs;
    // side 3's normal (0, 1) gets a subnormal x component in variants 2–5, and side 2's (0, −1/4) has none: their
    // cross product is ∓2^-1074/4, which rounds to 0 (variants 4, 5: the pre-fix sign_cross2 took it for exact)
    const double side_n[4][2] = {{0.6, 0.8}, {-0.6, -0.8}, {0, -0.25}, {0, 1}};
    double side_scale[4];
    for (auto& x : side_scale) x = std::ldexp(1.0, static_cast<int>(rng.below(2098)) - 1074);
    for (int k = 0; k < 28; ++k) {
      Contact c;
      const int side = static_cast<int>(rng.below(4));
      const auto& nn = side_n[side];
      const double t = std::ldexp(static_cast<double>(rng.below(9)), -3);
      const double sx = variant % 2 ? side_scale[side] : 1.0;
      c.n = {nn[0] * sx, nn[1] * sx, 0};
      if (c.n[0] == 0 && c.n[1] == 0) c.n = {0x1p-1074, 0, 0};
      if (variant >= 2 && side == 3) c.n[0] = variant >= 4 ? -0x1p-1074 : 0x1p-1074 * (variant - 1);  // mixed
      c.p = {nn[1] * t + nn[0], -nn[0] * t + nn[1], 0};
      cs.contacts.push_back(c);
    }
    check(cs, "normals scaled, variant " + std::to_string(variant));
  }
}
