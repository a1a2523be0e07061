// tests/test_ponce.cpp — seed 004's methods (docs/ponce.md): the three Lemma 1 readings against the planar judge,
// Def. 6's float, exact and oracle tiers against each other and against the inclusion of the cones, the concurrent
// tests and Prop. 1 against `complete` by their contract, their certificates through the independent Python checker,
// and the Dantzig simplex on small programs with known answers. Every assertion compares independent computations.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "algo/dantzig_simplex.hpp"
#include "exact/ponce.hpp"
#include "harness/compare.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "model/exact_number.hpp"
#include "model/sample.hpp"
#include "oracle/complete.hpp"

namespace fcv {
namespace {

std::vector<Verdict> run(const std::string& name, const ContactSet& cs, const std::vector<Quad>& qs) {
  const Method* m = find_method(name);
  EXPECT_NE(m, nullptr) << name;
  std::vector<Verdict> v;
  if (m) m->decide(cs, qs, v);
  return v;
}

std::vector<Quad> sample_quads(std::size_t n, std::size_t k, std::uint64_t seed) {
  std::vector<Quad> out;
  SplitMix64 g(seed);
  while (out.size() < k) {
    Quad q;
    std::uint32_t a[4];
    for (auto& x : a) x = static_cast<std::uint32_t>(g.next() % n);
    std::sort(a, a + 4);
    if (a[0] == a[1] || a[1] == a[2] || a[2] == a[3]) continue;
    q = {a[0], a[1], a[2], a[3]};
    out.push_back(q);
  }
  return out;
}

ContactSet corpus3d(const std::string& obj) {
  return read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts");
}

// Four contacts at the face centres of the regular tetrahedron, normals towards its centre: the lines of action meet
// at the centre, so with friction small enough to θ-span the grasp is a concurrent force-closure grasp.
ContactSet tetra_centres(double mu) {
  ContactSet cs;
  cs.dim = 3;
  cs.mu = mu;
  cs.object = "tetra-centres";
  const double v[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const int f[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for (const auto& t : f) {
    Contact c;
    for (int d = 0; d < 3; ++d) {
      c.p[d] = (v[t[0]][d] + v[t[1]][d] + v[t[2]][d]) / 6.0;
      c.n[d] = -c.p[d];
    }
    cs.contacts.push_back(c);
  }
  return cs;
}

TEST(PonceLemma1, ExactReadingsEqualThePlanarJudgeOnEveryQuadruple) {
  for (const char* obj : {"hexagon", "rectangle-tilted", "circle"}) {
    const std::string path = std::string(FCV_SOURCE_DIR) + "/corpus/2d/" + obj + ".contacts";
    if (!std::filesystem::exists(path)) continue;
    ContactSet cs = read_contacts_file(path);
    if (cs.size() > 24) {  // 24 contacts spread over the boundary
      std::vector<Contact> sub;
      for (std::size_t i = 0; i < 24; ++i) sub.push_back(cs.contacts[i * cs.size() / 24]);
      cs.contacts = sub;
    }
    std::vector<Quad> qs;
    for (std::uint32_t l = 3; l < cs.size(); ++l)
      for (std::uint32_t k = 2; k < l; ++k)
        for (std::uint32_t j = 1; j < k; ++j)
          for (std::uint32_t i = 0; i < j; ++i) qs.push_back({i, j, k, l});
    const auto truth = run("exact", cs, qs);
    std::size_t fc = 0;
    for (auto v : truth) fc += v == Verdict::FC;
    for (const char* r : {"cofactors", "combination", "trihedron"}) {
      const auto e = run(std::string("ponce-lemma1-") + r + "-exact", cs, qs);
      ASSERT_EQ(e.size(), truth.size());
      for (std::size_t i = 0; i < qs.size(); ++i) ASSERT_EQ(e[i], truth[i]) << obj << " " << r << " quad " << i;
    }
    EXPECT_GT(fc, 0u) << obj;
  }
}

TEST(PonceLemma1, FloatReadingsAgreeExactlyOffDegenerateInput) {
  // a generic (random, non-degenerate) planar set: the three float readings answer as the exact ones
  ContactSet cs;
  cs.object = "random";
  SplitMix64 g(5);
  for (int i = 0; i < 16; ++i) {
    Contact c;
    const double a = 6.283185307179586 * static_cast<double>(g.next() >> 11) * 0x1p-53;
    c.p = {std::cos(a) * 1.3, std::sin(a) * 0.7, 0.0};
    c.n = {-std::cos(a + 0.3), -std::sin(a + 0.3), 0.0};
    cs.contacts.push_back(c);
  }
  const auto qs = sample_quads(cs.size(), 600, 3);
  const auto truth = run("exact", cs, qs);
  for (const char* r : {"cofactors", "combination", "trihedron"}) {
    const auto f = run(std::string("ponce-lemma1-") + r, cs, qs);
    for (std::size_t i = 0; i < qs.size(); ++i) EXPECT_EQ(f[i], truth[i]) << r << " quad " << i;
  }
}

// Lemma 1 on a solid's four contact normals: the three exact readings equal the independent exact LP (`lp-normals`,
// oracle/positive_span_lp.cpp) on sampled grasps of every 3D corpus object and on hand-built cases with a known
// answer, and both answers occur.
TEST(PonceLemma1, NormalReadingsEqualTheLpOracle) {
  auto check = [](const ContactSet& cs, const std::vector<Quad>& qs, std::size_t& spans) {
    const auto truth = run("lp-normals", cs, qs);
    for (auto v : truth) spans += v == Verdict::FC;
    for (const char* r : {"cofactors", "combination", "trihedron"}) {
      const auto e = run(std::string("ponce-lemma1-") + r + "-normals-exact", cs, qs);
      ASSERT_EQ(e.size(), truth.size());
      for (std::size_t i = 0; i < qs.size(); ++i) ASSERT_EQ(e[i], truth[i]) << cs.object << " " << r << " grasp " << i;
    }
  };
  std::size_t spans = 0, total = 0;
  for (const char* obj : {"tetrahedron", "cube", "polyhedron-18", "sphere", "cylinder", "l-prism"}) {
    const ContactSet cs = corpus3d(obj);
    const auto qs = sample_quads(cs.size(), 300, 17);
    check(cs, qs, spans);
    total += qs.size();
  }
  EXPECT_GT(spans, 0u);
  EXPECT_LT(spans, total);
  // the regular tetrahedron's inward face normals span; with one normal replaced by a second copy of another, or
  // by a combination of two others (three coplanar), they do not
  const ContactSet t = tetra_centres(0.0);
  std::size_t s = 0;
  check(t, {Quad{0, 1, 2, 3}}, s);
  EXPECT_EQ(s, 1u);
  ContactSet flat = t;
  flat.contacts[3].n = {t.contacts[0].n[0] + t.contacts[1].n[0], t.contacts[0].n[1] + t.contacts[1].n[1],
                        t.contacts[0].n[2] + t.contacts[1].n[2]};
  ContactSet twice = t;
  twice.contacts[3].n = t.contacts[2].n;
  s = 0;
  check(flat, {Quad{0, 1, 2, 3}}, s);
  check(twice, {Quad{0, 1, 2, 3}}, s);
  EXPECT_EQ(s, 0u);
}

TEST(PonceThetaSpan, TetrahedronCentresSpanForSmallFrictionOnly) {
  const std::vector<Quad> q0 = {{0, 1, 2, 3}};
  for (const char* r : {"inscribed-4", "circumscribed-4", "round"})
    for (const std::string tier : {"", "-exact", "-oracle"}) {
      const std::string name = std::string("ponce-thetaspan-") + r + tier;
      EXPECT_EQ(run(name, tetra_centres(0.2), q0)[0], Verdict::FC) << name;
      EXPECT_EQ(run(name, tetra_centres(0.5), q0)[0], Verdict::NotFC) << name;
    }
}

TEST(PonceThetaSpan, TiersAgreeAndLargerConesSpanLess) {
  for (const char* obj : {"polyhedron-18", "tetrahedron", "sphere"}) {
    ContactSet cs = corpus3d(obj);
    cs.mu = 0.05;  // small enough that some quadruples θ-span
    const auto qs = sample_quads(cs.size(), 300, 11);
    std::size_t spans = 0, decided = 0;
    for (const char* r : {"inscribed-4", "circumscribed-4", "round"}) {
      const auto f = run(std::string("ponce-thetaspan-") + r, cs, qs);
      const auto e = run(std::string("ponce-thetaspan-") + r + "-exact", cs, qs);
      const auto o = run(std::string("ponce-thetaspan-") + r + "-oracle", cs, qs);
      for (std::size_t i = 0; i < qs.size(); ++i) {
        if (o[i] == Verdict::Undecided || e[i] == Verdict::Failed) continue;
        ++decided;
        EXPECT_EQ(e[i], o[i]) << obj << " " << r << " quad " << i;
        spans += e[i] == Verdict::FC;
      }
    }
    EXPECT_GT(decided, 800u) << obj;
    EXPECT_GT(spans, 0u) << obj;
    // inscribed pyramid ⊂ round cone ⊂ circumscribed pyramid: a larger cone θ-spans only if the smaller one does
    const auto ins = run("ponce-thetaspan-inscribed-4-exact", cs, qs);
    const auto rnd = run("ponce-thetaspan-round-exact", cs, qs);
    const auto cir = run("ponce-thetaspan-circumscribed-4-exact", cs, qs);
    for (std::size_t i = 0; i < qs.size(); ++i) {
      if (cir[i] == Verdict::FC) { EXPECT_EQ(rnd[i], Verdict::FC) << obj << " quad " << i; }
      if (rnd[i] == Verdict::FC) { EXPECT_EQ(ins[i], Verdict::FC) << obj << " quad " << i; }
    }
  }
}

TEST(PonceThetaSpan, PropertyMethodsNeedTheirOwnOracle) {
  const ContactSet cs = tetra_centres(0.2);
  CompareOptions o;
  o.progress = false;
  EXPECT_THROW(compare(cs, {"ponce-thetaspan-round"}, o), std::invalid_argument);
  o.oracle = "ponce-thetaspan-round-oracle";
  EXPECT_NO_THROW(compare(cs, {"ponce-thetaspan-round", "ponce-thetaspan-round-exact"}, o));
  EXPECT_THROW(compare(cs, {"ponce-concurrent-open"}, o), std::invalid_argument);
}

// The certificates of the exact open test's FC claims, written as docs/formats.md §Certificates and re-verified by
// scripts/check_certificates.py (exact rationals in Python, no code shared).
int check_claims(const ContactSet& set, const std::vector<Quad>& qs, const std::string& method, std::size_t* claims) {
  const auto dir = std::filesystem::temp_directory_path() / ("fcv-ponce-" + std::to_string(::getpid()) + method);
  std::filesystem::create_directories(dir);
  ContactSet cs = set;
  cs.file = (dir / "set.contacts").string();
  write_contacts_file(cs.file, cs, "written by tests/test_ponce.cpp");
  const Method* m = find_method(method);
  CertifiedBatch cb;
  m->certify_claims(cs, qs, 0, true, cb);
  *claims = cb.certificates.size();
  std::ofstream out((dir / "certs.json").string());
  out << certificate_file_head(cs);
  for (std::size_t i = 0; i < cb.certificates.size(); ++i) out << (i ? ",\n" : "\n") << cb.certificates[i];
  out << certificate_file_tail();
  out.close();
  const std::string src = FCV_SOURCE_DIR;
  const std::string cmd = src + "/.venv/bin/python " + src + "/scripts/check_certificates.py " +
                          (dir / "certs.json").string() + " --contacts " + cs.file + " --quiet > " +
                          (dir / "out.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in((dir / "out.txt").string());
  const std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove_all(dir);
  const int st = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  EXPECT_EQ(st, 0) << said;
  return st;
}

TEST(PonceConcurrent, TetrahedronCentresAreConcurrentFCWithACheckedCertificate) {
  const ContactSet cs = tetra_centres(0.2);
  const std::vector<Quad> q0 = {{0, 1, 2, 3}};
  for (const char* name : {"ponce-concurrent-closed", "ponce-concurrent-open", "ponce-concurrent-closed-glpk",
                           "ponce-concurrent-open-glpk", "ponce-concurrent-closed-exact", "ponce-concurrent-open-exact",
                           "ponce-prop1-inscribed-4", "ponce-prop1-inscribed-4-exact", "complete"})
    EXPECT_EQ(run(name, cs, q0)[0], Verdict::FC) << name;
  std::size_t claims = 0;
  check_claims(cs, q0, "ponce-concurrent-open-exact", &claims);
  EXPECT_EQ(claims, 1u);
}

TEST(PonceConcurrent, SufficientTestsAreSoundWithFrictionAndTheirCertificatesCheck) {
  // concurrent grasps need lines of action through one point: contacts on a sphere with normals to its centre, and
  // the same contacts moved off a little, so both answers occur
  ContactSet cs;
  cs.dim = 3;
  cs.mu = 0.2;
  cs.object = "sphere-centred";
  SplitMix64 g(9);
  for (int i = 0; i < 14; ++i) {
    double p[3], l = 0;
    for (auto& x : p) x = static_cast<double>(g.next() >> 11) * 0x1p-52 - 1.0, l += x * x;
    l = std::sqrt(l);
    Contact c;
    for (int d = 0; d < 3; ++d) c.p[d] = p[d] / l, c.n[d] = -p[d] / l + (i % 3 == 0 ? 0.05 * (d - 1) : 0.0);
    cs.contacts.push_back(c);
  }
  const auto qs = sample_quads(cs.size(), 400, 2);
  const auto truth = run("complete", cs, qs);
  std::size_t claims_total = 0;
  for (const char* name : {"ponce-concurrent-open-exact", "ponce-prop1-inscribed-4-exact"}) {
    const auto v = run(name, cs, qs);
    for (std::size_t i = 0; i < qs.size(); ++i)
      if (v[i] == Verdict::FC) { EXPECT_EQ(truth[i], Verdict::FC) << name << " quad " << i; }
  }
  for (const char* name : {"ponce-concurrent-open-exact", "ponce-prop1-inscribed-4-exact"}) {
    std::size_t claims = 0;
    check_claims(cs, qs, name, &claims);
    EXPECT_GT(claims, 0u) << name;
    claims_total += claims;
  }
  EXPECT_GT(claims_total, 0u);
}

TEST(PonceConcurrent, ClosedReadingClaimsFrictionlessGraspsTheOpenOneDoesNot) {
  // μ = 0: the pyramids collapse to their normals, every constraint (2) reads 0 ≥ 0, and the closed reading claims a
  // four-finger frictionless grasp, never FC in 3D (complete: not FC): the algorithmic fault the fuzz classes show.
  const ContactSet cs = tetra_centres(0.0);
  const std::vector<Quad> q0 = {{0, 1, 2, 3}};
  EXPECT_EQ(run("complete", cs, q0)[0], Verdict::NotFC);
  EXPECT_EQ(run("ponce-concurrent-closed-exact", cs, q0)[0], Verdict::FC);
  EXPECT_EQ(run("ponce-concurrent-open-exact", cs, q0)[0], Verdict::NotFC);
}

TEST(DantzigSimplex, KnownOptimaInfeasibleAndUnbounded) {
  using namespace ponce;
  // max 3x + 2y, x + y ≤ 4, x + 3y ≤ 6, x ≤ 3: optimum 11 at (3, 1)
  auto r = dantzig_simplex({3, 2}, {{{1, 1}, RowKind::LE, 4}, {{1, 3}, RowKind::LE, 6}, {{1, 0}, RowKind::LE, 3}});
  ASSERT_EQ(r.status, LpStatus::Optimal);
  EXPECT_NEAR(r.value, 11.0, 1e-12);
  EXPECT_NEAR(r.x[0], 3.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  // x + y ≥ 2 and x + y ≤ 1: infeasible
  r = dantzig_simplex({1, 1}, {{{1, 1}, RowKind::GE, 2}, {{1, 1}, RowKind::LE, 1}});
  EXPECT_EQ(r.status, LpStatus::Infeasible);
  // max x with x − y ≤ 1: unbounded
  r = dantzig_simplex({1, 0}, {{{1, -1}, RowKind::LE, 1}});
  EXPECT_EQ(r.status, LpStatus::Unbounded);
  // an equality and a ≥ row: min x + y (max −x − y) with x + 2y = 4, x ≥ 1 → (1, 1.5), value −2.5
  r = dantzig_simplex({-1, -1}, {{{1, 2}, RowKind::EQ, 4}, {{1, 0}, RowKind::GE, 1}});
  ASSERT_EQ(r.status, LpStatus::Optimal);
  EXPECT_NEAR(r.value, -2.5, 1e-12);
}

}  // namespace
}  // namespace fcv
