// tests/test_contacts_io.cpp — the contacts-file reader and writer (docs/formats.md): valid files, every defect with
// its line, %a round trips against the stored corpus, and a mutation campaign: the reader never crashes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "harness/embedded_corpus.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {
const char* kValid =
    "# a comment\n"
    "fcv-contacts 1\n"
    "object test_1.a-b   # trailing comment\n"
    "\n"
    "dim 2\n"
    "mu 0\n"
    "count 4\n"
    "0x1.8p-1 -0x1.bb67ae8584caap-1 0x0p+0 0x1p+0\n"
    "0.1 -2 1e-3 -0\n"
    "\t1  2   3 4 \r\n"
    "-0x1p-1074 0x1.fffffffffffffp+1023 -1 0\n";

struct Defect {
  std::string text;
  long line;
  const char* message;  // substring of the message
};

void expect_defect(const Defect& d) {
  try {
    parse_contacts(d.text, "f.contacts");
    ADD_FAILURE() << "accepted: " << d.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.contacts");
    EXPECT_EQ(e.line(), d.line) << d.text << " -> " << e.message();
    EXPECT_NE(e.message().find(d.message), std::string::npos) << "message: " << e.message();
    EXPECT_EQ(e.message().find('\n'), std::string::npos);
  }
}

const std::string kHead = "fcv-contacts 1\nobject o\ndim 2\nmu 0\ncount 4\n";
const std::string kRows = "0 0 1 0\n0 0 0 1\n0 0 -1 0\n0 0 0 -1\n";
}  // namespace

TEST(ContactsIO, ParsesValidFile) {
  ContactSet cs = parse_contacts(kValid, "v.contacts");
  EXPECT_EQ(cs.object, "test_1.a-b");
  EXPECT_EQ(cs.dim, 2);
  EXPECT_EQ(cs.mu, 0.0);
  ASSERT_EQ(cs.size(), 4u);
  EXPECT_EQ(cs.contacts[0].p[0], 0.75);
  EXPECT_EQ(cs.contacts[0].p[1], -0x1.bb67ae8584caap-1);
  EXPECT_EQ(cs.contacts[1].p[0], 0.1);  // decimal read with correct rounding, the same double as the literal
  EXPECT_EQ(cs.contacts[1].n[0], 1e-3);
  EXPECT_TRUE(std::signbit(cs.contacts[1].n[1]));
  EXPECT_EQ(cs.contacts[2].n[1], 4.0);
  EXPECT_EQ(cs.contacts[3].p[0], -0x1p-1074);  // subnormal, exact
  EXPECT_EQ(cs.contacts[3].p[1], 0x1.fffffffffffffp+1023);
}

TEST(ContactsIO, ParsesDim3) {
  ContactSet cs = parse_contacts(
      "fcv-contacts 1\nobject s\ndim 3\nmu 0x1.6ac7a4ac6d2e9p-3\ncount 4\n"
      "0 0 1 0 0 -1\n0 1 0 0 -1 0\n1 0 0 -1 0 0\n0 0 -1 0 0 1\n",
      "s");
  EXPECT_EQ(cs.dim, 3);
  EXPECT_EQ(cs.mu, 0x1.6ac7a4ac6d2e9p-3);
  EXPECT_EQ(cs.contacts[2].n[0], -1.0);
  EXPECT_EQ(cs.contacts[0].n[2], -1.0);
}

TEST(ContactsIO, EveryDefectGivesItsLine) {
  const std::vector<Defect> defects = {
      {"", 1, "missing 'fcv-contacts 1'"},
      {"fcv-contactz 1\n", 1, "unknown header"},
      {"hello\n", 1, "unknown header"},
      {"fcv-contacts 2\n", 1, "unsupported format version"},
      {"fcv-contacts 1\nname o\n", 2, "expected 'object NAME'"},
      {"fcv-contacts 1\nobject a/b\n", 2, "bad object name"},
      {"fcv-contacts 1\nobject a b\n", 2, "exactly one name"},
      {"fcv-contacts 1\nobject o\ndim 4\n", 3, "dim must be 2 or 3"},
      {"fcv-contacts 1\nobject o\ndim 2\nmu -1\n", 4, "mu must be >= 0"},
      {"fcv-contacts 1\nobject o\ndim 2\nmu nan\n", 4, "bad number"},
      {"fcv-contacts 1\nobject o\ndim 2\nmu 0\ncount 3\n", 5, "at least 4 contacts"},
      {"fcv-contacts 1\nobject o\ndim 2\nmu 0\ncount x\n", 5, "bad count"},
      {"fcv-contacts 1\nobject o\ndim 2\nmu 0\ncount -4\n", 5, "bad count"},
      {"fcv-contacts 1\nobject o\ndim 2\nmu 0\n", 4, "missing 'count'"},
      {kHead + "0 0 1\n", 6, "has 3 numbers, dim 2 needs 4"},
      {kHead + "0 0 1 0 5\n", 6, "has 5 numbers"},
      {kHead + "0 0 1 0x\n", 6, "bad number"},
      {kHead + "0 0 1 1.0.0\n", 6, "bad number"},
      {kHead + "0 0 1 nan\n", 6, "bad number"},
      {kHead + "0 0 1 NAN\n", 6, "bad number"},
      {kHead + "0 0 1 inf\n", 6, "bad number"},
      {kHead + "0 0 1 -infinity\n", 6, "bad number"},
      {kHead + "0 0 1 1e400\n", 6, "out of range"},
      {kHead + "0 0 1 0x1p1024\n", 6, "out of range"},
      {kHead + "1 2 0 0\n", 6, "zero normal"},
      {kHead + "1 2 -0 0x0p+0\n", 6, "zero normal"},
      {kHead + "0 0 1 0\n0 0 0 1\n0 0 -1 0\n", 5, "count says 4 contacts, file has 3"},
      {kHead + kRows + "0 0 1 1\n", 10, "more contact lines than count"},
      {"fcv-contacts 1\nobject o\ndim 3\nmu 0\ncount 4\n0 0 1 0\n", 6, "dim 3 needs 6"},
      {"fcv-contacts 1\nobject o\ndim 3\nmu 0\ncount 4\n0 0 0 0 0 0\n", 6, "zero normal"},
  };
  for (const auto& d : defects) expect_defect(d);
  // NUL byte inside a line
  std::string nul = kHead + "0 0 1 0\n0 0";
  nul += '\0';
  nul += " 1\n";
  try {
    parse_contacts(nul, "f");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
  }
}

