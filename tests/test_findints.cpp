// tests/test_findints.cpp — FINDINTS: the range tree against brute force; `findints-exact` equals the set `exact`
// accepts (set equality, not counts) on every corpus object, on 10^4 random contact sets and on hand-built
// degenerate ones; the faithful reading's zero-dual-point gap; streaming equals the bit-vector run.
#include <CGAL/Interval_nt.h>
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "exact/findints_exact.hpp"
#include "exact/planar_fc_gmp.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/contacts_io.hpp"
#include "algo/range_tree_2d.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {
BitVec exact_all(const ContactSet& cs) {
  BitVec b(quad_count(cs.size()));
  ex::planar_fc_exact_all(cs, b, Progress{});
  return b;
}
BitVec findints_exact_all(const ContactSet& cs) {
  BitVec b(quad_count(cs.size()));
  ex::findints_exact_all(cs, b, Progress{});
  return b;
}
// The reference that shares nothing with findints-exact or exact (both read their signs from Orientations):
// exact-gmp's rational cofactors, one quadruple at a time.
BitVec rational_all(const ContactSet& cs) {
  BitVec b(quad_count(cs.size()));
  ex::planar_fc_gmp_all(cs, b, Progress{});
  return b;
}
std::string first_difference(const BitVec& a, const BitVec& b) {
  for (std::uint64_t r = 0; r < a.size(); ++r)
    if (a.get(r) != b.get(r)) {
      std::uint64_t rest = r;
      Quad q{};
      for (int k = 4; k >= 1; --k) {
        std::uint32_t x = static_cast<std::uint32_t>(k) - 1;
        while (binom(x + 1, static_cast<unsigned>(k)) <= rest) ++x;
        q[static_cast<std::size_t>(k - 1)] = x;
        rest -= binom(x, static_cast<unsigned>(k));
      }
      return std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
             std::to_string(q[3]) + (a.get(r) ? " (first says FC)" : " (second says FC)");
    }
  return "none";
}
}  // namespace

// Both layouts: the full tree (leaf_limit 0) and the default (bit-parallel leaf up to 64 items, the full tree above).
TEST(RangeTree, MatchesBruteForceOnOpenBoxes) {
  SplitMix64 rng(17);
  struct P {
    double a, b;
    int id;
  };
  for (std::size_t leaf_limit : {std::size_t{0}, std::size_t{64}}) {
    int leaf_builds = 0, tree_builds = 0;
    for (int it = 0; it < 600; ++it) {
      const int m = static_cast<int>(it % 3 == 0 ? rng.below(140) : rng.below(70));
      std::vector<P> pts;
      for (int i = 0; i < m; ++i)  // coarse grid: many ties on both keys and on box edges
        pts.push_back({static_cast<double>(rng.below(9)), static_cast<double>(rng.below(9)), i});
      RangeTree2D<P> t(leaf_limit);
      t.build(pts, [](const P& x, const P& y) { return x.a < y.a; }, [](const P& x, const P& y) { return x.b < y.b; });
      (m > 0 && static_cast<std::size_t>(m) <= leaf_limit ? leaf_builds : tree_builds)++;
      for (int qn = 0; qn < 20; ++qn) {
        double a0 = rng.below(10) - 0.5 * rng.below(2), a1 = rng.below(10), b0 = rng.below(10), b1 = rng.below(10);
        std::multiset<int> got, want;
        t.query([&](const P& x) { return x.a > a0; }, [&](const P& x) { return x.a < a1; },
                [&](const P& x) { return x.b > b0; }, [&](const P& x) { return x.b < b1; },
                [&](const P& x) { got.insert(x.id); });
        for (const auto& p : pts)
          if (p.a > a0 && p.a < a1 && p.b > b0 && p.b < b1) want.insert(p.id);
        ASSERT_EQ(got, want) << "leaf limit " << leaf_limit << ", iteration " << it;
      }
    }
    if (leaf_limit > 0) {
      EXPECT_GT(leaf_builds, 100);
    }
    EXPECT_GT(tree_builds, 100);
  }
}

