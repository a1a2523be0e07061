// fuzz/fuzz_planar_batch.cpp — libFuzzer target for what production runs on whole contact sets: the bytes decode
// through fuzz/generators.hpp's whole-set decoders (5–40 contacts: polygon sides with bit-identical normals,
// concurrent pencils, parallel lines, repeats; subnormal, tiny, huge and mixed exponents), and `compare` runs on all
// their quadruples with --check-oracles: the sign table, findints-exact's n-contact pencils, per-quadruple exact,
// findints-exact, quickhull and lp against the rational reference exact-gmp (harness/oracle_check.hpp; the batch
// paths on every quadruple, the reference on 4096 spread evenly, the oracles on 64). Any
// disagreement between exact paths is a bug in fcv: the reproducer is printed and the target aborts.
// $FCV_FUZZ_WHOLE_MAX_CONTACTS (5…40, default 40) caps the sets' size, as `fcv fuzz --whole-max-contacts` does, and
// $FCV_FUZZ_WHOLE_ORACLE_QUADS (0…4096, default 64) is how many spread quadruples of a set the slow per-quadruple
// paths decide, as `fcv fuzz --whole-oracle-quads`: the per-input work of long campaigns (docs/fuzzing.md §Campaigns).
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz/generators.hpp"
#include "harness/compare.hpp"
#include "model/contacts_io.hpp"

namespace {
std::uint64_t oracle_quads = 64;

// $NAME as a whole number in [lo, hi], or `fallback` when unset; anything else is one line and exit status 2
long env_number(const char* name, long lo, long hi, long fallback, const char* what) {
  const char* text = std::getenv(name);
  if (!text) return fallback;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || n < lo || n > hi) {
    std::fprintf(stderr, "fcv: %s=%s: %s from %ld to %ld\n", name, text, what, lo, hi);
    std::exit(2);
  }
  return n;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fcv::fuzz::set_whole_set_max_contacts(
      static_cast<int>(env_number("FCV_FUZZ_WHOLE_MAX_CONTACTS", 5, 40, 40, "a number of contacts")));
  oracle_quads = static_cast<std::uint64_t>(
      env_number("FCV_FUZZ_WHOLE_ORACLE_QUADS", 0, 4096, 64, "a number of quadruples"));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fcv;
  fuzz::ByteWords words(data, size);
  std::string cls;
  ContactSet cs = fuzz::decode_whole(words, &cls);
  cs.file = "fuzz input (" + cls + ")";
  CompareOptions co;
  co.progress = false;
  co.check_oracles = true;
  // the batch paths and the judge on every quadruple; exact-gmp and per-quadruple exact on a spread of 4096 (a whole
  // C(40,4) = 91,390 of them costs seconds per input under the sanitizers); quickhull, lp, findints-exact on 64, or
  // $FCV_FUZZ_WHOLE_ORACLE_QUADS
  co.check.reference_budget = 4096;
  co.check.per_quad_budget = oracle_quads;
  const CompareResult r = compare(cs, {}, co);
  if (!r.check.ok()) {
    std::fprintf(stderr, "fcv fuzz: %s\nthe whole set:\n%s", r.check.bugs.at(0).c_str(), format_contacts(cs).c_str());
    std::abort();
  }
  return 0;
}