TEST(ContactsIO, MissingFileIsInputError) {
  EXPECT_THROW(read_contacts_file("/nonexistent/x.contacts"), InputError);
}

TEST(ContactsIO, HexfloatIsGlibcPercentA) {
  EXPECT_EQ(hexfloat(0.75), "0x1.8p-1");
  EXPECT_EQ(hexfloat(1.0), "0x1p+0");
  EXPECT_EQ(hexfloat(0.0), "0x0p+0");
  EXPECT_EQ(hexfloat(-0.0), "-0x0p+0");
  EXPECT_EQ(hexfloat(-0x1.bb67ae8584caap-1), "-0x1.bb67ae8584caap-1");
}

TEST(ContactsIO, WriterRoundTripsExactly) {
  SplitMix64 rng(7);
  ContactSet cs;
  cs.object = "rt";
  for (int i = 0; i < 500; ++i) {
    Contact c;
    for (int k = 0; k < 2; ++k) {
      std::uint64_t bits = rng.next();
      double x;
      std::memcpy(&x, &bits, sizeof x);
      if (!std::isfinite(x)) x = 1.5;
      c.p[k] = x;
      c.n[k] = (k == 0) ? rng.unit() - 0.5 : 1.0;
    }
    cs.contacts.push_back(c);
  }
  const std::string text = format_contacts(cs, "comment line");
  ContactSet back = parse_contacts(text, "rt");
  ASSERT_EQ(back.size(), cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(std::memcmp(&back.contacts[i].p[k], &cs.contacts[i].p[k], sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&back.contacts[i].n[k], &cs.contacts[i].n[k], sizeof(double)), 0);
    }
  EXPECT_EQ(format_contacts(back, "comment line"), text);
}

// The stored corpus was written by scripts/gen_corpus_2d.py's %a emulation: the C++ writer (real %a) must produce
// the same bytes for every non-comment line.
TEST(ContactsIO, CorpusFilesAreCanonicalPercentA) {
  const auto objects = embedded_objects();
  ASSERT_EQ(objects.size(), 10u);
  for (const auto& cs : objects) {
    std::ifstream f(std::string(FCV_SOURCE_DIR) + "/" + cs.file, std::ios::binary);
    ASSERT_TRUE(f) << cs.file;
    std::stringstream ss;
    ss << f.rdbuf();
    std::string body;
    std::istringstream lines(ss.str());
    std::string l;
    while (std::getline(lines, l))
      if (!l.empty() && l[0] != '#') body += l + "\n";
    EXPECT_EQ(format_contacts(cs), body) << cs.file;
    EXPECT_EQ(cs.size(), 200u);
  }
}

// Mutations of a valid file and raw random bytes: either a parse or an InputError with a sane line, nothing else.
TEST(ContactsIO, NeverCrashesOnMutatedOrRandomBytes) {
  const std::string base = kValid;
  SplitMix64 rng(2026);
  int accepted = 0, rejected = 0;
  for (int it = 0; it < 30000; ++it) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng.below(4));
    for (int e = 0; e < edits; ++e) {
      const std::uint32_t kind = rng.below(4);
      const std::uint32_t pos = s.empty() ? 0 : rng.below(static_cast<std::uint32_t>(s.size()));
      if (kind == 0 && !s.empty()) s[pos] = static_cast<char>(rng.below(256));
      else if (kind == 1) s.insert(s.begin() + pos, static_cast<char>(rng.below(256)));
      else if (kind == 2 && !s.empty()) s.erase(s.begin() + pos);
      else s.resize(pos);
    }
    if (it % 10 == 0) {  // pure noise
      s.resize(rng.below(300));
      for (auto& c : s) c = static_cast<char>(rng.below(256));
    }
    const long lines = 1 + static_cast<long>(std::count(s.begin(), s.end(), '\n'));
    try {
      ContactSet cs = parse_contacts(s, "m");
      EXPECT_GE(cs.size(), 4u);
      ++accepted;
    } catch (const InputError& e) {
      EXPECT_GE(e.line(), 1);
      EXPECT_LE(e.line(), lines);
      EXPECT_FALSE(e.message().empty());
      ++rejected;
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
}
