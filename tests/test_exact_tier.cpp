// tests/test_exact_tier.cpp — the judge is right on every double (issue "The judge must be right on every double"):
//  * the sign table, findints-exact's pencils and per-quadruple exact against a reference that shares nothing with
//    them (mpq determinants written here), on sets whose normals and positions span 2^-1074 … 2^1023, mixed;
//  * the kernel checker (--check-oracles) passes on those sets and reports a disagreement when one path is wrong;
//  * compare's verdicts are the same with and without --sample (sign table vs per-quadruple route);
//  * CORE::Expr's fatal error no longer ends the process, and leaves no Core_Diagnostics file behind.
// Mutations that make these fail (tried): sign_cross2 accepting an underflowed product as 0 (the pre-fix code:
// WholeSetsAgreeWithRationalCofactors, IssueExampleIsFC, CheckOraclesPassesOnWholeSets); running the CORE stage
// in-process (CoreFailureIsUndecidedNotFatal: the test binary exits 1).
#include <gtest/gtest.h>

#include <gmpxx.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "exact/nsc_filter_exact.hpp"
#include "exact/findints_exact.hpp"
#include "exact/planar_fc_memo.hpp"
#include "float/nsc_filter.hpp"
#include "fuzz/generators.hpp"
#include "harness/compare.hpp"
#include "harness/oracle_check.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {

// FC by rational cofactors: the 3×4 wrench matrix's four signed 3×3 minors are non-zero and of one sign. Written
// here on purpose (no code of exact/ or oracle/).
bool rational_fc(const ContactSet& cs, const Quad& q) {
  mpq_class w[4][3];
  for (int k = 0; k < 4; ++k) {
    const Contact& c = cs.contacts[q[static_cast<std::size_t>(k)]];
    w[k][0] = mpq_class(c.n[0]);
    w[k][1] = mpq_class(c.n[1]);
    w[k][2] = mpq_class(c.p[0]) * mpq_class(c.n[1]) - mpq_class(c.p[1]) * mpq_class(c.n[0]);
  }
  int s[4];
  for (int skip = 0; skip < 4; ++skip) {
    int r[3], m = 0;
    for (int k = 0; k < 4; ++k)
      if (k != skip) r[m++] = k;
    const mpq_class d = w[r[0]][0] * (w[r[1]][1] * w[r[2]][2] - w[r[1]][2] * w[r[2]][1]) -
                        w[r[0]][1] * (w[r[1]][0] * w[r[2]][2] - w[r[1]][2] * w[r[2]][0]) +
                        w[r[0]][2] * (w[r[1]][0] * w[r[2]][1] - w[r[1]][1] * w[r[2]][0]);
    s[skip] = sgn(d) * (skip % 2 ? -1 : 1);
  }
  return s[0] != 0 && s[0] == s[1] && s[1] == s[2] && s[2] == s[3];
}

ContactSet issue_example() {
  return make_planar("issue-example", {{-1, 0, 0x1p-1074, 1}, {1, 0, 0x1p-1074, 1}, {-1, 1, 0, -0.25}, {1, 1, -1, -1}});
}

}  // namespace

TEST(ExactTier, IssueExampleIsFC) {
  const ContactSet cs = issue_example();
  const Quad q{0, 1, 2, 3};
  ASSERT_TRUE(rational_fc(cs, q));
  BitVec table(1), pencils(1);
  ex::planar_fc_exact_all(cs, table, Progress{});
  ex::findints_exact_all(cs, pencils, Progress{});
  EXPECT_TRUE(table.get(0)) << "sign table";
  EXPECT_TRUE(pencils.get(0)) << "findints-exact";
  EXPECT_TRUE(ex::planar_fc_exact(cs, q)) << "per quadruple";
}

// Whole sets from every whole-set class (5–40 contacts, exponents from 2^-1074 to 2^1023, mixed within a normal):
// every quadruple through the sign table, the pencils and the per-quadruple path equals the rational cofactors.
TEST(ExactTier, WholeSetsAgreeWithRationalCofactors) {
  std::uint64_t quads = 0, fc = 0, sets = 0;
  for (const auto& cls : fuzz::whole_set_classes())
    for (std::uint64_t k = 0; k < 12; ++k) {
      fuzz::SeededWords w(0xabcdefULL * (k + 1) + std::hash<std::string>{}(cls.name));
      const ContactSet cs = cls.make(w);
      const auto n = static_cast<std::uint32_t>(cs.size());
      BitVec table(quad_count(n)), pencils(quad_count(n));
      ex::planar_fc_exact_all(cs, table, Progress{});
      ex::findints_exact_all(cs, pencils, Progress{});
      for (std::uint64_t r = 0; r < quad_count(n); ++r) {
        const Quad q = quad_unrank(r);
        const bool want = rational_fc(cs, q);
        ASSERT_EQ(table.get(r), want) << cls.name << " #" << k << " sign table, quadruple " << q[0] << " " << q[1]
                                      << " " << q[2] << " " << q[3] << "\n" << format_contacts(cs);
        ASSERT_EQ(pencils.get(r), want) << cls.name << " #" << k << " findints-exact\n" << format_contacts(cs);
        if ((r & 7) == 0) ASSERT_EQ(ex::planar_fc_exact(cs, q), want) << cls.name << " per quadruple";
        fc += want;
        ++quads;
      }
      ++sets;
    }
  std::printf("  %llu whole sets, %llu quadruples (%llu FC): sign table = pencils = per quadruple = rational\n",
              static_cast<unsigned long long>(sets), static_cast<unsigned long long>(quads),
              static_cast<unsigned long long>(fc));
  EXPECT_GT(fc, quads / 100);  // both verdicts occur
  EXPECT_LT(fc, quads - quads / 100);
}

