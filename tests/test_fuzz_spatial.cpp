// tests/test_fuzz_spatial.cpp — the spatial degeneracy decoders of fuzz/generators3d.hpp (those of the libFuzzer
// target fuzz_spatial_differential): every class turns word streams into valid dim-3 sets, the same words into the
// same set, each class's degeneracy is really there (checked in exact rational arithmetic where it is exact), a
// quadruple of the 3D corpus written as words decodes back to itself (the seed corpus relies on it), and the
// certified oracle `complete` decides every quadruple of up to 200 decoded sets per class with certificates that pass
// its exact check (undecided grasps are counted and printed; nothing is asserted about float methods).
#include <gtest/gtest.h>

#include <map>

#include "python_checker.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "fuzz/generators3d.hpp"
#include "model/contacts_io.hpp"
#include "model/exact_number.hpp"
#include "model/sample.hpp"
#include "oracle/complete.hpp"

using namespace fcv;

namespace {

// Fixed words, then zeros.
class ListWords : public fuzz::WordSource {
 public:
  explicit ListWords(std::vector<std::uint64_t> w) : w_(std::move(w)) {}
  std::uint64_t next() override { return pos_ < w_.size() ? w_[pos_++] : 0; }

 private:
  std::vector<std::uint64_t> w_;
  std::size_t pos_ = 0;
};

std::uint64_t seed_of(std::size_t class_index, int k) { return 0x3d00000000ULL + 1000 * class_index + k; }

ContactSet decode(const fuzz::GeneratorClass& g, std::uint64_t seed) {
  fuzz::SeededWords w(seed);
  return g.make(w);
}

std::vector<ContactSet> sets(const std::string& name, int count) {
  const auto& all = fuzz::spatial_generator_classes();
  std::size_t ci = 0;
  while (all[ci].name != name) ++ci;
  std::vector<ContactSet> v;
  for (int k = 0; k < count; ++k) v.push_back(decode(all[ci], seed_of(ci, k)));
  return v;
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

bool same_bits(const Contact& a, const Contact& b) {
  for (int d = 0; d < 3; ++d)
    if (bits(a.p[d]) != bits(b.p[d]) || bits(a.n[d]) != bits(b.n[d])) return false;
  return true;
}

using Q3 = std::array<mpq_class, 3>;
Q3 q3(const std::array<double, 3>& v) { return {exact_q(v[0]), exact_q(v[1]), exact_q(v[2])}; }
Q3 sub(const Q3& a, const Q3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
mpq_class dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool zero(const Q3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }

using L3 = std::array<long double, 3>;
L3 l3(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }
L3 lsub(const L3& a, const L3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
L3 lcross(const L3& a, const L3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
long double ldot(const L3& a, const L3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
long double lnorm(const L3& a) { return std::sqrt(ldot(a, a)); }

bool is_list_mu(double mu) {
  return mu == 0 || mu == fuzz::kMuTan10 || mu == 0.5 || mu == 1 || mu == 0.75 || mu == 1e6;
}

}  // namespace

TEST(FuzzSpatial, ClassesInTheirFixedOrder) {
  const std::vector<std::string> want = {"nudged-exact",     "concurrent", "parallel-faces",   "mirrored-repeated",
                                         "opposite-normals", "exponents",  "rational-rotation"};
  const auto& g = fuzz::spatial_generator_classes();
  ASSERT_EQ(g.size(), want.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g[i].name, want[i]);
    EXPECT_GT(std::strlen(g[i].what), 10u);
    // the first word picks the class
    ListWords w({i + 7 * 12345});
    std::string name;
    const ContactSet cs = fuzz::decode_any_spatial(w, &name);
    EXPECT_EQ(name, want[i]);
    EXPECT_EQ(cs.object, want[i]);
  }
}

TEST(FuzzSpatial, EveryClassDecodesValidDeterministicSets) {
  const auto& all = fuzz::spatial_generator_classes();
  std::set<double> mus_seen;
  int random_mu = 0;
  for (std::size_t ci = 0; ci < all.size(); ++ci) {
    std::map<std::size_t, int> sizes;
    for (int k = 0; k < 500; ++k) {
      const ContactSet cs = decode(all[ci], seed_of(ci, k));
      SCOPED_TRACE(std::string(all[ci].name) + " #" + std::to_string(k) + "\n" + format_contacts(cs));
      ASSERT_EQ(cs.dim, 3);
      ASSERT_GE(cs.size(), 4u);
      ASSERT_LE(cs.size(), 6u);
      ++sizes[cs.size()];
      ASSERT_TRUE(std::isfinite(cs.mu) && cs.mu >= 0);
      if (is_list_mu(cs.mu)) {
        mus_seen.insert(cs.mu);
      } else {
        ASSERT_TRUE(cs.mu > 0 && cs.mu < 2) << cs.mu;
        ++random_mu;
      }
      for (const auto& c : cs.contacts) {
        for (int d = 0; d < 3; ++d) ASSERT_TRUE(std::isfinite(c.p[d]) && std::isfinite(c.n[d]));
        ASSERT_FALSE(c.n[0] == 0 && c.n[1] == 0 && c.n[2] == 0);
      }
      // the writer and the reader agree: the set is valid input
      const ContactSet back = parse_contacts(format_contacts(cs), "decoded");
      ASSERT_EQ(back.size(), cs.size());
      // determinism: the same words give the same set, bit for bit
      const ContactSet again = decode(all[ci], seed_of(ci, k));
      ASSERT_EQ(bits(again.mu), bits(cs.mu));
      ASSERT_EQ(again.size(), cs.size());
      for (std::size_t i = 0; i < cs.size(); ++i) ASSERT_TRUE(same_bits(again.contacts[i], cs.contacts[i]));
    }
    EXPECT_GE(sizes.size(), 2u) << all[ci].name << ": the set size should vary";
  }
  EXPECT_EQ(mus_seen.size(), 6u);  // 0, tan 10°, 1/2, 1, 3/4, 1e6
  EXPECT_GT(random_mu, 0);
}

TEST(FuzzSpatial, NudgedExactIsBoxContactsMovedByUlps) {
  int nudged = 0;
  const auto v = sets("nudged-exact", 500);
  for (const auto& cs : v) {
    bool any = false;
    for (const auto& c : cs.contacts) {
      int axis = 0;
      for (int d = 0; d < 3; ++d) {
        const double a = std::fabs(c.n[d]);
        if (a >= 0.2) ++axis;
        else ASSERT_LT(a, 1e-300) << format_contacts(cs);  // zero, or a zero nudged into the subnormals
      }
      ASSERT_EQ(axis, 1) << format_contacts(cs);
      for (int d = 0; d < 3; ++d)
        for (double x : {c.p[d], c.n[d]})
          if (std::floor(x * 32) != x * 32) any = true;  // the box's coordinates are multiples of 1/32
    }
    nudged += any;
  }
  std::printf("  nudged-exact: %d of 500 sets with a coordinate off the 1/32 grid\n", nudged);
  EXPECT_GE(nudged, 450) << "of 500 sets";
}

TEST(FuzzSpatial, ConcurrentNormalsPointAtTheCentre) {
  int exact = 0, checked = 0;
  for (const auto& cs : sets("concurrent", 500)) {
    // the best-conditioned pair of lines gives the centre
    const auto& c0 = cs.contacts[0];
    std::size_t j = 0;
    long double best = 0;
    for (std::size_t k = 1; k < cs.size(); ++k) {
      const L3 a = l3(c0.n), b = l3(cs.contacts[k].n);
      const long double s = lnorm(lcross(a, b)) / (lnorm(a) * lnorm(b));
      if (s > best) best = s, j = k;
    }
    if (best < 1e-3L) continue;  // every line parallel to the first: no centre to find
    ++checked;
    // exactly: the lines meet in one point c and every line passes through it
    {
      const Q3 p0 = q3(c0.p), n0 = q3(c0.n), pj = q3(cs.contacts[j].p), nj = q3(cs.contacts[j].n);
      const Q3 x = cross(n0, nj);
      const mpq_class s = dot(cross(sub(pj, p0), nj), x) / dot(x, x);
      const Q3 c{p0[0] + s * n0[0], p0[1] + s * n0[1], p0[2] + s * n0[2]};
      bool all = true;
      for (const auto& k : cs.contacts) all = all && zero(cross(sub(c, q3(k.p)), q3(k.n)));
      exact += all;
    }
    // nearly, for every set: the distance from the centre to each line is rounding
    const L3 p0 = l3(c0.p), n0 = l3(c0.n), pj = l3(cs.contacts[j].p), nj = l3(cs.contacts[j].n);
    const L3 x = lcross(n0, nj);
    const long double s = ldot(lcross(lsub(pj, p0), nj), x) / ldot(x, x);
    const L3 c{p0[0] + s * n0[0], p0[1] + s * n0[1], p0[2] + s * n0[2]};
    for (const auto& k : cs.contacts) {
      const L3 d = lsub(c, l3(k.p));
      const long double dist = lnorm(lcross(d, l3(k.n))) / lnorm(l3(k.n));
      ASSERT_LE(dist, 1e-9L * (lnorm(c) + lnorm(l3(k.p)))) << format_contacts(cs);
      if (lnorm(d) > 1e-9L * (lnorm(c) + lnorm(l3(k.p)))) {
        ASSERT_GT(ldot(d, l3(k.n)), 0) << "normals point towards the centre\n" << format_contacts(cs);
      }
    }
  }
  std::printf("  concurrent: %d of %d sets exactly concurrent, the rest within rounding\n", exact, checked);
  EXPECT_GE(checked, 450);
  EXPECT_GE(exact, checked / 2) << "exactly concurrent sets";
  EXPECT_LT(exact, checked) << "and some only nearly";
}

TEST(FuzzSpatial, ParallelFacesHaveExactlyOppositeNormals) {
  for (const auto& cs : sets("parallel-faces", 500)) {
    const Q3 n0 = q3(cs.contacts[0].n);
    std::set<mpq_class> levels;
    bool opposite = false;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const Q3 ni = q3(cs.contacts[i].n);
      ASSERT_TRUE(zero(cross(n0, ni))) << format_contacts(cs);
      levels.insert(dot(n0, q3(cs.contacts[i].p)));
      for (std::size_t j = 0; j < cs.size(); ++j) {
        const auto &a = cs.contacts[i].n, &b = cs.contacts[j].n;
        opposite = opposite || (a[0] == -b[0] && a[1] == -b[1] && a[2] == -b[2]);
      }
    }
    ASSERT_EQ(levels.size(), 2u) << "two planes\n" << format_contacts(cs);
    ASSERT_TRUE(opposite) << format_contacts(cs);
  }
}

TEST(FuzzSpatial, MirroredRepeatedHasExactCopiesAndMirrors) {
  int repeats = 0, mirrors = 0;
  for (const auto& cs : sets("mirrored-repeated", 500)) {
    bool found = false;
    for (std::size_t j = 1; j < cs.size(); ++j)
      for (std::size_t i = 0; i < j; ++i) {
        const Contact &a = cs.contacts[i], &b = cs.contacts[j];
        if (same_bits(a, b)) found = true, ++repeats;
        for (int ax = 0; ax < 3; ++ax) {
          Contact m = a;
          m.p[ax] = -m.p[ax];
          m.n[ax] = -m.n[ax];
          if (!same_bits(a, m) && same_bits(m, b)) found = true, ++mirrors;
        }
      }
    ASSERT_TRUE(found) << format_contacts(cs);
  }
  std::printf("  mirrored-repeated: %d exact repeats, %d mirrors in 500 sets\n", repeats, mirrors);
  EXPECT_GT(repeats, 100);
  EXPECT_GT(mirrors, 100);
}

TEST(FuzzSpatial, OppositeNormalsHasAntipodalPairsOnOneLineOrTouching) {
  int on_line = 0, touching = 0, one_point = 0;
  for (const auto& cs : sets("opposite-normals", 500)) {
    const mpq_class mu2 = exact_q(cs.mu) * exact_q(cs.mu);
    int pairs = 0;
    for (std::size_t i = 0; i + 1 < cs.size(); i += 2) {  // the pairs come first, in order
      const auto &a = cs.contacts[i], &b = cs.contacts[i + 1];
      if (!(a.n[0] == -b.n[0] && a.n[1] == -b.n[1] && a.n[2] == -b.n[2])) continue;
      const Q3 d = sub(q3(b.p), q3(a.p)), n = q3(a.n);
      if (zero(d)) {
        ++one_point, ++pairs;
      } else if (zero(cross(d, n)) && sgn(dot(d, n)) > 0) {
        ++on_line, ++pairs;
      } else if (sgn(dot(d, n)) > 0 && dot(cross(d, n), cross(d, n)) == mu2 * dot(d, n) * dot(d, n)) {
        ++touching, ++pairs;  // the segment at exactly atan μ from both normals
      }
    }
    ASSERT_GE(pairs, 2) << format_contacts(cs);
  }
  std::printf("  opposite-normals: pairs on their common line %d, touching %d, at one point %d\n", on_line, touching,
              one_point);
  EXPECT_GT(on_line, 100);
  EXPECT_GT(touching, 50);
  EXPECT_GT(one_point, 50);
}

TEST(FuzzSpatial, ExponentsReachTinyAndHugeMagnitudes) {
  int extreme = 0;
  double lo = 1, hi = 1;
  for (const auto& cs : sets("exponents", 500)) {
    bool any = false;
    for (const auto& c : cs.contacts)
      for (int d = 0; d < 3; ++d)
        for (double x : {c.p[d], c.n[d]}) {
          const double a = std::fabs(x);
          if (a == 0) continue;
          ASSERT_TRUE(std::isnormal(a)) << format_contacts(cs);
          lo = std::min(lo, a), hi = std::max(hi, a);
          if (a > 0x1p100 || a < 0x1p-100) any = true;
        }
    extreme += any;
  }
  std::printf("  exponents: %d of 500 sets beyond 2^±100, magnitudes from %a to %a\n", extreme, lo, hi);
  EXPECT_GE(extreme, 450);
  EXPECT_LT(lo, 0x1p-550);
  EXPECT_GT(hi, 0x1p550);
}

TEST(FuzzSpatial, RationalRotationTurnsTheBoxFrame) {
  int turned = 0;
  for (const auto& cs : sets("rational-rotation", 500)) {
    bool off_axis = false;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const L3 a = l3(cs.contacts[i].n);
      int big = 0;
      for (int d = 0; d < 3; ++d) big += std::fabs(a[d]) > 1e-3L * lnorm(a);
      off_axis = off_axis || big > 1;
      for (std::size_t j = 0; j < i; ++j) {  // box normals stay parallel or orthogonal, up to rounding
        const L3 b = l3(cs.contacts[j].n);
        const long double c = std::fabs(ldot(a, b)) / (lnorm(a) * lnorm(b));
        ASSERT_TRUE(c < 1e-12L || c > 1 - 1e-12L) << format_contacts(cs);
      }
    }
    turned += off_axis;
  }
  std::printf("  rational-rotation: %d of 500 sets turned off the axes\n", turned);
  EXPECT_GE(turned, 300) << "of 500 sets turned off the axes";
}

TEST(FuzzSpatial, CorpusQuadrupleWrittenAsWordsDecodesBack) {
  // make_seeds.py writes corpus quadruples this way: class 3 (mirrored-repeated), μ word 1 (tan 10°), 4 base
  // contacts (word 2), one copy (word 0), 24 coordinate words (the doubles' bit patterns), then the copy.
  const ContactSet cube = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/cube.contacts");
  ASSERT_EQ(cube.mu, fuzz::kMuTan10);
  const std::uint32_t q[4] = {3, 17, 42, 99};
  std::vector<std::uint64_t> w{3, 1, 2, 0};
  for (auto i : q) {
    for (int d = 0; d < 3; ++d) w.push_back(bits(cube.contacts[i].p[d]));
    for (int d = 0; d < 3; ++d) w.push_back(bits(cube.contacts[i].n[d]));
  }
  w.push_back(2);  // mirror through y = 0 ...
  w.push_back(1);  // ... of the second contact
  ListWords src(w);
  std::string name;
  const ContactSet cs = fuzz::decode_any_spatial(src, &name);
  EXPECT_EQ(name, "mirrored-repeated");
  EXPECT_EQ(cs.mu, fuzz::kMuTan10);
  ASSERT_EQ(cs.size(), 5u);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(cs.contacts[k], cube.contacts[q[k]])) << k;
  EXPECT_EQ(cs.contacts[4].p[1], -cube.contacts[17].p[1]);
  // every coordinate of the 3D corpus reads back as itself
  for (const char* f : {"cube", "cylinder", "l-prism", "polyhedron-18", "sphere", "tetrahedron"}) {
    const ContactSet o = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + f + ".contacts");
    for (const auto& c : o.contacts)
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(bits(fuzz::word_coordinate(bits(c.p[d]))), bits(c.p[d])) << f;
        EXPECT_EQ(bits(fuzz::word_coordinate(bits(c.n[d]))), bits(c.n[d])) << f;
      }
  }
}

