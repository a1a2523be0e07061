// harness/compare.hpp — the side-by-side runner and fault classification (DESIGN.md §3).
// Every method runs on every C(n,4) quadruple of one contact set; its verdicts are compared with the oracle's.
// For float methods, each fault is attributed:
//   algorithmic — the same algorithm evaluated in exact rational arithmetic on the exact wrenches still
//                 disagrees with the oracle (the paper's algorithm, or our reading of it, is wrong there);
//   input       — otherwise, if the exact verdict on the method's own rounded wrenches already differs from the
//                 oracle (rounding the wrench alone flips the answer);
//   rounding    — otherwise (the arithmetic inside the method).
// The second reference of §3, the exact verdict on the float wrenches, is reported beside the first.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "harness/geometry_reference.hpp"
#include "harness/json.hpp"
#include "harness/oracle_check.hpp"
#include "model/stage_tally.hpp"
#include "harness/registry.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv {

struct Attribution {
  std::uint64_t input = 0, rounding = 0, algorithmic = 0;
};

struct MethodResult {
  const Method* method = nullptr;
  std::uint64_t fc = 0, false_positive = 0, false_negative = 0;
  double seconds = 0;
  bool attributed = false;            // float methods
  Attribution fp_attr, fn_attr;
  std::uint64_t fw_fc = 0;            // exact verdict on this method's float wrenches: FC count
  std::uint64_t fw_false_positive = 0, fw_false_negative = 0;  // method vs that reference
  std::vector<Quad> examples;         // a few faulting quadruples (lexicographically first), for reproduction
  bool hull_based = false;            // peers built on a convex hull: qhull errors are counted here, not hidden
  std::uint64_t hull_failed = 0;      // quadruples whose hull computation failed (answered as the peer's rule says)
  std::uint64_t hull_failed_fc = 0;   // of which the oracle says FC (these are false negatives)
  std::uint64_t faults() const { return false_positive + false_negative; }
  // against the third reference (CompareOptions::geometry): the oracle's verdict on the object's exact geometry
  std::uint64_t geo_false_positive = 0, geo_false_negative = 0;
  std::uint64_t geo_boundary_fc = 0;  // of the FP: boundary grasps of the exact geometry said FC
  std::uint64_t geo_faults() const { return geo_false_positive + geo_false_negative; }
};

struct CompareOptions {
  std::string oracle = "exact";
  bool progress = true;
  std::size_t max_examples = 5;
  std::uint64_t sample = 0;  // 0: every C(n,4) quadruple; K: K distinct quadruples drawn with SplitMix64(seed)
  std::uint64_t seed = 1;
  const std::vector<Quad>* quads = nullptr;  // explicit quadruples (fuzzing: many small sets concatenated)
  bool check_oracles = false;  // run every exact path on the queries too (harness/oracle_check.hpp)
  OracleCheckOptions check;
  // the object's exact geometry (docs/exact-geometry.md): every method is also judged against the oracle on it
  const ContactSet* geometry = nullptr;
};

struct CompareResult {
  std::string file, object;
  int dim = 2;
  double mu = 0;
  std::uint64_t n = 0, queries = 0;
  bool sampled = false;
  std::uint64_t seed = 0;
  const Method* oracle = nullptr;
  std::uint64_t oracle_fc = 0;
  double oracle_seconds = 0;
  std::vector<MethodResult> methods;
  bool checked = false;  // CompareOptions::check_oracles
  OracleCheck check;
  GeometryReference geometry;
  // which stage decided the signs of each exact run (model/stage_tally.hpp), by run: the oracle and every exact or
  // oracle method by name, "exact on the float wrenches of M", "oracle check"; runs that computed no sign are absent
  std::vector<std::pair<std::string, StageCounts>> stages;
};
void stages_json(Json& j, const StageCounts& c);

// Throws std::invalid_argument for unknown/unavailable methods or unsupported input (message for the CLI).
CompareResult compare(const ContactSet& cs, const std::vector<std::string>& methods, const CompareOptions& opt);

// Throws std::invalid_argument when the method cannot run on this input (unavailable, wrong kind, too large).
std::uint64_t run_method_check(const Method& m, const ContactSet& cs, bool all_quadruples = true);

// All verdicts of one method, colex order; checks the method fits the input.
BitVec run_method(const Method& m, const ContactSet& cs, bool progress, double* seconds = nullptr);

void compare_json(Json& j, const CompareResult& r, bool with_timing = true);
// The fields every compare document opens with, in the contract's order (input, queries, sample, oracle,
// oracle_fc); the 2D and 3D documents both write them through this.
struct CompareHead {
  const std::string& file;
  const std::string& object;
  int dim;
  std::uint64_t n;
  double mu;
  std::uint64_t queries;
  bool sampled;
  std::uint64_t seed;
  const Method* oracle;
  std::uint64_t oracle_fc;
};
void compare_json_head(Json& j, const CompareHead& h);
// A list of quadruples as a JSON array of four-index arrays (the compare documents' "examples").
void json_quads(Json& j, const std::vector<Quad>& qs);
std::string compare_table(const CompareResult& r);

// Colex rank → quadruple.
Quad quad_unrank(std::uint64_t r);

// K distinct quadruples of n contacts (fewer if C(n,4) < K: then all), sorted lexicographically; deterministic.
std::vector<Quad> sample_quads(std::uint32_t n, std::uint64_t k, std::uint64_t seed);

}  // namespace fcv
