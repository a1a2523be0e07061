// harness/report3d.cpp — see report3d.hpp.
#include "harness/report3d.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "harness/compare.hpp"
#include "harness/compare3d.hpp"
#include "harness/registry.hpp"
#include "harness/report_text.hpp"
#include "model/sample.hpp"
#include "oracle/complete.hpp"

namespace fcv {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
using report_text::fmt;
using report_text::num;
std::string pct(std::uint64_t a, std::uint64_t q) { return report_text::pct(a, q, "%.4f"); }

// Seed 000, Table 1 as published (Pentium 4 3.0 GHz; Han et al.'s LMI test through maxdet; 100 contacts, all
// C(100,4) = 3,921,225 grasps per object). The paper's objects (a)–(f) of its Fig. 13 are not named in the text,
// except (c) "the complex object" and (f) "the circular object": ours are not the same objects.
struct PaperRow {
  const char *obj, *unfiltered, *filtered, *speedup, *solutions, *fp, *specificity;
};
const PaperRow kPaper[] = {
    {"(a)", "15,486.24", "709.62", "21.82", "253,420", "110,093", "0.972"},
    {"(b)", "15,027.49", "264.77", "56.76", "66,654", "38,357", "0.990"},
    {"(c)", "15,207.18", "248.24", "61.26", "42,366", "32,450", "0.991"},
    {"(d)", "14,969.37", "269.55", "55.53", "193,242", "39,279", "0.990"},
    {"(e)", "14,024.22", "513.66", "27.30", "203,994", "115,685", "0.970"},
    {"(f)", "11,825.03", "1,041.63", "11.35", "916,434", "635,014", "0.871"},
    {"Avg.", "14,423.26", "507.91", "39.01", "279,352", "161,813", "0.964"},
};


const SpatialMethodResult* row(const SpatialCompareResult& r, const std::string& name) {
  for (const auto& m : r.methods)
    if (m.method->name == name) return &m;
  return nullptr;
}

struct Table1Row {
  std::string object;
  std::size_t n = 0;
  SpatialCompareResult cmp;
  double unfiltered = 0, filter_seconds = 0, complete_on_passes = 0;
  std::uint64_t passes = 0, fc_kept = 0;
};
// The third reference in 3D: each exact-geometry solid and its unit-normal twin, judged against `complete` on the
// exact solid, on the same fixed-seed grasps.
void third_reference_3d(const Report3DOptions& opt, std::vector<std::string> ms, std::string& md, Json& j) {
  ms.push_back("nsc-filter");
  ms.push_back("nsc-filter-corrected");
  struct Pair {
    SpatialCompareResult exact, unit;
  };
  std::vector<Pair> xs;
  for (std::size_t oi = 0; oi < opt.exact.size(); ++oi) {
    const ExactVariant& v = opt.exact[oi];
    if (opt.progress) std::fprintf(stderr, "fcv report: 3D %s (exact geometry and its twin)\n", v.exact.object.c_str());
    SpatialOptions so;
    so.progress = opt.progress;
    so.sample = opt.spatial_sample;
    so.seed = 0x3e0ULL + oi;
    so.geometry = &v.exact;
    so.filters_exactly_everywhere = false;  // CORE on exactly degenerate data: seconds per grasp (fcv fuzz's reason)
    xs.push_back({compare_spatial(v.exact, ms, so), compare_spatial(v.unit, ms, so)});
  }
  std::string head, rule;
  for (const auto& name : ms)
    if (name != "complete") head += " `" + name + "` |", rule += "---:|";
  md += "\n## 3D: the third reference, the solid's exact geometry\n\n";
  md += "The exact-geometry variants of the solids (`corpus/3d-exact/`, docs/exact-geometry.md): points exactly on a "
        "face (or the sphere, the cylinder's side or a cap), normals exactly the inward normal direction, not unit; "
        "`complete` on them is the physical truth. The *twin* (`corpus/3d-exact/unit/`) holds the same points with "
        "unit normals rounded to nearest. " + num(opt.spatial_sample) + " fixed-seed grasps per solid, the same for "
        "both files; fault % = faults / grasps against the truth (a filter's faults: its rejections of FC grasps). "
        "*Marginal*: grasps the truth rejects only with a weak certificate (a direction v with v·w ≤ 0 on every cone "
        "and = 0 on some: no strict separation; `complete`'s stage \"marginal\") — the 3D boundary grasps.\n\n";
  md += "| solid | truth FC / not / undecided | marginal | twin: FC (judge) | input faults (%) | file |" + head +
        "\n|---|---|---:|---:|---:|---|" + rule + "\n";
  for (const auto& x : xs) {
    const GeometryReference& g = x.unit.geometry;
    for (int which = 0; which < 2; ++which) {
      const SpatialCompareResult& r = which ? x.unit : x.exact;
      md += "| " + (which ? std::string(" ") : x.exact.object) + " | " +
            (which ? std::string(" ") : num(g.fc) + " / " + num(r.queries - g.fc - g.undecided) + " / " +
                                            num(g.undecided)) +
            " | " + (which ? std::string(" ") : num(g.boundary)) + " | " +
            (which ? num(x.unit.oracle_fc) : std::string(" ")) + " | " +
            (which ? pct(g.input_false_positive + g.input_false_negative, r.queries) : std::string(" ")) + " | " +
            (which ? "twin" : "exact") + " |";
      for (const auto& m : r.methods)
        if (m.method->name != "complete") md += " " + pct(m.geo_faults(), r.queries) + " |";
      md += "\n";
    }
  }
  std::uint64_t input = 0, grasps = 0;
  std::map<std::string, std::uint64_t> on_marginal;
  for (const auto& x : xs) {
    input += x.unit.geometry.input_false_positive + x.unit.geometry.input_false_negative;
    grasps += x.unit.queries;
    for (const auto& m : x.exact.methods) on_marginal[m.method->name] += m.geo_boundary_fc;
  }
  md += "\nInput faults (the judge on the twin against the truth), all solids: " + num(input) + " of " + num(grasps) +
        " grasps. FC answers on marginal grasps of the exact files (each a false positive a tolerant test makes; the "
        "filters, necessary conditions, are not listed: passing a grasp is not their error):";
  for (const auto& name : ms)
    if (name != "complete" && find_method(name)->contract != Contract::Necessary)
      md += " `" + name + "` " + num(on_marginal[name]) + ";";
  md.back() = '.';
  md += "\n";
  j.key("exact_geometry");
  j.begin_array();
  for (const auto& x : xs) {
    j.begin_object();
    j.key("exact");
    compare_spatial_json(j, x.exact, opt.timing);
    j.key("unit_normals");
    compare_spatial_json(j, x.unit, opt.timing);
    j.end_object();
  }
  j.end_array();
}

}  // namespace

