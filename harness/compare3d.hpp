// harness/compare3d.hpp — the side-by-side runner for spatial (dim 3, frictional) contact sets (DESIGN.md §3, §5).
// The oracle (default `complete`) answers fc / not-fc / undecided with a certificate; grasps it leaves undecided are
// counted apart and are not faults of anybody. For each other method: FP and FN on the decided grasps; for float
// methods each fault is attributed — `linearization` (or `algorithmic`) when the method's own discretisation,
// evaluated exactly / at 256 bits, still disagrees with the oracle, `rounding` otherwise; status 2 answers (qhull or
// solver failures) are counted and answered "not FC". For necessary conditions (filters): soundness violations
// (rejections of grasps the oracle certifies as FC) and specificity (rejected not-FC / all not-FC).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "harness/geometry_reference.hpp"
#include "harness/json.hpp"
#include "model/stage_tally.hpp"
#include "harness/registry.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv {

struct SpatialOptions {
  std::string oracle = "complete";
  bool progress = true;
  std::uint64_t sample = 0;  // 0: every C(n,4) quadruple; K: K distinct quadruples, SplitMix64(seed)
  std::uint64_t seed = 1;
  std::string certificates;  // write the oracle's certificates here (JSON, DESIGN.md §5); "" none
  std::size_t max_examples = 5;
  const std::vector<Quad>* quads = nullptr;  // when set: exactly these quadruples (fcv fuzz), sample ignored
  int oracle_max_bits = 256;                 // complete's last barrier precision (decide(idx, max_bits))
  // Filters with an exact evaluation: evaluate it on every query (float_vs_exact, the exact evaluation's own
  // soundness count and specificity); false: only on the filter's faults, for their attribution (fcv fuzz: on exactly
  // degenerate input CORE::Expr proves zeros for seconds per grasp).
  bool filters_exactly_everywhere = true;
  bool attribute_filters = true;  // false: a filter's faults are not re-evaluated exactly (fn_rounding/_algorithmic 0)
  bool keep_oracle = false;       // true: the oracle's verdict and certificate stage per query in the result
  // --check-oracles: exact against exact where the contracts allow it — `nsc-filter-corrected` evaluated exactly (a
  // necessary condition, sound by construction) must pass every grasp `complete` certifies FC (on all of them, or on
  // check_budget spread evenly); a rejection is a bug in fcv (SpatialCompareResult::check_bugs).
  bool check_oracles = false;
  std::uint64_t check_budget = 20000;
  // the object's exact geometry (docs/exact-geometry.md): every method is also judged against the oracle on it
  const ContactSet* geometry = nullptr;
};

struct SpatialMethodResult {
  const Method* method = nullptr;
  std::uint64_t fc = 0;                      // answers "FC"
  std::uint64_t failed = 0, failed_fc = 0;   // status 2 (undecided for the oracle; hull/solver failures for peers)
  std::uint64_t false_positive = 0, false_negative = 0;  // on grasps the oracle decided
  std::uint64_t fc_on_undecided = 0;         // said FC where the oracle is undecided (not a fault)
  bool attributed = false;
  std::uint64_t fp_rounding = 0, fp_algorithmic = 0, fn_rounding = 0, fn_algorithmic = 0;
  std::uint64_t rejected_not_fc = 0;         // filters: specificity numerator
  // Filters with an exact evaluation (evaluated on every query): disagreements float vs exact ("rounding faults"),
  // the exact evaluation's own soundness violations (algorithmic), and both tallied per test and branch.
  bool evaluated_exactly = false;
  double exact_seconds = 0;
  std::uint64_t float_vs_exact = 0, exact_soundness_violations = 0, exact_rejected_not_fc = 0;
  StageCounts exact_stages;  // which stage decided each exact evaluation: interval run, CORE, or undecided (CORE
                             // could not finish: answered as a pass)
  std::map<std::string, std::uint64_t> violations_by_branch, exact_violations_by_branch;
  double seconds = 0;
  std::vector<Quad> examples;
  bool filter = false;
  // against the exact geometry (on the grasps it decides; a filter's faults are its rejections of FC grasps)
  std::uint64_t geo_false_positive = 0, geo_false_negative = 0, geo_boundary_fc = 0;
  std::uint64_t geo_faults() const { return filter ? geo_false_negative : geo_false_positive + geo_false_negative; }
  // A filter (necessary condition) errs only by rejecting an FC grasp; its false positives are its job.
  std::uint64_t faults() const { return filter ? false_negative : false_positive + false_negative; }
};

struct SpatialCompareResult {
  std::string file, object;
  std::uint64_t n = 0, queries = 0;
  double mu = 0;
  bool sampled = false;
  std::uint64_t seed = 0;
  const Method* oracle = nullptr;
  std::uint64_t oracle_fc = 0, oracle_not_fc = 0, oracle_undecided = 0;
  double oracle_seconds = 0;
  std::map<std::string, std::uint64_t> stages;  // which stage of `complete` produced each certificate
  std::vector<SpatialMethodResult> methods;
  // with SpatialOptions::keep_oracle: per query, the oracle's status (1 FC, 0 not FC, 2 undecided) and, for
  // `complete`, its certificate's stage ("marginal": not FC with no strict certificate)
  std::vector<std::uint8_t> oracle_status;
  std::vector<std::string> oracle_stage;
  // SpatialOptions::check_oracles
  bool checked = false;
  std::uint64_t check_fc_grasps = 0, check_evaluated = 0, check_undecided = 0, check_violations = 0;
  std::vector<std::string> check_bugs;
  GeometryReference geometry;
};

// Throws std::invalid_argument for unknown/unavailable methods or input the methods do not take.
SpatialCompareResult compare_spatial(const ContactSet& cs, const std::vector<std::string>& methods,
                                     const SpatialOptions& opt);
void compare_spatial_json(Json& j, const SpatialCompareResult& r, bool with_timing = true);
std::string compare_spatial_table(const SpatialCompareResult& r);

}  // namespace fcv
