// harness/oracle_check.hpp — the kernel checker of the exact tier (docs: `fcv compare --check-oracles`).
// In the spirit of CGAL's Kernel_checker: every exact path decides the same queries through the route it really
// takes in production, and any two answers that differ are a bug in fcv. Planar frictionless sets:
//   exact (sign table)          the O(n³) SignTable behind `compare`, `enumerate --method exact` and the report
//   findints-exact (pencils)    the n-contact enumeration with exact angular pencils (its whole-set run)
//   exact (per quadruple)       interval filter, then Mpzf, one quadruple at a time (`classify`, `--sample`)
//   exact-gmp                   rational cofactors in mpq_class — the reference: it shares no code with the others
//   findints-exact (per quad)   Algorithm 1 on the quadruple's four contacts alone
//   quickhull, lp               the oracles (CGAL quickhull on an exact kernel; the exact LP)
//   the judge's verdicts        the bits `compare` judged with (whichever path produced them)
// The two batch paths and the judge are compared on every query; exact-gmp and per-quadruple exact on every query
// too when there are at most `reference_budget`, otherwise on that many spread evenly over the query order; the
// slower per-quadruple paths on `per_quad_budget` of those, spread evenly (said in the result: `decided` per path). A batch path needs the whole set's C(n,4) bits and is left out (and
// said so) above the all-quadruple limit.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "harness/json.hpp"
#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv {

struct OracleCheckOptions {
  std::uint64_t reference_budget = 1000000;  // queries decided by exact-gmp and exact (per quadruple)
  std::uint64_t per_quad_budget = 20000;     // of those, decided by findints-exact (per quad), quickhull and lp
  std::size_t max_bugs = 5;  // disagreements described in full (all are counted)
  bool progress = false;
};

struct OraclePath {
  std::string name;
  std::uint64_t decided = 0;        // queries this path decided
  std::uint64_t disagreements = 0;  // of which it disagreed with the reference (exact-gmp) or, for the batch paths
                                    // and the judge on the queries the reference did not decide, with each other
};

struct OracleCheck {
  std::uint64_t queries = 0, reference_decided = 0;
  std::vector<OraclePath> paths;
  std::vector<std::string> bugs;    // one message each: the paths, their verdicts, the quadruple, a reproducer file
  std::uint64_t disagreements = 0;  // queries on which any two paths differ
  std::vector<std::string> notes;   // paths left out, and why
  bool ok() const { return disagreements == 0; }
};

// qs: the queries (null: every quadruple, index = colex rank); judge: the verdicts compare used, indexed the same way;
// judge_name: which method produced them. judge_is_sign_table: they are the sign table's own bits on every quadruple
// (compare with the judge `exact` and no sample), so the table is not rebuilt: a second run of the same
// deterministic code could not disagree with the first.
OracleCheck check_planar_oracles(const ContactSet& cs, const std::vector<Quad>* qs, const BitVec& judge,
                                 const std::string& judge_name, const OracleCheckOptions& opt = {},
                                 bool judge_is_sign_table = false);

struct Queries;
// The same check on the queries of one shard (qs.sharded(): lexicographic positions qs.start + t): the batch paths
// run on the shard (exact's lexicographic table or its pencils, findints-exact's enumeration of the shard), and the
// per-quadruple paths on the whole set's evenly spread subset where it falls in the shard, with the whole set's
// slow marks; so the checks of the N shards of a set, merged, decide what one check of the whole set in
// lexicographic order would (the subset is spread over lexicographic positions here, over the colex order in
// check_planar_oracles: the same counts, other quadruples).
OracleCheck check_planar_oracles_shard(const ContactSet& cs, const Queries& qs, const BitVec& judge,
                                       const std::string& judge_name, const OracleCheckOptions& opt = {},
                                       bool judge_is_sign_table = false);
// Adds b (the next shard's check) to a: counts, the paths' tallies, bugs up to max_bugs, notes once each.
void merge_check(OracleCheck& a, const OracleCheck& b, std::size_t max_bugs);

void oracle_check_json(Json& j, const OracleCheck& c);

// Spatial: exact against exact where the contracts allow it — `nsc-filter-corrected` evaluated exactly (a necessary
// condition, sound by construction) must pass every grasp `complete` certifies FC (on all of them, or on `budget`
// spread evenly); a rejection is a bug in fcv.
struct SpatialOracleCheck {
  std::uint64_t fc_grasps = 0, evaluated = 0, undecided = 0, violations = 0;
  std::vector<std::string> bugs;
};
SpatialOracleCheck check_spatial_oracles(const ContactSet& cs, const std::vector<Quad>& qs,
                                         const std::vector<Verdict>& truth, std::uint64_t budget, bool progress);
std::string oracle_check_text(const OracleCheck& c);

}  // namespace fcv
