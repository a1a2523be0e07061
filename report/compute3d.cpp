// report/compute3d.cpp — the spatial part of `fcv report`, computed: `complete` against the linearized peers on a
// fixed sample per object, the solids' exact geometry and twins, and seed 000's Table 1 (the filter, then the
// complete test, on all grasps of a fixed-seed subsample).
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

// Seed 000's Table 1 on one object: the comparison, and the pipeline (the filter on every grasp, complete on what
// passes), timed.
Table1Row table1_row(const ContactSet& cs, const ReportResult& r) {
  Table1Row t;
  t.object = cs.object;
  t.n = cs.size();
  CompareOptions so;
  so.progress = r.opt.progress;
  t.cmp = compare(cs, names_of(r.methods.spatial_filters), so);
  t.unfiltered = t.cmp.oracle_seconds;
  const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), quad_count(cs.size()), 1);
  std::vector<Verdict> st;
  Stopwatch sw;
  r.methods.table1_filter->decide(cs, qs, st);
  t.filter_seconds = sw.seconds();
  std::vector<Quad> passing;
  for (std::size_t i = 0; i < qs.size(); ++i)
    if (st[i] == Verdict::FC) passing.push_back(qs[i]);
  t.passes = passing.size();
  std::vector<Verdict> v;
  const Stopwatch sw2;
  r.methods.spatial_peers.front()->decide(cs, passing, v);  // the judge, complete
  t.complete_on_passes = sw2.seconds();
  for (auto x : v) t.fc_kept += x == Verdict::FC;
  return t;
}

}  // namespace

void compute_spatial(const std::vector<ContactSet>& objects, const std::vector<ExactVariant>& exact3d,
                     ReportResult& r) {
  if (r.opt.spatial_sample) {
    linearized_runs(objects, r);
    if (!exact3d.empty()) exact_geometry_runs(exact3d, r);
  }
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    const ContactSet cs = subsample(objects[oi], r.opt.table1_n, 0x7ab1eULL + oi);
    if (r.opt.progress) std::fprintf(stderr, "fcv report: 3D %s, Table 1 (n = %zu)\n", cs.object.c_str(), cs.size());
    r.table1.push_back(table1_row(cs, r));
  }
}

}  // namespace fcv::report
