// report/compute3d.cpp — the spatial part of `fcv report`, computed: `complete` against the linearized peers on a
// fixed sample per object, the solids' exact geometry and twins, and seed 000's Table 1 (the filter, then the
// complete test, on all grasps of a fixed-seed subsample).
#include <cmath>
#include <stdexcept>
#include <cstdio>

#include "harness/registry.hpp"
#include "model/sample.hpp"
#include "oracle/complete.hpp"
#include "report/report_result.hpp"
#include "support/clock.hpp"

namespace fcv::report {

namespace {

void linearized_runs(const std::vector<ContactSet>& objects, ReportResult& r) {
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    if (r.opt.progress) std::fprintf(stderr, "fcv report: 3D %s, linearized peers\n", objects[oi].object.c_str());
    CompareOptions so;
    so.progress = r.opt.progress;
    so.sample = r.opt.spatial_sample;
    so.seed = 0x3dULL + oi;
    r.linearized.push_back(compare(objects[oi], names_of(r.methods.spatial_peers), so));
  }
}

// Each exact-geometry solid and its unit-normal twin, judged against `complete` on the exact solid, on the same
// fixed-seed grasps, by the peers and the report's filters.
void exact_geometry_runs(const std::vector<ExactVariant>& exact3d, ReportResult& r) {
  std::vector<std::string> ms = names_of(r.methods.spatial_peers);
  for (const Method* f : r.methods.spatial_filters) ms.push_back(f->name());
  for (std::size_t oi = 0; oi < exact3d.size(); ++oi) {
    const ExactVariant& v = exact3d[oi];
    if (r.opt.progress) std::fprintf(stderr, "fcv report: 3D %s (exact geometry and its twin)\n", v.exact.object.c_str());
    CompareOptions so;
    so.progress = r.opt.progress;
    so.sample = r.opt.spatial_sample;
    so.seed = 0x3e0ULL + oi;
    so.geometry = &v.exact;
    so.filters_exactly_everywhere = false;  // CORE on exactly degenerate data: seconds per grasp (fcv fuzz's reason)
    r.xruns3d.push_back({compare(v.exact, ms, so), compare(v.unit, ms, so)});
  }
}

// Seed 000's Table 1 on one object: the comparison on every grasp (an all-quadruple compare of the report: sharded
// and merged like the planar runs, report/shards.cpp), and the pipeline's counts and times. The pipeline (the filter
// on every grasp, complete on what passes) keeps the grasps the filter passes and the oracle certifies FC: its
// counts are the comparison's (passes: the filter's FC answers; kept: the oracle's FC grasps less the filter's
// false negatives), so that a merge of shards has them too. An unsharded report also runs the pipeline, timed, and
// its counts must be those; a merged one has the comparison's times (the filter's and the oracle's, summed over
// the shards) and no time of complete on the passes.
Table1Row table1_row(const ContactSet& cs, std::size_t oi, ReportResult& r) {
  Table1Row t;
  t.object = cs.object;
  t.n = cs.size();
  CompareOptions so;
  so.progress = r.opt.progress;
  t.cmp = all_quadruples(r, "table1 " + std::to_string(oi) + " " + cs.object, cs, names_of(r.methods.spatial_filters), so);
  const MethodResult* f = t.cmp.result_of(r.methods.table1_filter);
  t.passes = f->fc;
  t.fc_kept = t.cmp.oracle_fc - f->false_negative;
  t.unfiltered = t.cmp.oracle_seconds;
  if (r.opt.sharded) return t;
  if (!r.opt.merge.empty()) {
    t.filter_seconds = f->seconds;
    t.complete_on_passes = std::nan("");
    return t;
  }
  const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), quad_count(cs.size()), 1);
  std::vector<Verdict> st;
  Stopwatch sw;
  r.methods.table1_filter->decide(cs, qs, st);
  t.filter_seconds = sw.seconds();
  std::vector<Quad> passing;
  for (std::size_t i = 0; i < qs.size(); ++i)
    if (st[i] == Verdict::FC) passing.push_back(qs[i]);
  std::vector<Verdict> v;
  const Stopwatch sw2;
  r.methods.spatial_peers.front()->decide(cs, passing, v);  // the judge, complete
  t.complete_on_passes = sw2.seconds();
  std::uint64_t kept = 0;
  for (auto x : v) kept += x == Verdict::FC;
  if (passing.size() != t.passes || kept != t.fc_kept)
    throw std::runtime_error("BUG: seed 000's Table 1 on " + cs.object + ": the pipeline passes " +
                             std::to_string(passing.size()) + " and keeps " + std::to_string(kept) +
                             ", the comparison says " + std::to_string(t.passes) + " and " + std::to_string(t.fc_kept));
  return t;
}

}  // namespace

std::vector<ContactSet> table1_sets(const std::vector<ContactSet>& objects3d, unsigned n) {
  std::vector<ContactSet> out;
  for (std::size_t oi = 0; oi < objects3d.size(); ++oi) out.push_back(subsample(objects3d[oi], n, 0x7ab1eULL + oi));
  return out;
}

void table1_runs(const std::vector<ContactSet>& objects3d, ReportResult& r) {
  const auto sets = table1_sets(objects3d, r.opt.table1_n);
  for (std::size_t oi = 0; oi < sets.size(); ++oi) {
    if (r.opt.progress) std::fprintf(stderr, "fcv report: 3D %s, Table 1 (n = %zu)\n", sets[oi].object.c_str(), sets[oi].size());
    r.table1.push_back(table1_row(sets[oi], oi, r));
  }
}

void compute_spatial(const std::vector<ContactSet>& objects, const std::vector<ExactVariant>& exact3d,
                     ReportResult& r) {
  if (r.opt.spatial_sample) {
    linearized_runs(objects, r);
    if (!exact3d.empty()) exact_geometry_runs(exact3d, r);
  }
  table1_runs(objects, r);
}

}  // namespace fcv::report