void report_3d(const std::vector<ContactSet>& objects, const Report3DOptions& opt, std::string& md, Json& j) {
  auto T = [&](const char* f, double x) { return opt.timing ? fmt(f, x) : std::string("–"); };
  j.begin_object();

  // ---- complete against the linearized cones and the float SOCP ----
  std::vector<SpatialCompareResult> lin;
  if (opt.spatial_sample) {
    std::vector<std::string> ms = {"complete", "linearized-4", "linearized-8", "linearized-16", "qhull6-8"};
    if (find_method("socp-float")->is_available()) ms.push_back("socp-float");
    else std::fprintf(stderr, "fcv report: socp-float is unavailable here (%s): left out\n",
                      find_method("socp-float")->why_unavailable.c_str());
    for (std::size_t oi = 0; oi < objects.size(); ++oi) {
      if (opt.progress) std::fprintf(stderr, "fcv report: 3D %s, linearized peers\n", objects[oi].object.c_str());
      SpatialOptions so;
      so.progress = opt.progress;
      so.sample = opt.spatial_sample;
      so.seed = 0x3dULL + oi;
      lin.push_back(compare_spatial(objects[oi], ms, so));
    }
    md += "\n## 3D: the certified oracle against linearized friction cones\n\n";
    md += "Spatial frictional four-contact grasps, μ = tan 10° (rounded to a double). `complete` decides the true "
          "quadratic Coulomb cones exactly; every verdict carries a certificate (forces strictly inside the cones "
          "with G f = 0 and rank G = 6, or a wrench direction v with v·w ≤ 0 for every wrench of every cone), "
          "checked exactly; `undecided` (marginal grasps without a rational certificate) is counted apart. The "
          "peers: inscribed m-edge pyramids as GraspIt!/Dex-Net/OpenRAVE build them, decided with the exact LP "
          "(`linearized-m`), the same 8-edge wrenches through qhull with GraspIt!'s options and rule (`qhull6-8`), "
          "and Han et al.'s test as a float SOCP through cvxpy + Clarabel (`socp-float`). " +
          num(opt.spatial_sample) + " fixed-seed grasps per object; fault % = faults / grasps. A *linearization* "
          "fault persists when the pyramid is built at 256 bits with exact torques; a *rounding* fault does not.\n\n";
    md += "| object | `complete` FC / not / undecided | method | FC said | FP | FN | failed | fault % | FP rounding / "
          "linearization | FN rounding / linearization |\n|---|---|---|---:|---:|---:|---:|---:|---|---|\n";
    for (const auto& r : lin)
      for (const auto& m : r.methods) {
        if (m.method == r.oracle) continue;
        md += "| " + r.object + " | " + num(r.oracle_fc) + " / " + num(r.oracle_not_fc) + " / " +
              num(r.oracle_undecided) + " | `" + m.method->name + "` | " + num(m.fc) + " | " + num(m.false_positive) +
              " | " + num(m.false_negative) + " | " + num(m.failed) + " | " + pct(m.faults(), r.queries) + " | " +
              num(m.fp_rounding) + " / " + num(m.fp_algorithmic) + " | " + num(m.fn_rounding) + " / " +
              num(m.fn_algorithmic) + " |\n";
      }
    md += "\n`failed`: qhull errors (`qhull6-8`) or solver statuses other than optimal/infeasible (`socp-float`), "
          "answered not FC. `socp-float` has no linearization: all its faults are rounding (solver tolerance).\n";
    j.key("linearized");
    j.begin_array();
    for (const auto& r : lin) compare_spatial_json(j, r, opt.timing);
    j.end_array();

    if (!opt.exact.empty()) third_reference_3d(opt, ms, md, j);
  }

  // ---- seed 000, Table 1 ----
  std::vector<Table1Row> rows;
  const Method* filter = find_method("nsc-filter");
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    const ContactSet cs = subsample(objects[oi], opt.table1_n, 0x7ab1eULL + oi);
    if (opt.progress) std::fprintf(stderr, "fcv report: 3D %s, Table 1 (n = %zu)\n", cs.object.c_str(), cs.size());
    Table1Row t;
    t.object = cs.object;
    t.n = cs.size();
    SpatialOptions so;
    so.progress = opt.progress;
    t.cmp = compare_spatial(cs, {"nsc-filter", "nsc-filter-corrected"}, so);
    t.unfiltered = t.cmp.oracle_seconds;
    // the pipeline: the filter on every grasp, complete on what passes
    const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), quad_count(cs.size()), 1);
    std::vector<std::uint8_t> st;
    double t0 = now_s();
    filter->status_batch(cs, qs, st);
    t.filter_seconds = now_s() - t0;
    std::vector<Quad> passing;
    for (std::size_t i = 0; i < qs.size(); ++i)
      if (st[i] == 1) passing.push_back(qs[i]);
    t.passes = passing.size();
    std::vector<std::uint8_t> v;
    t0 = now_s();
    orc::complete_status_batch(cs, passing, v, nullptr);
    t.complete_on_passes = now_s() - t0;
    for (auto x : v) t.fc_kept += x == 1;
    rows.push_back(std::move(t));
  }
  md += "\n## Seed 000, Table 1 — the filter, then the complete test\n\n";
  md += "All C(n,4) grasps of a fixed-seed n-contact subsample of each object (n = " +
        std::to_string(opt.table1_n >= 100 ? 100 : opt.table1_n) + (opt.table1_n >= 100 ? ", the paper's" : "; `fcv report --full` runs the paper's n = 100") +
        "). Unfiltered: `complete` on every grasp; filtered: `nsc-filter` (the paper's five tests, faithful, double) "
        "on every grasp, then `complete` on the grasps it passes. Both on 2 threads. #FP: grasps the filter passes "
        "that are not FC; specificity = rejected not-FC / all not-FC (seed 000 §7.2). Our columns: soundness "
        "violations (FC grasps the filter rejects — it claims a necessary condition), rounding faults (grasps where "
        "the double filter and the same filter evaluated exactly (interval arithmetic, CORE::Expr where an interval sign is uncertain) disagree), algorithmic faults "
        "(soundness violations of the exact evaluation: the paper's own), and the same for `nsc-filter-corrected`. "
        "Our objects are not the paper's.\n\n";
  md += "| object | n | grasps | unfiltered (s) | filtered (s) | speedup | #solution | #FP | specificity | soundness "
        "violations | rounding faults | algorithmic faults | FC lost by the pipeline | corrected: violations / exact "
        "violations / specificity |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& t : rows) {
    const auto* f = row(t.cmp, "nsc-filter");
    const auto* c = row(t.cmp, "nsc-filter-corrected");
    const double filtered = t.filter_seconds + t.complete_on_passes;
    const std::uint64_t notfc = t.cmp.oracle_not_fc;
    auto spec = [&](std::uint64_t rej) { return notfc ? fmt("%.4f", double(rej) / double(notfc)) : std::string("-"); };
    md += "| " + t.object + " | " + std::to_string(t.n) + " | " + num(t.cmp.queries) + " | " + T("%.2f", t.unfiltered) +
          " | " + T("%.2f", filtered) + " | " + (opt.timing ? fmt("%.2f", t.unfiltered / filtered) : "–") + " | " +
          num(t.cmp.oracle_fc) + " | " + num(f->false_positive) + " | " + spec(f->rejected_not_fc) + " | " +
          num(f->false_negative) + " | " + num(f->float_vs_exact) + " | " + num(f->exact_soundness_violations) +
          " | " + num(t.cmp.oracle_fc - t.fc_kept) + " | " + num(c->false_negative) + " / " +
          num(c->exact_soundness_violations) + " / " + spec(c->rejected_not_fc) + " |\n";
  }
  md += "\nThe paper's Table 1 (Pentium 4 3.0 GHz, Han et al.'s LMI test with maxdet as the complete method, n = 100, "
        "its own six objects (a)–(f); only (c) \"the complex object\" and (f) \"the circular object\" are named):\n\n"
        "| object | unfiltered (s) | filtered (s) | speedup | #solution | #FP | specificity |\n"
        "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& p : kPaper)
    md += std::string("| ") + p.obj + " | " + p.unfiltered + " | " + p.filtered + " | " + p.speedup + " | " +
          p.solutions + " | " + p.fp + " | " + p.specificity + " |\n";
  md += "\nThe paper also reports that both pipelines found the same FC grasps; here \"FC lost by the pipeline\" "
        "counts the FC grasps the filtered pipeline misses (the filter's soundness violations).\n";
  // where the faithful filter's violations come from
  std::map<std::string, std::uint64_t> by_branch, by_branch_exact;
  for (const auto& t : rows) {
    const auto* f = row(t.cmp, "nsc-filter");
    for (const auto& [k, v] : f->violations_by_branch) by_branch[k] += v;
    for (const auto& [k, v] : f->exact_violations_by_branch) by_branch_exact[k] += v;
  }
  md += "\n### Soundness violations of the faithful filter, per test and sub-case (all objects)\n\n"
        "| test / sub-case that rejected | double | exact evaluation |\n|---|---:|---:|\n";
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> both;
  for (const auto& [k, v] : by_branch) both[k].first = v;
  for (const auto& [k, v] : by_branch_exact) both[k].second = v;
  if (both.empty()) md += "| none | 0 | 0 |\n";
  for (const auto& [k, v] : both) md += "| " + k + " | " + num(v.first) + " | " + num(v.second) + " |\n";

  j.key("table1");
  j.begin_array();
  for (const auto& t : rows) {
    j.begin_object();
    j.field("object", t.object);
    j.field("n", static_cast<std::uint64_t>(t.n));
    j.field("grasps", t.cmp.queries);
    if (opt.timing) {
      j.field("unfiltered_seconds", t.unfiltered);
      j.field("filter_seconds", t.filter_seconds);
      j.field("complete_on_passes_seconds", t.complete_on_passes);
    }
    j.field("passes", t.passes);
    j.field("fc_kept_by_pipeline", t.fc_kept);
    j.key("compare");
    compare_spatial_json(j, t.cmp, opt.timing);
    j.end_object();
  }
  j.end_array();
  j.key("paper_table1");
  j.begin_array();
  for (const auto& p : kPaper) {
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
  j.end_object();
}

}  // namespace fcv
