// report/plots.cpp — the plots JSON of `fcv report` (docs/cli.md §Pictures): every planar corpus object with the
// per-contact fault counts of each report float method (and of the external methods on their sample), the fuzz
// classes' fault ratios (both dimensions), the precision sweep, and a summary table; scripts/fcv_plots.py draws it.
#include <cstdio>

#include "report/report_result.hpp"

namespace fcv::report {

namespace {

void object_json(Json& j, const ContactSet& cs, const std::vector<const CompareResult*>& runs) {
  j.begin_object();
  j.field("object", cs.object);
  j.field("file", cs.file);
  j.field("dim", static_cast<std::uint64_t>(cs.dim));
  j.field("mu", cs.mu);
  for (int part = 0; part < 2; ++part) {
    j.key(part == 0 ? "points" : "normals");
    j.begin_array();
    for (const auto& c : cs.contacts) {
      j.begin_array();
      for (int d = 0; d < cs.dim; ++d) j.value(part == 0 ? c.p[d] : c.n[d]);
      j.end_array();
    }
    j.end_array();
  }
  j.field("queries", runs.empty() ? std::uint64_t{0} : runs[0]->queries);
  j.key("methods");
  j.begin_array();
  for (const CompareResult* c : runs)
    for (const auto& m : c->methods) {
      if (m.method->info.tier != Tier::Float || m.fp_per_contact.size() != cs.size()) continue;
      j.begin_object();
      j.field("name", m.method->name() + (c->sampled ? " (sample)" : ""));
      j.field("false_positive", m.false_positive);
      j.field("false_negative", m.false_negative);
      j.field("boundary_faults", m.boundary_faults);
      for (int part = 0; part < 2; ++part) {
        j.key(part == 0 ? "fp_per_contact" : "fn_per_contact");
        j.begin_array();
        for (auto v : part == 0 ? m.fp_per_contact : m.fn_per_contact) j.value(v);
        j.end_array();
      }
      j.key("examples");
      j.begin_array();
      for (std::size_t e = 0; e < m.examples.size(); ++e) {
        j.begin_object();
        j.key("quad");
        j.begin_array();
        for (auto x : m.examples[e]) j.value(static_cast<std::uint64_t>(x));
        j.end_array();
        j.field("oracle", m.example_truth[e] ? "fc" : "not-fc");
        j.field("said", m.example_truth[e] ? "not-fc" : "fc");
        j.field("reproducer", "");
        j.end_object();
      }
      j.end_array();
      j.end_object();
    }
  j.end_array();
  j.end_object();
}

void fuzz_classes_json(Json& j, const fuzz::FuzzResult& fz, const char* prefix) {
  for (const auto& c : fz.classes) {
    j.begin_object();
    j.field("class", std::string(prefix) + c.name);
    j.field("queries", c.queries - c.undecided);
    j.key("methods");
    j.begin_array();
    for (const auto& m : c.methods) {
      j.begin_object();
      j.field("name", m.name);
      j.field("false_positive", m.false_positive);
      j.field("false_negative", m.false_negative);
      j.field("failed", m.hull_failed);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
}

void summary_table_json(Json& j, const ReportResult& r) {
  j.begin_object();
  j.field("title", "Faults on all quadruples of each planar corpus object");
  j.key("header");
  j.begin_array();
  for (const char* h : {"object", "method", "FC", "FP", "FN", "fault ratio"}) j.value(h);
  j.end_array();
  j.key("rows");
  j.begin_array();
  char b[64];
  for (const auto& run : r.runs)
    for (const auto& m : run.cmp.methods) {
      if (m.method->info.tier != Tier::Float) continue;
      std::snprintf(b, sizeof b, "%.6g", run.cmp.queries ? double(m.faults()) / double(run.cmp.queries) : 0.0);
      j.begin_array();
      for (const std::string& v : {run.cmp.object, m.method->name(), std::to_string(m.fc),
                                   std::to_string(m.false_positive), std::to_string(m.false_negative), std::string(b)})
        j.value(v);
      j.end_array();
    }
  j.end_array();
  j.end_object();
}

}  // namespace

std::string plots_json(const ReportResult& r, const std::vector<ContactSet>& objects,
                       const std::vector<ContactSet>& objects3d) {
  Json j;
  j.begin_object();
  j.field("title", "fcv report: " + r.opt.corpus_label);
  j.key("objects");
  j.begin_array();
  for (const auto* set : {&objects, &objects3d})
    for (const ContactSet& cs : *set) {
      std::vector<const CompareResult*> runs;
      for (const auto& run : r.runs)
        if (run.cmp.object == cs.object && run.cmp.file == cs.file) runs.push_back(&run.cmp);
      for (const auto& c : r.external)
        if (c.object == cs.object && c.file == cs.file) runs.push_back(&c);
      if (!runs.empty()) object_json(j, cs, runs);
    }
  j.end_array();
  j.key("fuzz");
  j.begin_array();
  if (r.fuzz) fuzz_classes_json(j, r.fz, "2d/");
  if (r.fuzz3) fuzz_classes_json(j, r.fz3, "3d/");
  j.end_array();
  j.key("sweep");
  j.begin_array();
  for (const auto& l : r.sweep) {
    j.begin_object();
    j.field("method", l.method);
    j.field("what", l.what);
    j.key("points");
    j.begin_array();
    for (const auto& p : l.points) {
      j.begin_object();
      j.field("precision", p.precision);
      j.field("bits", p.bits);
      j.field("queries", p.queries);
      j.field("faults", p.faults);
      j.field("rounding", p.rounding);
      j.field("algorithmic", p.algorithmic);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("tables");
  j.begin_array();
  summary_table_json(j, r);
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

}  // namespace fcv::report
