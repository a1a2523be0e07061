// fuzz/campaign.hpp — `fcv fuzz`: a seeded differential campaign without libFuzzer. Each round draws a batch of
// small contact sets per degeneracy class (fuzz/generators.hpp), runs every selected float method on every
// quadruple of every set beside the exact oracle, and tallies faults per class and method with the first
// reproducers. The exact tiers (`exact`, `exact-gmp`, `quickhull`, `findints-exact`) must agree everywhere: a
// disagreement between two of them is a bug in fcv and stops the campaign (FuzzBug).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/json.hpp"
#include "model/contacts.hpp"

namespace fcv::fuzz {

struct FuzzOptions {
  double seconds = 0;            // time budget (0: none)
  std::uint64_t count = 0;       // contact sets per class (0: none); with neither, 200 sets per class
  std::uint64_t seed = 1;
  std::vector<std::string> methods;  // empty: every available planar float method
  bool progress = true;
  std::size_t reproducers = 3;
};

struct Reproducer {
  std::vector<Contact> contacts;  // the four contacts of the quadruple, in order
  bool exact = false, said = false;
};

struct MethodTally {
  std::string name;
  std::uint64_t false_positive = 0, false_negative = 0, hull_failed = 0;
  std::uint64_t faults() const { return false_positive + false_negative; }
  std::vector<Reproducer> reproducers;
};

struct ClassTally {
  std::string name, what;
  std::uint64_t sets = 0, queries = 0, fc = 0;
  std::vector<MethodTally> methods;
};

struct FuzzResult {
  std::uint64_t seed = 0;
  double seconds = 0;
  std::vector<ClassTally> classes;
};

struct FuzzBug : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> default_fuzz_methods();
FuzzResult run_fuzz(const FuzzOptions& opt);
void fuzz_json(Json& j, const FuzzResult& r, bool with_timing = true);
std::string fuzz_table(const FuzzResult& r);

}  // namespace fcv::fuzz
