// harness/compare.hpp — the one side-by-side comparison of fcv (docs/faults.md), for both input domains, as CGAL's
// Kernel_checker pairs two kernels: every method decides the same queries as the oracle, and each answer is judged
// against the oracle's by the method's contract.
//   decides FC   a false positive (FC where the oracle says not) and a false negative (the reverse) are faults;
//   necessary    (filters) only a rejection of an FC grasp is a fault (a soundness violation); specificity is the
//                share of not-FC grasps rejected;
//   sufficient   only an acceptance of a not-FC grasp is a fault.
// A grasp the oracle leaves undecided is judged by no one. A method's Failed answers (hull or solver failures) count
// as "not FC" and are counted apart. For float methods each fault is attributed (docs/faults.md §Attribution):
//   algorithmic  the same algorithm evaluated exactly still disagrees with the oracle (or "linearization": the
//                polyhedral peers' pyramid itself disagrees);
//   input        otherwise, when the method reports its rounded wrenches and the exact verdict on them already
//                differs from the oracle (rounding the wrench alone flips the answer);
//   rounding     otherwise (the arithmetic inside the method).
// Optional blocks: the float-wrench reference (the exact verdict on each method's rounded wrenches), the third
// reference (the object's exact geometry, docs/exact-geometry.md), the kernel checker (--check-oracles), the
// filters' exact evaluation on every query with its tier statistics, the oracle's certificates.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "harness/geometry_reference.hpp"
#include "harness/oracle_check.hpp"
#include "harness/queries.hpp"
#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"
#include "model/stage_tally.hpp"