TEST(ExactTier, CheckOraclesPassesOnWholeSetsAndIssueExample) {
  std::vector<ContactSet> sets{issue_example()};
  for (const auto& cls : fuzz::whole_set_classes())
    for (std::uint64_t k = 0; k < 3; ++k) {
      fuzz::SeededWords w(77 + k * 1000 + std::hash<std::string>{}(cls.name));
      sets.push_back(cls.make(w));
    }
  for (const auto& cs : sets) {
    CompareOptions co;
    co.progress = false;
    co.check_oracles = true;
    co.check.per_quad_budget = 100;
    const CompareResult r = compare(cs, {"exact-gmp"}, co);
    ASSERT_TRUE(r.checked);
    EXPECT_TRUE(r.check.ok()) << (r.check.bugs.empty() ? "" : r.check.bugs[0]);
    EXPECT_EQ(r.methods[0].faults(), 0u) << cs.object;
    // every path decided something; the batch paths and the reference decided every query
    for (const auto& p : r.check.paths) {
      EXPECT_GT(p.decided, 0u) << p.name;
      if (p.name.find("per quadruple") == std::string::npos && p.name != "quickhull" && p.name != "lp")
        EXPECT_EQ(p.decided, r.queries) << p.name;
    }
  }
}

// The checker itself can fail: a judge with one verdict flipped is caught, with the quadruple and a reproducer.
TEST(ExactTier, CheckOraclesReportsAFlippedJudge) {
  ContactSet cs = issue_example();
  cs.contacts.push_back(cs.contacts[2]);
  cs.contacts.push_back(make_planar("x", {{0.5, -2, 0, 1}}).contacts[0]);
  const std::uint64_t q = quad_count(cs.size());
  BitVec judge(q);
  ex::planar_fc_exact_all(cs, judge, Progress{});
  judge.set(3, !judge.get(3));
  const OracleCheck c = check_planar_oracles(cs, nullptr, judge, "flipped");
  EXPECT_EQ(c.disagreements, 1u);
  ASSERT_EQ(c.bugs.size(), 1u);
  const Quad f = quad_unrank(3);
  const std::string want = "quadruple " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                           std::to_string(f[2]) + " " + std::to_string(f[3]);
  EXPECT_NE(c.bugs[0].find(want), std::string::npos) << c.bugs[0];
  EXPECT_NE(c.bugs[0].find("fcv-contacts 1"), std::string::npos) << "reproducer file in the message";
  EXPECT_EQ(c.paths[0].disagreements, 1u);  // the judge
}

// compare's verdicts with --sample (per-quadruple route) equal those without (sign table): the sample is every
// quadruple, so both must count the same.
TEST(ExactTier, SampleAndAllQuadruplesGiveTheSameVerdicts) {
  std::uint64_t checked = 0;
  for (const auto& cls : fuzz::whole_set_classes())
    for (std::uint64_t k = 0; k < 4; ++k) {
      fuzz::SeededWords w(4242 + k * 31 + std::hash<std::string>{}(cls.name));
      const ContactSet cs = cls.make(w);
      CompareOptions all, smp;
      all.progress = smp.progress = false;
      smp.sample = quad_count(cs.size());
      const std::vector<std::string> ms{"naive", "findints", "exact-gmp"};
      const CompareResult a = compare(cs, ms, all), b = compare(cs, ms, smp);
      ASSERT_TRUE(b.sampled);
      ASSERT_EQ(a.oracle_fc, b.oracle_fc) << cls.name << " #" << k;
      for (std::size_t m = 0; m < ms.size(); ++m) {
        EXPECT_EQ(a.methods[m].fc, b.methods[m].fc) << ms[m];
        EXPECT_EQ(a.methods[m].false_positive, b.methods[m].false_positive) << ms[m];
        EXPECT_EQ(a.methods[m].false_negative, b.methods[m].false_negative) << ms[m];
      }
      ++checked;
    }
  EXPECT_EQ(checked, 20u);
}

// CORE::Expr ends its process on some grasps of this set ("BigFloat error: possible zero divisor"); the exact
// evaluation now answers undecided there (a pass, counted apart), the process goes on, and the working directory
// gets no Core_Diagnostics file.
TEST(ExactTier, CoreFailureIsUndecidedNotFatal) {
  const ContactSet cs = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/tests/data/core-zero-divisor.contacts");
  const auto dir = std::filesystem::temp_directory_path() / ("fcv-test-core-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto old = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const std::uint64_t before = stage_tally().read().undecided;
  std::uint64_t undecided = 0, decided = 0;
  for (std::uint64_t r = 0; r < quad_count(cs.size()); ++r) {
    const Quad q = quad_unrank(r);
    const flt::NscOutcome o = flt::nsc_filter_exact(cs, q, flt::NscVariant::Faithful);
    if (o.undecided) {
      ++undecided;
      EXPECT_TRUE(o.pass);  // a necessary condition rejects nothing it has not decided
    } else {
      ++decided;
    }
  }
  std::filesystem::current_path(old);
  EXPECT_GT(undecided, 0u) << "the set no longer makes CORE fail: pick another reproducer";
  EXPECT_GT(decided, 0u);
  EXPECT_EQ(stage_tally().read().undecided - before, undecided);
  EXPECT_FALSE(std::filesystem::exists(dir / "Core_Diagnostics"));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}