TEST(FindintsExact, EqualsRationalCofactorsOn40ContactSubsets) {
  for (const auto& obj : embedded_objects()) {
    ContactSet cs = obj;
    cs.contacts.clear();
    for (std::size_t i = 2; i < obj.size(); i += 5) cs.contacts.push_back(obj.contacts[i]);
    const BitVec f = findints_exact_all(cs), g = rational_all(cs);
    EXPECT_TRUE(f == g) << cs.object << ": first difference " << first_difference(g, f);
    EXPECT_GT(g.count(), 0u) << cs.object;
  }
}

TEST(FindintsExact, EqualsExactOnEveryCorpusObject) {
  for (const auto& cs : embedded_objects()) {
    const BitVec e = exact_all(cs), f = findints_exact_all(cs);
    EXPECT_TRUE(e == f) << cs.object << ": first difference " << first_difference(e, f);
    std::printf("  %-18s all C(200,4): findints-exact = exact (%llu FC)\n", cs.object.c_str(),
                static_cast<unsigned long long>(e.count()));
  }
}

namespace {
Contact random_contact(SplitMix64& r, int kind) {
  Contact c;
  switch (kind) {
    case 0:  // small-integer grid: coplanar wrenches, zero dual points, wrenches on the axis, repeats
      c.p = {double(int(r.below(5)) - 2), double(int(r.below(5)) - 2), 0};
      do c.n = {double(int(r.below(3)) - 1), double(int(r.below(3)) - 1), 0};
      while (c.n[0] == 0 && c.n[1] == 0);
      break;
    case 1:  // random doubles
      c.p = {2 * r.unit() - 1, 2 * r.unit() - 1, 0};
      c.n = {2 * r.unit() - 1, 2 * r.unit() - 1, 0};
      break;
    case 2: {  // an axis-aligned rectangle with dyadic positions (exact coplanar triples, equal norms)
      const double t = double(int(r.below(9)) - 4) / 4;
      switch (r.below(4)) {
        case 0: c.p = {t, -1, 0}, c.n = {0, 1, 0}; break;
        case 1: c.p = {t, 1, 0}, c.n = {0, -1, 0}; break;
        case 2: c.p = {-1, t, 0}, c.n = {1, 0, 0}; break;
        default: c.p = {1, t, 0}, c.n = {-1, 0, 0}; break;
      }
      break;
    }
    default: {  // a circle at the origin, a few angles: antipodal and parallel normals, exact zero torques
      static const double cs8[8][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {0.6, 0.8}, {-0.6, 0.8}, {0.8, -0.6}, {-0.8, -0.6}};
      const auto& d = cs8[r.below(8)];
      const double rad = r.below(2) ? 1.0 : 0.5;
      c.p = {rad * d[0], rad * d[1], 0};
      c.n = {-d[0] * (1 + r.below(2)), -d[1] * (1 + r.below(2)), 0};
      break;
    }
  }
  if (c.n[0] == 0 && c.n[1] == 0) c.n[0] = 1;
  return c;
}
}  // namespace

TEST(FindintsExact, EqualsExactOnTenThousandRandomSets) {
  SplitMix64 rng(31337);
  std::uint64_t fc = 0;
  for (int it = 0; it < 10000; ++it) {
    ContactSet cs;
    const int n = 5 + static_cast<int>(rng.below(6));
    const int kind = it % 5 == 4 ? -1 : it % 4;
    for (int k = 0; k < n; ++k) cs.contacts.push_back(random_contact(rng, kind < 0 ? int(rng.below(4)) : kind));
    if (rng.below(4) == 0) cs.contacts.push_back(cs.contacts[rng.below(static_cast<std::uint32_t>(n))]);  // a repeat
    const BitVec e = exact_all(cs), f = findints_exact_all(cs), g = rational_all(cs);
    ASSERT_TRUE(e == f) << "set " << it << ": first difference " << first_difference(e, f) << "\n"
                        << format_contacts(cs);
    ASSERT_TRUE(g == f) << "set " << it << ": findints-exact vs rational cofactors, first difference "
                        << first_difference(g, f) << "\n" << format_contacts(cs);
    fc += e.count();
  }
  EXPECT_GT(fc, 10000u);
}

