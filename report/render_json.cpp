// report/render_json.cpp — report.json from a computed ReportResult (docs/cli.md §report JSON): every number of
// report.md, each run as its compare JSON, the thesis' and the paper's published numbers beside them.
#include "harness/compare_render.hpp"
#include "report/report_result.hpp"
#include "report/thesis_numbers.hpp"

namespace fcv::report {

namespace {

void thesis_json(Json& j, const std::string& object) {
  const Thesis* t = thesis_row(object);
  j.key("thesis");
  if (!t) return j.null();
  j.begin_object();
  j.field("object", t->letter);
  j.field("grasps", static_cast<std::uint64_t>(t->grasps));
  j.field("fault_ratio_percent_nscal", t->nscal);
  j.field("fault_ratio_percent_naive", t->naive);
  j.field("fault_ratio_percent_qd", t->qd);
  j.end_object();
}

void object_json(Json& j, const ReportResult& r, const ObjectRun& run) {
  const bool timing = r.opt.timing;
  j.begin_object();
  j.key("compare");
  compare_json(j, run.cmp, timing);
  if (r.opt.peer_sample) {
    j.key("peers");
    compare_json(j, run.peers, timing);
  }
  j.key("oracle_check");
  j.begin_object();
  j.field("sample", run.check.sample);
  j.field("all_quadruples_agree", run.check.batch_agree);
  j.field("quickhull_agrees", run.check.qh_agree);
  j.field("exact_gmp_agrees", run.check.gmp_agree);
  j.field("lp_agrees", run.check.lp_agree);
  j.end_object();
  thesis_json(j, run.cmp.object);
  j.end_object();
}

// An exact-geometry object and its unit-normal twin (the members of one object of "exact_geometry").
void exact_pair_json(Json& j, const CompareResult& exact, const CompareResult& unit, bool timing) {
  j.key("exact");
  compare_json(j, exact, timing);
  j.key("unit_normals");
  compare_json(j, unit, timing);
}

void exact_geometry_json(Json& j, const ReportResult& r) {
  j.key("exact_geometry");
  j.begin_array();
  for (const auto& x : r.xruns) {
    j.begin_object();
    j.field("object", x.name);
    j.key("rounded_corpus_fc");
    if (x.rounded) j.value(x.rounded->cmp.oracle_fc);
    else j.null();
    exact_pair_json(j, x.exact, x.unit, r.opt.timing);
    j.end_object();
  }
  j.end_array();
}

void table1_json(Json& j, const ReportResult& r) {
  j.key("table1");
  j.begin_array();
  for (const auto& t : r.table1) {
    j.begin_object();
    j.field("object", t.object);
    j.field("n", static_cast<std::uint64_t>(t.n));
    j.field("grasps", t.cmp.queries);
    if (r.opt.timing) {
      j.field("unfiltered_seconds", t.unfiltered);
      j.field("filter_seconds", t.filter_seconds);
      j.field("complete_on_passes_seconds", t.complete_on_passes);
    }
    j.field("passes", t.passes);
    j.field("fc_kept_by_pipeline", t.fc_kept);
    j.key("compare");
    compare_json(j, t.cmp, r.opt.timing);
    j.end_object();
  }
  j.end_array();
  j.key("paper_table1");
  j.begin_array();
  for (const auto& p : kPaperTable1) {
    j.begin_object();
    j.field("object", p.obj);
    j.field("unfiltered_seconds", p.unfiltered);
    j.field("filtered_seconds", p.filtered);
    j.field("speedup", p.speedup);
    j.field("solutions", p.solutions);
    j.field("false_positives", p.fp);
    j.field("specificity", p.specificity);
    j.end_object();
  }
  j.end_array();
}

}  // namespace

void render_json_3d(const ReportResult& r, Json& j) {
  j.begin_object();
  if (r.opt.spatial_sample) {
    j.key("linearized");
    j.begin_array();
    for (const auto& c : r.linearized) compare_json(j, c, r.opt.timing);
    j.end_array();
    if (!r.xruns3d.empty()) {
      j.key("exact_geometry");
      j.begin_array();
      for (const auto& x : r.xruns3d) {
        j.begin_object();
        exact_pair_json(j, x.exact, x.unit, r.opt.timing);
        j.end_object();
      }
      j.end_array();
    }
  }
  table1_json(j, r);
  j.end_object();
}

std::string render_json(const ReportResult& r) {
  Json j;
  j.begin_object();
  j.field("corpus", r.opt.corpus_label);
  j.field("oracle", r.methods.judge->name());
  j.key("objects");
  j.begin_array();
  for (const auto& run : r.runs) object_json(j, r, run);
  j.end_array();
  if (!r.xruns.empty()) exact_geometry_json(j, r);
  if (r.fuzz) {
    j.key("fuzz");
    fuzz::fuzz_json(j, r.fz, r.opt.timing);
  }
  if (r.fuzz3) {
    j.key("fuzz_spatial");
    fuzz::fuzz_json(j, r.fz3, r.opt.timing);
  }
  if (r.objects3d) {
    j.key("spatial");
    render_json_3d(r, j);
  }
  extras_json(j, r);
  ponce_json(j, r);
  j.end_object();
  return j.str() + "\n";
}

}  // namespace fcv::report
