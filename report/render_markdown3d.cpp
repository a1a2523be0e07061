// report/render_markdown3d.cpp — the spatial sections of report.md: `complete` against the linearized peers, the
// solids' exact geometry, seed 000's Table 1 with the paper's numbers beside ours.
#include <cmath>
#include <map>

#include "report/report_result.hpp"
#include "report/report_text.hpp"
#include "report/template.hpp"
#include "report/thesis_numbers.hpp"

namespace fcv::report {

namespace {

using report_text::fmt;
using report_text::num;
std::string pct(std::uint64_t a, std::uint64_t q) { return report_text::pct(a, q, "%.4f"); }

const MethodResult* row(const CompareResult& r, const Method* m) { return r.result_of(m); }

std::string linearized_section(const ReportResult& r) {
  std::string md = prose("linearized", {{"sample", num(r.opt.spatial_sample)}});
  for (const auto& c : r.linearized)
    for (const auto& m : c.methods) {
      if (m.method == c.oracle) continue;
      md += "| " + c.object + " | " + num(c.oracle_fc) + " / " + num(c.oracle_not_fc) + " / " + num(c.oracle_undecided) +
            " | `" + m.method->name() + "` | " + num(m.fc) + " | " + num(m.false_positive) + " | " +
            num(m.false_negative) + " | " + num(m.failed) + " | " + pct(m.faults(), c.queries) + " | " +
            num(m.fp_attr.rounding) + " / " + num(m.fp_attr.algorithmic) + " | " + num(m.fn_attr.rounding) + " / " +
            num(m.fn_attr.algorithmic) + " |\n";
    }
  return md + prose("linearized-note");
}

// One solid: the exact file's row and its twin's.
std::string exact_rows(const ExactRun3D& x, const Method* judge) {
  const GeometryReference& g = x.unit.geometry;
  std::string md;
  for (int which = 0; which < 2; ++which) {
    const CompareResult& r = which ? x.unit : x.exact;
    md += "| " + (which ? std::string(" ") : x.exact.object) + " | " +
          (which ? std::string(" ") : num(g.fc) + " / " + num(r.queries - g.fc - g.undecided) + " / " + num(g.undecided)) +
          " | " + (which ? std::string(" ") : num(g.boundary)) + " | " +
          (which ? num(x.unit.oracle_fc) : std::string(" ")) + " | " +
          (which ? pct(g.input_false_positive + g.input_false_negative, r.queries) : std::string(" ")) + " | " +
          (which ? "twin" : "exact") + " |";
    for (const auto& m : r.methods)
      if (m.method != judge) md += " " + pct(m.geo_faults(), r.queries) + " |";
    md += "\n";
  }
  return md;
}

std::string exact_geometry_section_3d(const ReportResult& r) {
  const Method* judge = r.methods.spatial_peers.front();
  std::vector<const Method*> ms(r.methods.spatial_peers.begin() + 1, r.methods.spatial_peers.end());
  ms.insert(ms.end(), r.methods.spatial_filters.begin(), r.methods.spatial_filters.end());
  std::string head, rule;
  for (const Method* m : ms) head += " `" + m->name() + "` |", rule += "---:|";
  std::string md = prose("exact-geometry-3d", {{"sample", num(r.opt.spatial_sample)}});
  md += "| solid | truth FC / not / undecided | marginal | twin: FC (judge) | input faults (%) | file |" + head +
        "\n|---|---|---:|---:|---:|---|" + rule + "\n";
  for (const auto& x : r.xruns3d) md += exact_rows(x, judge);
  std::uint64_t input = 0, grasps = 0;
  std::map<const Method*, std::uint64_t> on_marginal;
  for (const auto& x : r.xruns3d) {
    input += x.unit.geometry.input_false_positive + x.unit.geometry.input_false_negative;
    grasps += x.unit.queries;
    for (const auto& m : x.exact.methods) on_marginal[m.method] += m.geo_boundary_fc;
  }
  std::string marginal;  // the filters, necessary conditions, are not listed: passing a grasp is not their error
  for (const Method* m : ms)
    if (!m->filter()) marginal += " `" + m->name() + "` " + num(on_marginal[m]) + ";";
  if (!marginal.empty()) marginal.pop_back();
  return md + prose("exact-geometry-3d-input", {{"input", num(input)}, {"grasps", num(grasps)}, {"marginal", marginal}});
}

std::string table1_section(const ReportResult& r) {
  const unsigned n = r.opt.table1_n >= 100 ? 100 : r.opt.table1_n;
  const Method* faithful = r.methods.table1_filter;
  const Method* corrected = nullptr;
  for (const Method* m : r.methods.spatial_filters)
    if (m != faithful) corrected = m;
  std::string md = prose("table1", {{"n", std::to_string(n)},
                                    {"n_note", r.opt.table1_n >= 100 ? ", the paper's"
                                                                     : "; `fcv report --full` runs the paper's n = 100"},
                                    {"filter", faithful->name()},
                                    {"corrected", corrected ? corrected->name() : std::string("-")}});
  // (a merged report has no time of complete on the passes: NaN, shown as –)
  auto T = [&](const char* f, double x) { return r.opt.timing && std::isfinite(x) ? fmt(f, x) : std::string("–"); };
  for (const auto& t : r.table1) {
    const auto* f = row(t.cmp, faithful);
    const auto* c = corrected ? row(t.cmp, corrected) : f;
    const double filtered = t.filter_seconds + t.complete_on_passes;
    const std::uint64_t notfc = t.cmp.oracle_not_fc;
    auto spec = [&](std::uint64_t rej) { return notfc ? fmt("%.4f", double(rej) / double(notfc)) : std::string("-"); };
    md += "| " + t.object + " | " + std::to_string(t.n) + " | " + num(t.cmp.queries) + " | " + T("%.2f", t.unfiltered) +
          " | " + T("%.2f", filtered) + " | " + T("%.2f", t.unfiltered / filtered) + " | " +
          num(t.cmp.oracle_fc) + " | " + num(f->false_positive) + " | " + spec(f->rejected_not_fc) + " | " +
          num(f->false_negative) + " | " + num(f->exact.float_vs_exact) + " | " + num(f->exact.soundness_violations) +
          " | " + num(t.cmp.oracle_fc - t.fc_kept) + " | " + num(c->false_negative) + " / " +
          num(c->exact.soundness_violations) + " / " + spec(c->rejected_not_fc) + " |\n";
  }
  md += prose("table1-paper");
  for (const auto& p : kPaperTable1)
    md += std::string("| ") + p.obj + " | " + p.unfiltered + " | " + p.filtered + " | " + p.speedup + " | " +
          p.solutions + " | " + p.fp + " | " + p.specificity + " |\n";
  return md;
}

// Where the faithful filter's violations come from, per test and sub-case, double and exact.
std::string violations_section(const ReportResult& r) {
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> both;
  for (const auto& t : r.table1) {
    const auto* f = row(t.cmp, r.methods.table1_filter);
    for (const auto& [k, v] : f->violations_by_branch) both[k].first += v;
    for (const auto& [k, v] : f->exact.violations_by_branch) both[k].second += v;
  }
  std::string md = prose("table1-violations");
  if (both.empty()) md += "| none | 0 | 0 |\n";
  for (const auto& [k, v] : both) md += "| " + k + " | " + num(v.first) + " | " + num(v.second) + " |\n";
  return md;
}

}  // namespace

std::string render_markdown_3d(const ReportResult& r) {
  std::string md;
  if (r.opt.spatial_sample) {
    md += linearized_section(r);
    if (!r.xruns3d.empty()) md += exact_geometry_section_3d(r);
  }
  return md + table1_section(r) + violations_section(r);
}

}  // namespace fcv::report