namespace {
// wrench (fx, fy, t) as a contact: p = (t/fy, 0) or (0, −t/fx); values chosen so the division is exact
std::array<double, 4> wrench(double fx, double fy, double t) {
  if (fy != 0) return {t / fy, 0.0, fx, fy};
  return {0.0, -t / fx, fx, fy};
}
}  // namespace

TEST(FindintsExact, HandBuiltDegeneracies) {
  const std::vector<std::pair<const char*, std::vector<std::array<double, 4>>>> sets = {
      // anchor (1,0,1), (−1,0,1): T_z = (0,0,1), so every zero-torque wrench is a zero dual point
      {"zero dual points", {wrench(1, 0, 1), wrench(-1, 0, 1), wrench(0, 1, -1), wrench(0, -1, 0), wrench(1, 1, 0),
                            wrench(-1, 2, 0), wrench(0, 1, 0)}},
      {"wrenches on the f'_y axis (coplanar with the anchor)",
       {wrench(1, 0, 1), wrench(0, 1, 1), wrench(1, 1, 2), wrench(2, 1, 3), wrench(1, -1, 0), wrench(-1, -1, 1),
        wrench(-1, -1, -3)}},
      {"parallel and anti-parallel wrenches",
       {wrench(1, 0, 1), wrench(2, 0, 2), wrench(-1, 0, -1), wrench(0, 1, -1), wrench(0, -1, 0.5), wrench(-1, -1, 1)}},
      {"repeated contacts", {{0.5, -1, 0, 1}, {0.5, -1, 0, 1}, {0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0},
                             {1, 0.1, -1, 0}}},
      {"three on a side", {{-0.5, -1, 0, 1}, {0.25, -1, 0, 1}, {0.75, -1, 0, 1}, {1, 0.5, -1, 0}, {-1, 0, 1, 0},
                           {0, 1, 0, -1}}},
  };
  for (const auto& [name, v] : sets) {
    std::vector<int> order(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) order[i] = static_cast<int>(i);
    int perms = 0;
    std::uint64_t fc = 0;
    do {  // every order of the contacts, so every wrench is anchor, axis point, zero point in turn
      std::vector<std::array<double, 4>> w;
      for (int i : order) w.push_back(v[static_cast<std::size_t>(i)]);
      const ContactSet cs = make_planar("h", w);
      const BitVec e = exact_all(cs), f = findints_exact_all(cs), g = rational_all(cs);
      ASSERT_TRUE(e == f) << name << ": first difference " << first_difference(e, f) << "\n" << format_contacts(cs);
      ASSERT_TRUE(g == f) << name << ": vs rational cofactors, first difference " << first_difference(g, f);
      fc += e.count();
      ++perms;
    } while (std::next_permutation(order.begin(), order.end()) && perms < 5040);
    EXPECT_GT(fc, 0u) << name;
  }
}

