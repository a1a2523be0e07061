// tests/test_regressions.cpp — every file of corpus/regressions/ (written by fcv shrink, or by hand for the exact
// tier's own bugs): the exact tiers, per quadruple and through the batch paths, must give the expected exact verdict
// recorded in its header; the float methods' verdicts are recorded (printed), not
// asserted — a float method may get better or worse, the exact answer may not change.
#include <gtest/gtest.h>

#include "python_checker.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/compare.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "oracle/complete.hpp"

using namespace fcv;

TEST(Regressions, ExactVerdictsHold) {
  const std::string dir = std::string(FCV_SOURCE_DIR) + "/corpus/regressions";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".contacts") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 0u) << "no regression files in " << dir;
  const Quad q{0, 1, 2, 3};
  int spatial = 0;
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const auto at = text.find("expected-exact: ");
    ASSERT_NE(at, std::string::npos) << f << ": no expected-exact line";
    const bool expected = text.compare(at + 16, 2, "fc") == 0;
    const ContactSet cs = parse_contacts(text, f);
    ASSERT_EQ(cs.size(), 4u) << f;
    if (cs.dim == 3) {
      // spatial: the certified oracle must give the recorded verdict (at full precision, certificate checked), and
      // the corrected filter evaluated exactly, a necessary condition, must pass it when it is FC
      const orc::CompleteOracle oracle(cs);
      const orc::Certificate c = oracle.decide({0, 1, 2, 3});
      ASSERT_NE(c.verdict, Verdict::Undecided) << f;
      const auto pc = testing_support::python_check_certificates(cs, {q});  // the independent checker
      EXPECT_EQ(pc.status, 0) << f << ": " << pc.output;
      EXPECT_EQ(c.verdict == Verdict::FC, expected) << f << " / complete";
      if (expected) {
        EXPECT_TRUE(decides_fc(*find_method("nsc-filter-corrected-exact"), cs, q))
            << f << " / nsc-filter-corrected-exact rejects an FC grasp";
      }
      std::string floats;
      for (const auto& m : registry())
        if (m.info.tier == Tier::Float && m.spatial() && m.is_available()) {
          std::vector<Verdict> st;
          m.decide(cs, {q}, st);
          floats += " " + m.name() + "=" + (st.at(0) == Verdict::FC ? "fc" : st.at(0) == Verdict::Failed ? "failed" : "not-fc");
        }
      std::printf("  %s: complete %s;%s\n", std::filesystem::path(f).filename().c_str(), expected ? "fc" : "not-fc",
                  floats.c_str());
      ++spatial;
      continue;
    }
    for (const char* name : {"exact", "exact-gmp", "quickhull", "lp", "findints-exact"})
      EXPECT_EQ(decides_fc(*find_method(name), cs, q), expected) << f << " / " << name;
    // and through the batch paths (sign table, findints-exact's pencils), with every exact path cross-checked
    CompareOptions co;
    co.progress = false;
    co.check_oracles = true;
    const CompareResult cr = compare(cs, {}, co);
    EXPECT_EQ(cr.oracle_fc, expected ? 1u : 0u) << f << " / the sign table";
    EXPECT_TRUE(cr.check.ok()) << f << ": " << (cr.check.bugs.empty() ? "" : cr.check.bugs[0]);
    std::string floats;
    for (const auto& m : registry())
      if (m.info.tier == Tier::Float && !m.spatial() && m.is_available())
        floats += " " + m.name() + "=" + (decides_fc(m, cs, q) ? "fc" : "not-fc");
    std::printf("  %s: exact %s;%s\n", std::filesystem::path(f).filename().c_str(), expected ? "fc" : "not-fc",
                floats.c_str());
  }
  std::printf("  %d spatial regression file(s)\n", spatial);
}
