// report/tiers.cpp — the report's tier statistics (docs/exact-tier.md §Tier statistics): per object, which stage
// decided each sign of the exact paths' own work on the whole set, computed apart from the object's compare. A
// compare's own tallies count the work of one process — a shard or a chunk rebuilds its part of the sign table and
// the pencils — so they cannot be merged; these are the same for an unsharded report and for any merge of shards
// (docs/sharding.md §Report shards).
#include "exact/pencils.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/registry.hpp"
#include "model/wrench.hpp"
#include "harness/queries.hpp"
#include "report/report_result.hpp"

namespace fcv::report {

TierRows tier_rows(const ContactSet& cs, std::uint64_t sample) {
  TierRows rows;
  StageCounts before = stage_tally().read();
  auto note = [&](const std::string& name) {
    const StageCounts now = stage_tally().read();
    rows.emplace_back(name, stage_delta(before, now));
    before = now;
  };
  const std::vector<PlanarWrenchExpr> w = exact_wrench_exprs(cs);
  ex::orientation_signs_once(w);
  note("exact: every orientation sign once (its sign table)");
  { const ex::Pencils pencils(w); }
  note("findints-exact: its pencils");
  const std::uint64_t T = quad_count(cs.size());
  if (sample && T) {  // the per-quadruple rational path on `sample` quadruples spread over the colex order
    const std::uint64_t k = std::min<std::uint64_t>(sample, T);
    std::vector<Quad> qs;
    qs.reserve(k);
    for (std::uint64_t i = 0; i < k; ++i)
      qs.push_back(quad_unrank(static_cast<std::uint64_t>(static_cast<unsigned __int128>(i) * T / k)));
    std::vector<Verdict> v;
    find_method("exact-gmp")->decide(cs, qs, v);
    note("exact-gmp: " + std::to_string(k) + " quadruples spread over the colex order");
  }
  return rows;
}

}  // namespace fcv::report