// §4.3.2, "The ray starts from the negative dual point and going in the direction of the zero dual point": the
// negative fan's slice actually runs along −(v_x, v_y). Here the FC quadruple is found only through a zero dual point
// (w_q = (0,−1,0) under the anchor's T_z = (0,0,1)); the faithful reading misses it in float and exactly.
// Found by fuzz_planar_differential: subnormal torques (2^-1074, 2^-1073) and two nearly antiparallel anchor wrenches.
// findints-exact once built its orientation signs under upward rounding, where CGAL::Mpzf::to_interval does not
// enclose subnormal values, and answered "not FC". Also: torque enclosures hold in either rounding mode.
TEST(FindintsExact, SubnormalTorquesFoundByTheFuzzer) {
  const ContactSet cs = parse_contacts(
      "fcv-contacts 1\nobject fuzz\ndim 2\nmu 0x0p+0\ncount 4\n"
      "0x0p+0 -0x1p+0 0x0p+0 0x1p+0\n"
      "0x0.0000000000001p-1022 0x1p+0 0x0p+0 -0x1p+0\n"
      "-0x1p+0 0x0p+0 0x1p+0 0x0p+0\n"
      "0x1p+0 0x0p+0 -0x1.0000000000003p+0 0x0.0000000000002p-1022\n",
      "fuzz");
  ASSERT_TRUE(ex::planar_fc_exact(cs, {0, 1, 2, 3}));
  EXPECT_TRUE(ex::findints_exact_decide(cs, {0, 1, 2, 3}));
  EXPECT_TRUE(exact_all(cs) == findints_exact_all(cs));
  for (const Contact& c : cs.contacts) {
    const PlanarWrenchExpr w = exact_wrench_expr(c);
    const mpq_class t = mpq_class(w.a) * mpq_class(w.b) - mpq_class(w.c) * mpq_class(w.d);
    for (const std::array<double, 2> o : {std::array<double, 2>{0, 0}, std::array<double, 2>{0.5, -0x1p-1070}}) {
      std::array<double, 2> up;
      {
        CGAL::Protect_FPU_rounding<true> guard;
        up = ex::torque_enclosure(w, o[0], o[1]);
      }
      const std::array<double, 2> nearest = ex::torque_enclosure(w, o[0], o[1]);
      const mpq_class shifted = t - mpq_class(o[0]) * mpq_class(w.fy) + mpq_class(o[1]) * mpq_class(w.fx);
      for (const auto& e : {up, nearest}) {
        EXPECT_LE(mpq_class(e[0]), shifted);
        EXPECT_GE(mpq_class(e[1]), shifted);
      }
    }
  }
}

TEST(Findints, FaithfulReadingMissesAZeroDualPointGrasp) {
  const ContactSet cs = make_planar("zero", {wrench(1, 0, 1), wrench(-1, 0, 1), wrench(0, 1, -1), wrench(0, -1, 0)});
  const Quad q{0, 1, 2, 3};
  ASSERT_TRUE(ex::planar_fc_exact(cs, q));
  EXPECT_FALSE(decides_fc((*find_method("findints")), cs, q));
  BitVec faithful(1);
  ex::findints_faithful_exact_all(cs, faithful, Progress{});
  EXPECT_FALSE(faithful.get(0));
  EXPECT_TRUE(decides_fc((*find_method("findints-corrected")), cs, q));
  EXPECT_TRUE(ex::findints_exact_decide(cs, q));
}

TEST(Findints, StreamingEqualsBitVector) {
  ContactSet cs;
  for (const auto& o : embedded_objects())
    if (o.object == "star") cs = o;
  cs.contacts.resize(60);
  for (const auto* m : {find_method("findints"), find_method("findints-corrected")}) {
    BitVec b(quad_count(60)), s(quad_count(60));
    m->decide_all(cs, b, Progress{});
    struct Ctx {
      BitVec* s;
      std::uint64_t n = 0;
      Quad last{};
    } ctx{&s};
    QuadSink sink{[](void* c, const Quad& q) {
                    auto* x = static_cast<Ctx*>(c);
                    EXPECT_TRUE(q[0] < q[1] && q[1] < q[2] && q[2] < q[3]);
                    EXPECT_FALSE(x->s->get(quad_rank(q)));  // reported once
                    x->s->set(quad_rank(q), true);
                    ++x->n;
                  },
                  &ctx};
    m->enumerate(cs, sink, Progress{}, Shard{});
    EXPECT_TRUE(b == s);
    EXPECT_EQ(ctx.n, b.count());
  }
}

// lex_quad (the libFuzzer targets' word → quadruple) is the r-th quadruple in lexicographic order.
TEST(Quad, LexQuadWalksTheQuadruplesInLexicographicOrder) {
  for (std::uint32_t n = 4; n <= 9; ++n) {
    std::uint64_t r = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          for (std::uint32_t l = k + 1; l < n; ++l, ++r) ASSERT_EQ(lex_quad(n, r), (Quad{i, j, k, l})) << n << " " << r;
    EXPECT_EQ(r, quad_count(n));
  }
}
