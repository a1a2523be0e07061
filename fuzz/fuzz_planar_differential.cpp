// fuzz/fuzz_planar_differential.cpp — libFuzzer target, planar frictionless four-contact input: the bytes decode
// through the degeneracy-making decoders of fuzz/generators.hpp into 4–7 contacts, and the next word picks one of
// their quadruples (one quadruple an execution keeps executions fast); on it the exact
// oracle decides, the other exact paths (exact-gmp, quickhull, findints-exact) must agree with it — a disagreement
// between exact paths is a bug in fcv and aborts — and every registered float method runs beside it. A float
// disagreement is recorded, not a crash: counted, and appended (class, method, verdicts, contacts in hex) to the
// file named by $FCV_FUZZ_RECORD when that is set. scipy-hull (one Python process per call) is left out here;
// `fcv fuzz` runs it in batches.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz/generators.hpp"
#include "fuzz/record_file.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fcv;
  fuzz::ByteWords words(data, size);
  std::string cls;
  const ContactSet cs = fuzz::decode_any(words, &cls);
  static const Method* oracle = &judge_of(Domain::PlanarFrictionless);
  static const Method* exact_paths[] = {find_method("exact-gmp"), find_method("quickhull"), find_method("findints-exact")};
  const auto n = static_cast<std::uint32_t>(cs.size());
  const Quad q = lex_quad(n, words.below(static_cast<std::uint32_t>(quad_count(n))));
  const bool truth = decides_fc(*oracle, cs, q);
  for (const Method* e : exact_paths)
    if (decides_fc(*e, cs, q) != truth) {
      std::fprintf(stderr, "fcv fuzz: exact paths disagree (%s vs exact) on quadruple %u %u %u %u of\n%s",
                   e->name().c_str(), q[0], q[1], q[2], q[3], format_contacts(cs).c_str());
      std::abort();
    }
  for (const auto& m : registry()) {
    if (m.info.tier != Tier::Float || m.spatial() || m.info.has_tag("python") || !m.is_available()) continue;
    if (decides_fc(m, cs, q) == truth) continue;
    if (std::FILE* f = fuzz::record_file()) {
      std::fprintf(f, "%s %s exact=%d said=%d", cls.c_str(), m.name().c_str(), truth ? 1 : 0, truth ? 0 : 1);
      for (auto x : q) {
        const Contact& c = cs.contacts[x];
        std::fprintf(f, " %a %a %a %a", c.p[0], c.p[1], c.n[0], c.n[1]);
      }
      std::fprintf(f, "\n");
    }
  }
  return 0;
}
