// tests/test_toy_method.cpp — one house for every method: a new planar float predicate is one file (this one, for
// the toy) plus one registration line, and it appears in compare, in the fuzz campaign and in the report by its
// tags, with no other edit anywhere. The toy is Lemma 1 of seed 004 in double: the four signed cofactors of the
// wrench matrix share one sign (a float method whose exact evaluation is the same test with exact signs).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "exact/planar_fc_memo.hpp"
#include "fuzz/campaign.hpp"
#include "harness/compare.hpp"
#include "harness/compare_render.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/registry.hpp"
#include "model/sample.hpp"
#include "model/wrench.hpp"
#include "report/report.hpp"

namespace {

using namespace fcv;

double det3(const double (&a)[3], const double (&b)[3], const double (&c)[3]) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

void wrench(const Contact& c, double (&w)[3]) {
  w[0] = c.n[0], w[1] = c.n[1], w[2] = c.p[0] * c.n[1] - c.p[1] * c.n[0];
}

bool toy_fc(const ContactSet& cs, const Quad& q) {
  double w[4][3];
  for (int i = 0; i < 4; ++i) wrench(cs.contacts[q[static_cast<std::size_t>(i)]], w[i]);
  const double s[4] = {-det3(w[1], w[2], w[3]), det3(w[0], w[2], w[3]), -det3(w[0], w[1], w[3]), det3(w[0], w[1], w[2])};
  return (s[0] > 0 && s[1] > 0 && s[2] > 0 && s[3] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0 && s[3] < 0);
}

Method make_toy() {
  Method m;
  m.info = {"toy-cofactors", Tier::Float, Contract::DecidesFC, Domain::PlanarFrictionless,
            "tests/test_toy_method.cpp: seed 004 Lemma 1 in double", {"planar-float", "report"}};
  m.decide = batch_of(toy_fc);
  m.exactly = ex::planar_fc_exact;  // the same test with every sign exact
  m.rounded_wrenches = [](const ContactSet& cs) {
    std::vector<FloatWrench> out;
    for (const auto& c : cs.contacts) {
      double w[3];
      wrench(c, w);
      out.push_back({w[0], w[1], w[2]});
    }
    return out;
  };
  return m;
}

const Method& toy() {
  static const Method& m = register_method(make_toy());  // the one registration line
  return m;
}

ContactSet object(const std::string& name, std::size_t n) {
  for (const auto& o : embedded_objects())
    if (o.object == name) return subsample(o, n, 5);
  throw std::runtime_error("no object " + name);
}

TEST(ToyMethod, AppearsInCompare) {
  const Method& t = toy();
  const ContactSet cs = object("hexagon", 30);
  CompareOptions co;
  co.progress = false;
  const CompareResult r = compare(cs, {t.name(), "naive"}, co);
  ASSERT_EQ(r.methods.size(), 2u);
  const MethodResult& m = r.methods[0];
  EXPECT_EQ(m.method, &t);
  EXPECT_TRUE(m.attributed);  // a float method: its faults are attributed like every other's
  EXPECT_EQ(m.fp_attr.input + m.fp_attr.rounding + m.fp_attr.algorithmic, m.false_positive);
  EXPECT_EQ(m.fp_attr.algorithmic + m.fn_attr.algorithmic, 0u);  // its exact evaluation is the judge's test
  std::uint64_t fc = 0;
  for (std::uint64_t k = 0; k < r.queries; ++k) fc += toy_fc(cs, quad_unrank(k));
  EXPECT_EQ(m.fc, fc);
  Json j;
  compare_json(j, r);
  EXPECT_NE(j.str().find("\"name\":\"toy-cofactors\""), std::string::npos);
}

TEST(ToyMethod, AppearsInTheFuzzCampaign) {
  toy();
  fuzz::FuzzOptions fo;
  fo.count = 4;
  fo.seed = 3;
  fo.progress = false;
  const fuzz::FuzzResult r = fuzz::run_fuzz(fo);  // the default methods: every available planar float method
  ASSERT_FALSE(r.classes.empty());
  for (const auto& c : r.classes) {
    bool seen = false;
    for (const auto& m : c.methods) seen |= m.name == "toy-cofactors";
    EXPECT_TRUE(seen) << c.name;
  }
  Json j;
  fuzz::fuzz_json(j, r);
  EXPECT_NE(j.str().find("\"toy-cofactors\""), std::string::npos);
}

TEST(ToyMethod, AppearsInTheReportByItsTags) {
  toy();
  const auto dir = std::filesystem::temp_directory_path() / ("fcv-toy-report-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ReportOptions ro;
  ro.out_dir = dir.string();
  ro.progress = false;
  ro.timing = false;
  ro.oracle_sample = 200;
  ro.peer_sample = 0;
  ro.fuzz_count = 2;
  ro.fuzz_count_3d = 0;
  const std::string md = run_report({object("hexagon", 16), object("rectangle-tilted", 16)}, {}, ro);
  // a column of Tables 4.1 and 4.2 (a faithful float method of no thesis family), a row of "Faults in detail"
  EXPECT_NE(md.find("`toy-cofactors`/`findints` (%)"), std::string::npos);
  EXPECT_NE(md.find("| hexagon | `toy-cofactors` |"), std::string::npos);
  EXPECT_NE(md.find(" `toy-cofactors` |"), std::string::npos);
  std::ifstream js((dir / "report.json").string());
  std::stringstream ss;
  ss << js.rdbuf();
  EXPECT_NE(ss.str().find("\"name\":\"toy-cofactors\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