namespace fcv {

struct Attribution {
  std::uint64_t input = 0, rounding = 0, algorithmic = 0;
};

// A filter's exact evaluation on every query (the same algorithm, exactly): disagreements float vs exact (rounding
// faults), the exact evaluation's own soundness violations (algorithmic), both tallied per test and branch.
struct ExactEvaluation {
  bool present = false;
  double seconds = 0;
  std::uint64_t float_vs_exact = 0, soundness_violations = 0, rejected_not_fc = 0;
  StageCounts stages;  // which stage decided each exact evaluation (interval, CORE, undecided)
  std::map<std::string, std::uint64_t> violations_by_branch;
};

struct MethodResult {
  const Method* method = nullptr;
  std::uint64_t fc = 0;                       // answers "FC"
  std::uint64_t failed = 0, failed_fc = 0;    // Failed (or, for the oracle itself, Undecided) answers; of which FC
  std::uint64_t false_positive = 0, false_negative = 0;  // on grasps the oracle decided
  std::uint64_t fc_on_undecided = 0;          // said FC where the oracle is undecided (not a fault)
  std::uint64_t rejected_not_fc = 0;          // specificity numerator
  double seconds = 0;
  bool attributed = false;
  Attribution fp_attr, fn_attr;               // input stays 0 for methods that report no rounded wrenches
  bool float_wrench = false;                  // the float-wrench reference below is there
  std::uint64_t fw_fc = 0, fw_false_positive = 0, fw_false_negative = 0;
  std::map<std::string, std::uint64_t> violations_by_branch;  // filters with an explanation: their faults by branch
  ExactEvaluation exact;                      // filters, on every query (CompareOptions::filters_exactly_everywhere)
  // CompareOptions::claim_certificates: the files of this method's claims, where the oracle agrees or is undecided,
  // and where it says not FC (soundness violations: certificates that must fail the checker)
  std::string claim_certificates, refuted_certificates;
  std::vector<Quad> examples;                 // the first faulting quadruples (lexicographic), for reproduction
  std::vector<bool> example_truth;            // the oracle's verdict on each example (FC or not)
  // against the third reference (CompareOptions::geometry), counted by the contract like the faults
  std::uint64_t geo_false_positive = 0, geo_false_negative = 0;
  std::uint64_t geo_boundary_fc = 0;  // FC answers on boundary grasps of the exact geometry
  // A declared boundary convention (external methods, docs/external-methods.md §Boundary grasps): the boundary
  // grasps of the compared file are judged against the convention, apart; the counts above leave them out.
  bool boundary_declared = false;
  std::uint64_t boundary_grasps = 0, boundary_fc = 0, boundary_faults = 0;
  std::vector<Quad> boundary_examples;        // the first boundary faults (lexicographic)
  // CompareOptions::per_contact: per contact, how many faulting quadruples it takes part in (FP, FN apart)
  std::vector<std::uint64_t> fp_per_contact, fn_per_contact;
  // CompareOptions::keep_verdicts: per query, the FC bit and the Failed bit
  BitVec verdict_fc, verdict_failed;
  std::uint64_t faults() const;
  std::uint64_t geo_faults() const;
};

struct CompareOptions {
  std::string oracle;  // "": the domain's judge (exact in 2D, complete in 3D)
  bool progress = true;
  std::size_t max_examples = 5;
  std::uint64_t sample = 0;  // 0: every C(n,4) quadruple; K: K distinct quadruples drawn with SplitMix64(seed)
  std::uint64_t seed = 1;
  const std::vector<Quad>* quads = nullptr;  // explicit quadruples (fuzzing: many small sets concatenated)
  bool check_oracles = false;  // the kernel checker (harness/oracle_check.hpp)
  OracleCheckOptions check;    // planar
  std::uint64_t check_budget = 20000;  // spatial: complete's FC grasps the corrected filter re-decides exactly
  const ContactSet* geometry = nullptr;  // the object's exact geometry: the third reference
  std::string certificates;  // a certifying oracle's certificates go to this file (JSON); "" none
  // Methods that certify their claims (seed 004's exact sufficient tests): each one's FC claims with certificates go
  // to DIR/NAME.json, same format; "" none
  std::string claim_certificates;
  int oracle_max_bits = 256; // a certifying oracle's last precision (complete: 53, 113 or 256)
  // Filters with an exact evaluation: evaluate it on every query (false: only on their faults, for attribution)
  bool filters_exactly_everywhere = true;
  bool attribute_filters = true;  // false: a filter's faults are not re-evaluated exactly
  bool keep_oracle = false;       // the oracle's verdict (and certificate stage) per query, in the result
  bool per_contact = false;       // MethodResult::fp_per_contact / fn_per_contact
  bool keep_verdicts = false;     // MethodResult::verdict_fc / verdict_failed, CompareResult::query_list
  // One shard of every quadruple (docs/sharding.md): its results merge with the other shards' (merge_compare) into
  // the whole run's. The planar bulk run is also cut into chunks when its verdict vectors would exceed --max-memory
  // (or into chunks of this many quadruples, when set): same results, in bounded memory.
  Shard shard;
  std::uint64_t chunk_quads = 0;
};

struct CompareResult {
  Domain domain = Domain::PlanarFrictionless;
  std::string file, object;
  int dim = 2;
  double mu = 0;
  std::uint64_t n = 0, queries = 0;
  bool sampled = false;
  std::uint64_t seed = 0;
  const Method* oracle = nullptr;
  std::uint64_t oracle_fc = 0, oracle_not_fc = 0, oracle_undecided = 0;
  double oracle_seconds = 0;
  std::map<std::string, std::uint64_t> certificate_stages;  // a certifying oracle: which stage produced each
  std::vector<MethodResult> methods;
  // CompareOptions::keep_oracle: per query, the oracle's verdict and (certifying oracles) its certificate's stage
  std::vector<Verdict> oracle_verdicts;
  std::vector<std::string> oracle_stages;
  // CompareOptions::keep_verdicts with explicit or sampled queries: the queries (empty: every quadruple, colex)
  std::vector<Quad> query_list;
  // boundary grasps of the compared file (when a method declares a convention): how many
  std::uint64_t boundary_grasps = 0;
  bool boundary_computed = false;
  // the kernel checker: planar (every exact path) or spatial (the corrected filter, exactly, on complete's FC)
  bool checked = false;
  OracleCheck check;
  SpatialOracleCheck spatial_check;
  GeometryReference geometry;
  // which stage decided the signs of each exact run, by run: the oracle and every exact method by name, "exact on
  // the float wrenches of M", "oracle check"; runs that computed no sign are absent
  std::vector<std::pair<std::string, StageCounts>> stages;  // empty for a sharded or chunked run
  Shard shard;  // the shard these results cover (all: every query)
  bool ok() const;  // the kernel checker found no disagreement
  const MethodResult* result_of(const Method* m) const;  // null when m was not compared
};

// A certificates file (docs/formats.md §Certificates) of a spatial contact set: the text before the first entry, and
// after the last (entries are joined by ",\n" and each starts on its own line).
std::string certificate_file_head(const ContactSet& cs);
std::string certificate_file_tail();

// Throws std::invalid_argument for unknown/unavailable methods or input they do not take (message for the CLI).
CompareResult compare(const ContactSet& cs, const std::vector<std::string>& methods, const CompareOptions& opt);

// Adds part's results to a (the next shard, in shard order: a's examples stay the lexicographically first). Throws
// std::invalid_argument when they do not compare the same methods on the same set.
void merge_compare(CompareResult& a, const CompareResult& part, std::size_t max_examples = 5);

// The bytes of one verdict bit vector of `quads` quadruples.
std::uint64_t verdict_bytes(std::uint64_t quads);

// Throws std::invalid_argument when the method cannot run on this input (unavailable, wrong domain, or one verdict
// vector of every quadruple would exceed memory_limit(), support/memory.hpp).
std::uint64_t run_method_check(const Method& m, const ContactSet& cs, bool all_quadruples = true);
// All verdicts of one method (FC bits), colex order; checks the method fits the input.
BitVec run_method(const Method& m, const ContactSet& cs, bool progress, double* seconds = nullptr);

}  // namespace fcv
