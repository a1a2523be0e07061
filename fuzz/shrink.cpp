// fuzz/shrink.cpp — see shrink.hpp.
#include "fuzz/shrink.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/compare.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"

namespace fcv::fuzz {

namespace {
const Quad kQ{0, 1, 2, 3};

bool disagrees(const ContactSet& four, const Method& m) {
  for (const auto& c : four.contacts)
    if (c.n[0] == 0 && c.n[1] == 0) return false;  // not a valid contact set
  return decides_fc(m, four, kQ) != decides_fc(*find_method("exact"), four, kQ);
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

namespace {
// ---- spatial: `complete` is the judge; candidates are tried in batches (one call of the method and one of the
// oracle per coordinate and pass, which matters for socp-float's Python process) ----
struct Judged {
  Verdict truth, said;
};
bool spatial_fault(const Method& m, Verdict truth, Verdict said) {
  if (truth == Verdict::Undecided) return false;  // undecided: no disagreement to keep
  const bool t = truth == Verdict::FC, fc = said == Verdict::FC;
  const Contract c = m.info.contract;
  return c == Contract::Necessary ? t && !fc : c == Contract::Sufficient ? !t && fc : fc != t;
}
std::vector<Judged> judge_batch(const std::vector<ContactSet>& fours, const Method& m) {
  ContactSet all;
  all.dim = 3;
  all.mu = fours.at(0).mu;
  all.object = "shrink";
  std::vector<Quad> qs;
  for (const auto& f : fours) {
    const auto off = static_cast<std::uint32_t>(all.contacts.size());
    qs.push_back(Quad{off, off + 1, off + 2, off + 3});
    all.contacts.insert(all.contacts.end(), f.contacts.begin(), f.contacts.end());
  }
  std::vector<Verdict> t, s;
  find_method("complete")->decide(all, qs, t);
  m.decide(all, qs, s);
  std::vector<Judged> out;
  for (std::size_t i = 0; i < qs.size(); ++i) out.push_back(Judged{t[i], s[i]});
  return out;
}
bool valid_spatial(const ContactSet& f) {
  for (const auto& c : f.contacts) {
    if (c.n[0] == 0 && c.n[1] == 0 && c.n[2] == 0) return false;
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(c.p[d]) || !std::isfinite(c.n[d])) return false;
  }
  return true;
}
double* coord3(ContactSet& s, int idx) {
  Contact& c = s.contacts[static_cast<std::size_t>(idx / 6)];
  const int k = idx % 6;
  return k < 3 ? &c.p[static_cast<std::size_t>(k)] : &c.n[static_cast<std::size_t>(k - 3)];
}

ShrinkResult shrink_spatial(const ContactSet& cs, const Method& m) {
  CompareOptions so;
  so.progress = false;
  so.max_examples = 1;
  so.filters_exactly_everywhere = false;
  so.attribute_filters = false;
  const CompareResult r = compare(cs, {m.name()}, so);
  if (r.methods[0].examples.empty())
    throw std::invalid_argument("method '" + m.name() + "' agrees with complete on every quadruple of " + cs.file);
  ShrinkResult out;
  out.set.object = cs.object + "-" + m.name() + "-shrunk";
  out.set.dim = 3;
  out.set.mu = cs.mu;
  for (auto i : r.methods[0].examples[0]) out.set.contacts.push_back(cs.contacts[i]);
  for (bool changed = true; changed;) {
    changed = false;
    for (int idx = 0; idx < 24; ++idx) {
      const double old = *coord3(out.set, idx);
      std::vector<ContactSet> cands;
      for (double cand : simpler(old)) {
        if (!std::isfinite(cand) || cost(cand) >= cost(old)) continue;
        ContactSet c = out.set;
        *coord3(c, idx) = cand;
        if (valid_spatial(c)) cands.push_back(std::move(c));
      }
      if (cands.empty()) continue;
      const auto j = judge_batch(cands, m);
      for (std::size_t k = 0; k < cands.size(); ++k)
        if (spatial_fault(m, j[k].truth, j[k].said)) {
          out.set = cands[k];
          changed = true;
          ++out.accepted_steps;
          break;
        }
    }
  }
  const Judged f = judge_batch({out.set}, m).at(0);
  out.exact = f.truth == Verdict::FC;
  out.said = f.said == Verdict::FC;
  return out;
}
}  // namespace

ShrinkResult shrink(const ContactSet& cs, const Method& m) {
  if (cs.dim == 3) return shrink_spatial(cs, m);
  // 1. the fewest contacts: the first disagreeing quadruple
  CompareOptions co;
  co.progress = false;
  co.max_examples = 1;
  const CompareResult r = compare(cs, {m.name()}, co);
  if (r.methods[0].examples.empty())
    throw std::invalid_argument("method '" + m.name() + "' agrees with exact on every quadruple of " + cs.file);
  ShrinkResult out;
  out.set.object = cs.object + "-" + m.name() + "-shrunk";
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
  out.exact = decides_fc(*find_method("exact"), out.set, kQ);
  out.said = decides_fc(m, out.set, kQ);
  return out;
}

std::string write_regression(const ShrinkResult& r, const Method& m, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the contacts' text: a stable file name
  for (char ch : format_contacts(r.set)) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
  char name[64];
  std::snprintf(name, sizeof name, "%s-%08llx.contacts", m.name().c_str(), static_cast<unsigned long long>(h & 0xffffffffULL));
  const std::string path = dir + "/" + name;
  ContactSet s = r.set;
  s.object = m.name() + "-regression";
  const std::string comment = "fcv regression, written by fcv shrink: method " + m.name() + " disagrees with the " +
                              (r.set.dim == 3 ? "certified oracle complete" : "exact oracle") +
                              " on quadruple 0 1 2 3.\n" +
                              "expected-exact: " + (r.exact ? "fc" : "not-fc") + "\n" + "method: " + m.name() + "\n" +
                              "method-verdict-when-shrunk: " + (r.said ? "fc" : "not-fc");
  write_contacts_file(path, s, comment);
  return path;
}

}  // namespace fcv::fuzz
