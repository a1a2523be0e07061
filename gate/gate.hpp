// gate/gate.hpp — `fcv gate CONFIG` (docs/gate.md): every configured method on the configured corpus objects and
// fuzz classes beside the exact oracle, each (object × method) and (class × method) a test case judged against
// the config's thresholds, or against a baseline (regressions only). Exit 0 within bounds, 1 when a bound or the
// baseline is exceeded or an exact path of fcv disagrees with another (a BUG), 2 for a bad config or input.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gate/config.hpp"
#include "harness/json.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::gate {

// A faulting grasp, as a four-contact file a user can feed back to `fcv shrink` or `fcv compare`.
struct Reproducer {
  std::string kind;      // "false positive", "false negative", "boundary fault"
  std::string contacts;  // the file's text
  std::string file;      // where it was written ("" when no directory was given)
  Quad quad{};           // in the object (corpus cases)
};

struct Case {
  std::string suite;     // "corpus" or "fuzz"
  std::string object;    // the object (corpus: SET/NAME) or the fuzz class
  std::string method;
  std::string contract, boundary;
  std::string shrink;   // the command that shrinks a reproducer FILE (run from the config's directory)
  std::uint64_t queries = 0;          // judged grasps (the oracle's undecided ones left out)
  std::uint64_t false_positive = 0, false_negative = 0, faults = 0;
  std::uint64_t boundary_grasps = 0, boundary_faults = 0;
  std::uint64_t failures = 0;         // Failed answers
  std::uint64_t soundness_violations = 0;  // necessary: FN; sufficient: FP; decides FC: 0
  double fault_ratio = 0;
  std::uint64_t fp_input = 0, fn_input = 0;  // attribution (external methods that report wrenches)
  double seconds = 0;
  Limits limits;
  bool has_baseline = false;
  std::uint64_t base_faults = 0, base_boundary_faults = 0, base_failures = 0, base_queries = 0;
  std::vector<std::string> reasons;   // why it failed ("" : passed)
  std::vector<Reproducer> reproducers;
  std::vector<std::uint64_t> fp_per_contact, fn_per_contact;  // corpus cases, for the pictures
  bool failed() const { return !reasons.empty(); }
  std::string id() const { return suite + "/" + object + "/" + method; }
};

struct GateOptions {
  std::string baseline;           // a baseline file: fail on regressions only
  bool update_baseline = false;   // write the baseline instead (exit 0 unless a BUG)
  std::string reproducers;        // directory for the reproducers' files ("" : text only)
  std::size_t max_reproducers = 3;
  bool progress = true;
  bool pictures = false;          // keep what the pictures need (points, per-contact counts)
  Shard shard{};                  // run_gate_shard: this shard of every all-quadruple object (docs/gate.md §Shards)
  std::vector<std::string> merge; // run_gate: the corpus objects' comparisons from these shards' partial results
};

struct PictureObject {
  std::string object, file;
  int dim = 2;
  double mu = 0;
  std::vector<Contact> contacts;
};

struct GateResult {
  std::string name, config;
  std::vector<Case> cases;
  std::vector<std::string> bugs;   // exact paths that disagree: always a failure
  std::vector<PictureObject> objects;
  bool baseline_used = false, baseline_written = false;
  double seconds = 0;
  int status() const;              // 0 or 1
  std::size_t failures() const;
};

GateResult run_gate(const GateConfig& c, const GateOptions& o);
// One shard of the gate's corpus comparisons (o.shard, count ≥ 1), as the text of its partial result: every object
// whose sample is 0 (all C(n,4) quadruples) cut into the shard, the sampled objects whole in shard 0; no fuzzing
// and no judging, which the merge (o.merge) does. docs/gate.md §Shards.
std::string run_gate_shard(const GateConfig& c, const GateOptions& o);

// Outputs (gate/outputs.cpp).
std::string gate_summary(const GateResult& r);              // one screen
std::string gate_junit(const GateResult& r, bool timing);    // JUnit XML
std::string gate_annotations(const GateResult& r);           // GitHub Actions workflow commands
void gate_json(Json& j, const GateResult& r, bool timing);
std::string baseline_json(const GateResult& r);
// Reads a baseline into the cases (std::invalid_argument → InputError by the caller).
void apply_baseline(const std::string& path, GateResult& r);
// The plots JSON of scripts/fcv_plots.py.
std::string gate_plots_json(const GateResult& r);

}  // namespace fcv::gate
