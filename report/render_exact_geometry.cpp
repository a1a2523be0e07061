// report/render_exact_geometry.cpp — the report's planar section on the third reference (docs/exact-geometry.md):
// the methods against the truth on each exact-geometry object and on its unit-normal twin, their FC answers on
// boundary grasps, and what the numbers show, worded from the numbers.
#include "report/report_result.hpp"
#include "report/report_text.hpp"
#include "report/template.hpp"

namespace fcv::report {

namespace {

using report_text::num;
std::string pct(std::uint64_t a, std::uint64_t q) { return report_text::pct(a, q, "%.5f"); }

// The float methods of the runs, in run order, and a lookup of their results.
std::vector<const Method*> float_methods(const ReportResult& r) {
  std::vector<const Method*> out;
  for (const Method* m : r.methods.planar)
    if (m->info.tier == Tier::Float) out.push_back(m);
  return out;
}
const MethodResult& result(const CompareResult& c, const Method* m) {
  if (const MethodResult* x = c.result_of(m)) return *x;
  throw std::logic_error("report: no result for " + m->name());
}

bool disk_like(const std::string& name) { return name == "circle" || name == "donut"; }

// What the numbers show: the disks' FC counts, and where rounding the normals changed a verdict.
std::string reading(const ReportResult& r) {
  std::string md = "\n", touched;
  for (const auto& x : r.xruns) {
    if (!disk_like(x.name)) continue;
    md += prose("exact-geometry-disk",
                {{"object", x.name}, {"fc", num(x.exact.oracle_fc)}, {"boundary", num(x.exact.geometry.boundary)},
                 {"queries", num(x.exact.queries)}, {"twin_fc", num(x.unit.oracle_fc)},
                 {"rounded", x.rounded ? prose("exact-geometry-disk-rounded", {{"fc", num(x.rounded->cmp.oracle_fc)}})
                                       : std::string()}});
  }
  for (const auto& x : r.xruns) {
    const GeometryReference& g = x.unit.geometry;
    if (disk_like(x.name) || g.input_false_positive + g.input_false_negative == 0) continue;
    touched += (touched.empty() ? "" : ", ") + x.name + " " + num(g.input_false_positive + g.input_false_negative);
  }
  return md + prose("exact-geometry-closing", {{"touched", touched.empty() ? std::string("no verdict")
                                                                           : "the verdicts of " + touched + " quadruples"}});
}

}  // namespace

std::string exact_geometry_section(const ReportResult& r) {
  const auto fm = float_methods(r);
  std::string head, rule;
  for (const Method* m : fm) head += " `" + m->name() + "` |", rule += "---:|";
  const auto& x0 = r.xruns.at(0).exact;
  std::string md = prose("exact-geometry", {{"n", num(x0.n)}, {"queries", num(x0.queries)}});
  md += "| object | FC (the truth) | boundary grasps |" + head + "\n|---|---:|---:|" + rule + "\n";
  for (const auto& x : r.xruns) {
    md += "| " + x.name + " | " + num(x.exact.oracle_fc) + " | " + num(x.exact.geometry.boundary) + " |";
    for (const Method* m : fm) md += " " + pct(result(x.exact, m).geo_faults(), x.exact.queries) + " |";
    md += "\n";
  }
  md += prose("exact-geometry-twin") + "| object | FC, rounded corpus (corpus/2d) | FC, twin (judge) | input faults (%) |" +
        head + "\n|---|---:|---:|---:|" + rule + "\n";
  for (const auto& x : r.xruns) {
    const GeometryReference& g = x.unit.geometry;
    md += "| " + x.name + " | " + (x.rounded ? num(x.rounded->cmp.oracle_fc) : std::string("—")) + " | " +
          num(x.unit.oracle_fc) + " | " + pct(g.input_false_positive + g.input_false_negative, x.unit.queries) + " |";
    for (const Method* m : fm) md += " " + pct(result(x.unit, m).geo_faults(), x.unit.queries) + " |";
    md += "\n";
  }
  md += prose("exact-geometry-boundary") + "| object | boundary grasps |" + head + "\n|---|---:|" + rule + "\n";
  for (const auto& x : r.xruns) {
    md += "| " + x.name + " | " + num(x.exact.geometry.boundary) + " |";
    for (const Method* m : fm) md += " " + num(result(x.exact, m).geo_boundary_fc) + " |";
    md += "\n";
  }
  return md + reading(r);
}

}  // namespace fcv::report
