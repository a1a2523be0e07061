// fuzz/shrink.cpp — see shrink.hpp.
#include "fuzz/shrink.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/compare.hpp"
#include "model/contacts_io.hpp"

namespace fcv::fuzz {

namespace {
const Quad kQ{0, 1, 2, 3};

bool disagrees(const ContactSet& four, const Method& m) {
  for (const auto& c : four.contacts)
    if (c.n[0] == 0 && c.n[1] == 0) return false;  // not a valid contact set
  return m.decide(four, kQ) != find_method("exact")->decide(four, kQ);
}

// candidates simpler than x, simplest first
std::vector<double> simpler(double x) {
  std::vector<double> c = {0.0, 1.0, -1.0};
  if (x != 0 && std::isfinite(x)) {
    int e;
    std::frexp(x, &e);
    c.push_back(std::copysign(std::ldexp(1.0, e - 1), x));  // the power of two just below |x|
    for (int bits = 1; bits < 53; ++bits) {                    // x rounded to `bits` mantissa bits
      const double scale = std::ldexp(1.0, bits - e);
      c.push_back(std::nearbyint(x * scale) / scale);
    }
  }
  return c;
}

// How complicated a double is: significant mantissa bits first, then the size of the exponent, then the sign.
// Only strictly simpler candidates are accepted, so shrinking terminates.
std::uint64_t cost(double x) {
  if (x == 0) return 0;
  int e;
  const double m = std::frexp(std::fabs(x), &e);  // m in [0.5, 1)
  std::uint64_t mant = static_cast<std::uint64_t>(std::ldexp(m, 53));
  int bits = 53;
  while (bits > 1 && (mant & 1) == 0) mant >>= 1, --bits;
  return static_cast<std::uint64_t>(bits) * 8192 + static_cast<std::uint64_t>(std::abs(e - 1)) * 2 + (x < 0 ? 1 : 0);
}

double* coord(ContactSet& s, int idx) {
  Contact& c = s.contacts[static_cast<std::size_t>(idx / 4)];
  const int k = idx % 4;
  return k < 2 ? &c.p[static_cast<std::size_t>(k)] : &c.n[static_cast<std::size_t>(k - 2)];
}
}  // namespace

ShrinkResult shrink(const ContactSet& cs, const Method& m) {
  // 1. the fewest contacts: the first disagreeing quadruple
  CompareOptions co;
  co.progress = false;
  co.max_examples = 1;
  const CompareResult r = compare(cs, {m.name}, co);
  if (r.methods[0].examples.empty())
    throw std::invalid_argument("method '" + m.name + "' agrees with exact on every quadruple of " + cs.file);
  ShrinkResult out;
  out.set.object = cs.object + "-" + m.name + "-shrunk";
  for (auto i : r.methods[0].examples[0]) out.set.contacts.push_back(cs.contacts[i]);
  // 2. the simplest numbers, one coordinate at a time, until a pass changes nothing
  for (bool changed = true; changed;) {
    changed = false;
    for (int idx = 0; idx < 16; ++idx) {
      double* x = coord(out.set, idx);
      const double old = *x;
      for (double cand : simpler(old)) {
        if (!std::isfinite(cand) || cost(cand) >= cost(old)) continue;
        *x = cand;
        if (disagrees(out.set, m)) {
          changed = true;
          ++out.accepted_steps;
          break;
        }
        *x = old;
      }
    }
  }
  out.exact = find_method("exact")->decide(out.set, kQ);
  out.said = m.decide(out.set, kQ);
  return out;
}

std::string write_regression(const ShrinkResult& r, const Method& m, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the contacts' text: a stable file name
  for (char ch : format_contacts(r.set)) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
  char name[64];
  std::snprintf(name, sizeof name, "%s-%08llx.contacts", m.name.c_str(), static_cast<unsigned long long>(h & 0xffffffffULL));
  const std::string path = dir + "/" + name;
  ContactSet s = r.set;
  s.object = m.name + "-regression";
  const std::string comment = "fcv regression, written by fcv shrink: method " + m.name +
                              " disagrees with the exact oracle on quadruple 0 1 2 3.\n" +
                              "expected-exact: " + (r.exact ? "fc" : "not-fc") + "\n" + "method: " + m.name + "\n" +
                              "method-verdict-when-shrunk: " + (r.said ? "fc" : "not-fc");
  write_contacts_file(path, s, comment);
  return path;
}

}  // namespace fcv::fuzz