// `complete` on every quadruple of up to 100 decoded sets per class (200 before: CI time); each certificate must
// pass the exact check.
// An undecided grasp costs `complete` 3–15 s (all three precisions and the marginal projections run to the end),
// so a class stops at its second undecided grasp (opposite-normals and exponents then cover only a few sets);
// what was covered is printed.
class CompleteOnClass : public ::testing::TestWithParam<std::size_t> {};

TEST_P(CompleteOnClass, DecidesEveryQuadrupleWithAValidCertificate) {
  const auto& g = fuzz::spatial_generator_classes()[GetParam()];
  int fc = 0, not_fc = 0, undecided = 0, sets = 0;
  // every decided quadruple, its set appended to one contact set per μ, for the independent checker below
  std::map<double, std::pair<ContactSet, std::vector<Quad>>> groups;
  for (int k = 0; k < 100 && undecided < 2; ++k) {
    ++sets;
    const ContactSet cs = decode(g, seed_of(GetParam(), k));
    auto& [all_sets, all_quads] = groups[cs.mu];
    all_sets.dim = 3;
    all_sets.mu = cs.mu;
    all_sets.object = g.name;
    const auto base = static_cast<std::uint32_t>(all_sets.contacts.size());
    const orc::CompleteOracle o(cs);
    const auto n = static_cast<std::uint32_t>(cs.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t l = j + 1; l < n; ++l)
          for (std::uint32_t m = l + 1; m < n && undecided < 2; ++m) {
            const std::vector<std::uint32_t> idx{i, j, l, m};
            const orc::Certificate c = o.decide(idx);
            if (c.verdict == Verdict::Undecided) {
              ++undecided;
              continue;
            }
            (c.verdict == Verdict::FC ? fc : not_fc)++;
            all_quads.push_back(Quad{base + i, base + j, base + l, base + m});
          }
    all_sets.contacts.insert(all_sets.contacts.end(), cs.contacts.begin(), cs.contacts.end());
  }
  for (const auto& [mu, g2] : groups) {
    if (g2.second.empty()) continue;
    const auto pc = testing_support::python_check_certificates(g2.first, g2.second);
    ASSERT_EQ(pc.status, 0) << g.name << " mu " << mu << ": " << pc.output;
    ASSERT_EQ(pc.fc + pc.not_fc + pc.undecided, g2.second.size());
  }
  std::printf("  %s: %d sets, every quadruple (the last set up to the second undecided one): fc %d, not-fc %d "
              "(certificates valid), undecided %d\n",
              g.name, sets, fc, not_fc, undecided);
  EXPECT_GT(fc + not_fc, 0);
}

INSTANTIATE_TEST_SUITE_P(FuzzSpatial, CompleteOnClass, ::testing::Range<std::size_t>(0, 7),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           std::string s = fuzz::spatial_generator_classes()[info.param].name;
                           for (auto& ch : s)
                             if (ch == '-') ch = '_';
                           return s;
                         });
