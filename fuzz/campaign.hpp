// fuzz/campaign.hpp — `fcv fuzz`: a seeded differential campaign without libFuzzer. Each round draws a batch of
// small contact sets per degeneracy class (fuzz/generators.hpp), runs every selected float method on every
// quadruple of every set beside the exact oracle, and tallies faults per class and method with the first
// reproducers. The exact tiers (`exact`, `exact-gmp`, `quickhull`, `findints-exact`) must agree everywhere: a
// disagreement between two of them is a bug in fcv and stops the campaign (FuzzBug).
// dim 3 (`fcv fuzz --dim 3`): the spatial classes of fuzz/generators3d.hpp (4–6 contacts, μ from their list), every
// spatial float method beside `complete`, capped at double precision (its barrier in double and the marginal
// projection; a grasp it cannot certify there is `undecided`, counted per class and judged by no one). Exact against
// exact, a FuzzBug: `nsc-filter-corrected` evaluated exactly (a necessary condition, sound by construction) rejecting
// a grasp `complete` certifies FC (checked on the corrected double filter's faults, where the exact evaluation
// attributes them; a grasp the double code passes is not re-evaluated), and, on every eighth grasp certified not FC
// with a strict certificate, the inscribed 8-edge pyramid at 852 bits decided by the exact LP (an inner
// approximation) saying FC (not on marginal grasps: there the 852-bit edges can stick out of the cones by 1e-256).
// A filter's fault is a soundness violation only (FN).
// Every certificate `complete` gives is also re-verified by scripts/check_certificates.py (Python, exact rationals,
// no shared code): a rejection is a FuzzBug. dim 2: every small set is also run alone through the kernel checker
// (harness/oracle_check.hpp, the batch paths included), and the whole-set classes (FuzzOptions::whole_count) run
// whole sets of 5–40 contacts through it.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/json.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::fuzz {

struct FuzzOptions {
  double seconds = 0;            // time budget (0: none)
  std::uint64_t count = 0;       // contact sets per class (0: none); with neither, 200 sets per class
  std::uint64_t seed = 1;
  std::vector<std::string> methods;  // empty: every available planar float method
  std::vector<std::string> classes;  // empty: every class of the dimension; otherwise these (std::invalid_argument
                                     // for an unknown name); each keeps the seeds it has in a full campaign
  bool progress = true;
  std::size_t reproducers = 3;
  int dim = 2;  // 2: planar frictionless classes; 3: spatial frictional classes
  // dim 2: whole contact sets (fuzz/generators.hpp whole_set_classes, 5–40 contacts) per whole-set class; 0: none.
  // Each set is compared on all its quadruples through the batch paths with --check-oracles on (every exact path
  // against exact-gmp); the float methods with a whole-set run are tallied beside them.
  std::uint64_t whole_count = 0;
  std::uint64_t whole_oracle_quads = 256;  // per whole set: quadruples (spread) also decided by quickhull, lp and
                                           // findints-exact per quadruple (the slow paths; the others decide all)
};

struct Reproducer {
  std::vector<Contact> contacts;  // the four contacts of the quadruple, in order
  bool exact = false, said = false;
  int dim = 2;
  double mu = 0;
};

struct MethodTally {
  std::string name;
  std::uint64_t false_positive = 0, false_negative = 0, hull_failed = 0;
  std::uint64_t boundary_faults = 0, boundary_grasps = 0;  // methods with a declared boundary convention
  std::uint64_t faults() const { return false_positive + false_negative; }
  std::vector<Reproducer> reproducers;
  // the faults' attribution (docs/faults.md §Attribution: input / rounding / algorithmic), for the methods the
  // comparison attributes (float methods; the spatial campaign leaves the filters out)
  bool attributed = false;
  std::uint64_t fp_attr[3] = {0, 0, 0}, fn_attr[3] = {0, 0, 0};
};

struct ClassTally {
  std::string name, what;
  std::uint64_t sets = 0, queries = 0, fc = 0;
  std::uint64_t undecided = 0;  // dim 3: grasps `complete` (capped at double) left undecided; not judged
  std::vector<MethodTally> methods;
};

struct FuzzResult {
  std::uint64_t seed = 0;
  int dim = 2;
  double seconds = 0;
  std::vector<ClassTally> classes;
  std::vector<ClassTally> whole;  // the whole-set classes (dim 2, FuzzOptions::whole_count)
  std::uint64_t whole_checked_paths = 0;  // exact-path decisions cross-checked on the whole sets
};

// The float methods the whole-set classes run: those with a whole-set run (hull peers decide per quadruple and are
// fuzzed in the small-set classes).
std::vector<std::string> whole_set_methods(const std::vector<std::string>& methods);

struct FuzzBug : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> default_fuzz_methods(int dim = 2);
FuzzResult run_fuzz(const FuzzOptions& opt);

// Shards of a campaign (docs/sharding.md §Fuzz shards). Its units, in the order one process runs them: round by
// round, one batch of sets per chosen class (the batch's seed from the campaign's seed, the round and the class),
// then (dim 2) the whole sets, k by k, one per whole-set class. A campaign with a time budget has no batch units.
struct FuzzUnit {
  bool whole = false;
  std::size_t cls = 0;      // index into the dimension's classes (or the whole-set classes)
  std::uint64_t index = 0;  // the round, or the whole set's k
  std::uint64_t batch = 0;  // sets in the unit
};
struct UnitResult {
  FuzzUnit unit;
  std::size_t position = 0;  // in fuzz_units()
  ClassTally tally;          // the unit's alone (its reproducers capped at FuzzOptions::reproducers)
  std::uint64_t checked_paths = 0;
  double seconds = 0;  // the unit's run time (a merge's `seconds` is their sum)
};
std::vector<FuzzUnit> fuzz_units(const FuzzOptions& opt);
// Shard K of N: the units at positions K, K + N, K + 2N, … (every N-th, so the heavier whole sets at the end of the
// order spread over the shards).
std::vector<UnitResult> run_fuzz_units(const FuzzOptions& opt, Shard shard);
// The campaign's result from every unit's, in position order: the unsharded run's counts and reproducers.
FuzzResult merge_fuzz_units(const FuzzOptions& opt, const std::vector<UnitResult>& units);
void fuzz_json(Json& j, const FuzzResult& r, bool with_timing = true);
std::string fuzz_table(const FuzzResult& r);

}  // namespace fcv::fuzz
