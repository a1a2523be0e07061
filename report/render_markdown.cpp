// report/render_markdown.cpp — report.md from a computed ReportResult (the planar sections; the spatial ones are
// render_markdown3d.cpp). The prose comes from report/templates/report.md.in; the tables' columns are the methods
// the result holds, chosen by tag (report/compute.cpp), with the thesis' published numbers beside ours.
#include <map>

#include "report/report_result.hpp"
#include "report/report_text.hpp"
#include "report/template.hpp"
#include "report/thesis_numbers.hpp"

namespace fcv::report {

namespace {

using report_text::fmt;
using report_text::num;
std::string pct(std::uint64_t a, std::uint64_t q) { return report_text::pct(a, q, "%.5f"); }
std::string cell(const char* s) { return *s ? s : " "; }
std::string code(const Method* m) { return "`" + m->name() + "`"; }

// The report's float methods, in the groups the thesis' layout puts them: the paper's own, then the other faithful
// variants, then fcv's corrections (with_corrected false: without the last group).
std::vector<const Method*> float_columns(const ReportResult& r, bool with_corrected) {
  std::vector<const Method*> out;
  for (int group = 0; group < 3; ++group)
    for (const Method* m : r.methods.planar) {
      if (m->info.tier != Tier::Float) continue;
      const int g = m->info.has_tag("thesis") ? 0 : m->info.has_tag("corrected") ? 2 : 1;
      if (g == group && (with_corrected || g != 2)) out.push_back(m);
    }
  return out;
}

const Method* base_method(const ReportResult& r) { return float_columns(r, false).at(0); }  // NSC-AL, `findints`

const Method* wrench_reference(const ReportResult& r) {
  for (const Method* m : r.methods.planar)
    if (m->info.has_tag("wrench-reference")) return m;
  return base_method(r);
}

std::string thesis_letter(const Thesis* t) { return t ? t->letter : "ours"; }

std::string table41(const ReportResult& r) {
  const Method* base = base_method(r);
  std::vector<const Method*> ratio;  // the faithful float methods in run order, then the exact ones (not the judge)
  for (const Method* m : r.methods.planar)
    if (m->info.tier == Tier::Float && !m->info.has_tag("corrected") && m != base) ratio.push_back(m);
  for (const Method* m : r.methods.planar)
    if (m->info.tier == Tier::Exact && m != r.methods.judge) ratio.push_back(m);
  std::string md = "| Test object | thesis | NSC-AL " + code(base) + " (s) |";
  for (std::size_t i = 0; i < ratio.size(); ++i)
    md += std::string(i ? " " : " ratio ") + code(ratio[i]) + "/" + code(base) + " (%) |";
  md += " " + code(r.methods.judge) + " (s) | thesis NSC-AL (s) | thesis Naive (%) | thesis QD (%) |\n|---|---|---:|";
  for (std::size_t i = 0; i < ratio.size(); ++i) md += "---:|";
  md += "---:|---:|---:|---:|\n";
  auto T = [&](const char* f, double x) { return r.opt.timing ? fmt(f, x) : std::string("—"); };
  for (const auto& run : r.runs) {
    const Thesis* t = thesis_row(run.cmp.object);
    const double tb = run.m(base)->seconds;
    md += "| " + run.cmp.object + " | " + thesis_letter(t) + " | " + T("%.3f", tb) + " |";
    for (const Method* m : ratio) md += " " + T("%.0f", 100 * run.m(m)->seconds / tb) + " |";
    md += " " + T("%.3f", run.m(r.methods.judge)->seconds) + " | " + (t ? cell(t->nscal_seconds) : " ") + " | " +
          (t ? cell(t->naive_ratio) : " ") + " | " + (t ? cell(t->qd_ratio) : " ") + " |\n";
  }
  return md;
}

std::string fault_table(const ReportResult& r, bool tilted_only) {
  const auto cols = float_columns(r, true), fw_cols = float_columns(r, false);
  std::string md = "| Test object | thesis | Number of grasps (" + code(r.methods.judge) + ") |";
  for (std::size_t i = 0; i < cols.size(); ++i) md += std::string(i ? " " : " Fault ratio (%) NSC-AL ") + code(cols[i]) + " |";
  md += " grasps on float wrenches |";
  for (std::size_t i = 0; i < fw_cols.size(); ++i) md += std::string(i ? " " : " vs float wrenches: ") + code(fw_cols[i]) + " |";
  md += " thesis grasps | thesis NSC-AL (%) | thesis Naive (%) | thesis QD (%) |\n|---|---|---:|";
  for (std::size_t i = 0; i < cols.size() + 1 + fw_cols.size() + 4; ++i) md += "---:|";
  md += "\n";
  for (const auto& run : r.runs) {
    if ((run.cmp.object == kTiltedObject) != tilted_only) continue;
    const Thesis* t = thesis_row(run.cmp.object);
    md += "| " + run.cmp.object + " | " + thesis_letter(t) + " | " + num(run.cmp.oracle_fc) + " |";
    for (const Method* m : cols) md += " " + pct(run.m(m)->faults(), run.cmp.queries) + " |";
    md += " " + num(run.m(wrench_reference(r))->fw_fc) + " |";
    for (const Method* m : fw_cols) {
      const MethodResult* x = run.m(m);
      md += " " + pct(x->fw_false_positive + x->fw_false_negative, run.cmp.queries) + " |";
    }
    md += " " + (t ? num(t->grasps) : std::string(" ")) + " | " + (t ? cell(t->nscal) : " ") + " | " +
          (t ? cell(t->naive) : " ") + " | " + (t ? cell(t->qd) : " ") + " |\n";
  }
  return md;
}

std::string faults_in_detail(const ReportResult& r) {
  std::string md = prose("faults-detail", {{"judge", r.methods.judge->name()}});
  md += "| Test object | method | FC said | FP | FN | FP input / rounding / algorithmic | FN input / rounding / "
        "algorithmic | faults / grasps (%) | float-wrench grasps | FP, FN vs float wrenches |\n"
        "|---|---|---:|---:|---:|---|---|---:|---:|---|\n";
  for (const auto& run : r.runs)
    for (const auto& m : run.cmp.methods) {
      if (!m.attributed) continue;
      md += "| " + run.cmp.object + " | " + code(m.method) + " | " + num(m.fc) + " | " + num(m.false_positive) +
            " | " + num(m.false_negative) + " | " + num(m.fp_attr.input) + " / " + num(m.fp_attr.rounding) + " / " +
            num(m.fp_attr.algorithmic) + " | " + num(m.fn_attr.input) + " / " + num(m.fn_attr.rounding) + " / " +
            num(m.fn_attr.algorithmic) + " | " + pct(m.faults(), run.cmp.oracle_fc) + " | " + num(m.fw_fc) + " | " +
            num(m.fw_false_positive) + ", " + num(m.fw_false_negative) + " |\n";
    }
  return md;
}

std::string peer_table(const ReportResult& r) {
  std::string scale;  // the thesis' per-quadruple methods re-run on the sample
  std::size_t k = 0;
  for (const Method* m : r.methods.peers)
    if (!m->info.has_tag("hull-peer")) scale += (k++ ? " and " : "") + code(m);
  std::string md = prose("peers", {{"sample", num(r.opt.peer_sample)}, {"scale", scale}});
  md += "| Test object | method | FC said | FP | FN | fault % | hull failed (FC) | FP input / rounding / algorithmic | "
        "FN input / rounding / algorithmic |\n|---|---|---:|---:|---:|---:|---:|---|---|\n";
  for (const auto& run : r.runs)
    for (const auto& m : run.peers.methods)
      md += "| " + run.cmp.object + " | " + code(m.method) + " | " + num(m.fc) + " | " + num(m.false_positive) +
            " | " + num(m.false_negative) + " | " + pct(m.faults(), run.peers.queries) + " | " +
            (m.method->can_fail ? num(m.failed) + " (" + num(m.failed_fc) + ")" : std::string("-")) + " | " +
            num(m.fp_attr.input) + " / " + num(m.fp_attr.rounding) + " / " + num(m.fp_attr.algorithmic) + " | " +
            num(m.fn_attr.input) + " / " + num(m.fn_attr.rounding) + " / " + num(m.fn_attr.algorithmic) + " |\n";
  return md;
}

std::string regression_table(const std::vector<RegressionRow>& rows, bool spatial) {
  std::string md;
  for (const auto& row : rows) {
    const std::string truth = row.truth == Verdict::FC      ? "FC"
                              : row.truth == Verdict::NotFC ? "not FC"
                                                            : "undecided";
    md += "| " + row.file + " | " + truth + " | " + (row.wrong.empty() ? "none" : row.wrong) + " |\n";
  }
  (void)spatial;
  return md;
}

std::string fuzz_sections(const ReportResult& r) {
  std::string md;
  if (r.fuzz) {
    md += prose("fuzz", {{"count", num(r.opt.fuzz_count)}, {"judge", r.methods.judge->name()}});
    md += fuzz_class_table(r.fz, false) + prose("regressions") + regression_table(r.regressions, false);
  }
  if (r.fuzz3) {
    md += prose("fuzz-spatial", {{"count", num(r.opt.fuzz_count_3d)}});
    md += fuzz_class_table(r.fz3, true) + prose("regressions-spatial") + regression_table(r.regressions3d, true);
  }
  return md;
}

std::string oracle_check_section(const ReportResult& r) {
  std::string md = prose("oracle-check", {{"sample", num(r.opt.oracle_sample)}});
  auto row = [&](const std::string& object, const CheckAgreement& a) {
    md += "| " + object + " | " + num(a.batch_agree) + " | " + num(a.sample) + " | " + num(a.gmp_agree) + " | " +
          num(a.qh_agree) + " | " + num(a.lp_agree) + " |\n";
  };
  for (const auto& run : r.runs) row(run.cmp.object, run.check);
  for (const auto& x : r.xruns)
    if (x.exact.checked) row(x.exact.object, x.check);
  md += prose("tiers");
  auto stage_rows = [&](const std::string& object, const TierRows& rows) {
    for (const auto& [name, c] : rows)
      md += "| " + object + " | " + name + " | " + num(c.interval) + " | " + num(c.error_free) + " | " +
            num(c.mpzf) + " | " + num(c.gmp) + " |\n";
  };
  for (const auto& run : r.runs) stage_rows(run.cmp.object, run.tiers);
  for (const auto& x : r.xruns) stage_rows(x.exact.object, x.tiers);
  return md;
}

}  // namespace

std::string fuzz_class_table(const fuzz::FuzzResult& fz, bool spatial) {
  std::string md = spatial ? "| class | grasps | FC | undecided |" : "| class | what | quadruples | FC |";
  std::string rule = spatial ? "|---|---:|---:|---:|" : "|---|---|---:|---:|";
  for (const auto& m : fz.classes[0].methods) md += " `" + m.name + "` |", rule += "---:|";
  md += "\n" + rule + "\n";
  for (const auto& c : fz.classes) {
    md += "| " + c.name + (spatial ? "" : " | " + c.what) + " | " + num(c.queries) + " | " + num(c.fc) + " |";
    if (spatial) md += " " + num(c.undecided) + " |";
    for (const auto& m : c.methods) md += " " + pct(m.faults(), c.queries - (spatial ? c.undecided : 0)) + " |";
    md += "\n";
  }
  return md;
}

std::string render_markdown(const ReportResult& r) {
  const std::string judge = r.methods.judge->name();
  std::string md = prose("intro", {{"corpus", r.opt.corpus_label}, {"objects", std::to_string(r.objects)}, {"judge", judge}});
  md += table41(r) + prose("table41-note") + fault_table(r, false);
  md += prose("table42-note", {{"judge", judge}, {"wrench_reference", wrench_reference(r)->name()}});
  md += fault_table(r, true) + "\n";
  if (!r.xruns.empty()) md += exact_geometry_section(r) + "\n";
  md += faults_in_detail(r);
  if (r.opt.peer_sample) md += peer_table(r);
  md += fuzz_sections(r) + oracle_check_section(r);
  if (r.objects3d) md += render_markdown_3d(r);
  return md + prose("how-to-read");
}

}  // namespace fcv::report
