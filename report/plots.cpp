// report/plots.cpp — see plots.hpp: the one writer of the plots JSON, and the report's plots (every planar and
// spatial corpus object with the per-contact fault counts of each float method of its runs, the fuzz classes of
// both dimensions, the precision sweep, a summary table).
#include "report/plots.hpp"

#include <cstdio>

#include "report/report_result.hpp"

namespace fcv::report {

namespace {

void object_json(Json& j, const PlotObject& o) {
  j.begin_object();
  j.field("object", o.object);
  j.field("file", o.file);
  j.field("dim", static_cast<std::uint64_t>(o.dim));
  j.field("mu", o.mu);
  for (int part = 0; part < 2; ++part) {
    j.key(part == 0 ? "points" : "normals");
    j.begin_array();
    for (const auto& c : o.contacts) {
      j.begin_array();
      for (int d = 0; d < o.dim; ++d) j.value(part == 0 ? c.p[d] : c.n[d]);
      j.end_array();
    }
    j.end_array();
  }
  j.field("queries", o.queries);
  j.key("methods");
  j.begin_array();
  for (const auto& m : o.methods) {
    j.begin_object();
    j.field("name", m.name);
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
    for (const auto& e : m.examples) {
      j.begin_object();
      j.key("quad");
      j.begin_array();
      for (auto x : e.quad) j.value(static_cast<std::uint64_t>(x));
      j.end_array();
      j.field("oracle", e.oracle_fc ? "fc" : "not-fc");
      j.field("said", e.oracle_fc ? "not-fc" : "fc");
      j.field("reproducer", e.reproducer);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void fuzz_json(Json& j, const std::vector<PlotFuzzClass>& fuzz) {
  j.key("fuzz");
  j.begin_array();
  for (const auto& c : fuzz) {
    j.begin_object();
    j.field("class", c.name);
    j.field("queries", c.queries);
    j.key("methods");
    j.begin_array();
    for (const auto& m : c.methods) {
      j.begin_object();
      j.field("name", m.name);
      j.field("false_positive", m.false_positive);
      j.field("false_negative", m.false_negative);
      j.field("failed", m.failed);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
}

void table_json(Json& j, const PlotTable& t) {
  j.begin_object();
  j.field("title", t.title);
  j.key("header");
  j.begin_array();
  for (const auto& h : t.header) j.value(h);
  j.end_array();
  j.key("rows");
  j.begin_array();
  for (const auto& row : t.rows) {
    j.begin_array();
    for (const auto& v : row) j.value(v);
    j.end_array();
  }
  j.end_array();
  j.end_object();
}

// One object of the report: the float methods of its runs that have per-contact counts.
PlotObject report_object(const ContactSet& cs, const std::vector<const CompareResult*>& runs) {
  PlotObject o{cs.object, cs.file, cs.dim, cs.mu, cs.contacts, runs.empty() ? 0 : runs[0]->queries, {}};
  for (const CompareResult* c : runs)
    for (const auto& m : c->methods) {
      if (m.method->info.tier != Tier::Float || m.fp_per_contact.size() != cs.size()) continue;
      PlotMethod pm{m.method->name() + (c->sampled ? " (sample)" : ""), m.false_positive, m.false_negative,
                    m.boundary_faults, m.fp_per_contact, m.fn_per_contact, {}};
      for (std::size_t e = 0; e < m.examples.size(); ++e) pm.examples.push_back({m.examples[e], m.example_truth[e], ""});
      o.methods.push_back(std::move(pm));
    }
  return o;
}

void add_fuzz(Plots& p, const fuzz::FuzzResult& fz, const char* prefix) {
  for (const auto& c : fz.classes) {
    PlotFuzzClass fc{std::string(prefix) + c.name, c.queries - c.undecided, {}};
    for (const auto& m : c.methods) fc.methods.push_back({m.name, m.false_positive, m.false_negative, m.hull_failed});
    p.fuzz.push_back(std::move(fc));
  }
}

PlotTable summary_table(const ReportResult& r) {
  PlotTable t{"Faults on all quadruples of each planar corpus object", {"object", "method", "FC", "FP", "FN", "fault ratio"}, {}};
  char b[64];
  for (const auto& run : r.runs)
    for (const auto& m : run.cmp.methods) {
      if (m.method->info.tier != Tier::Float) continue;
      std::snprintf(b, sizeof b, "%.6g", run.cmp.queries ? double(m.faults()) / double(run.cmp.queries) : 0.0);
      t.rows.push_back({run.cmp.object, m.method->name(), std::to_string(m.fc), std::to_string(m.false_positive),
                        std::to_string(m.false_negative), b});
    }
  return t;
}

}  // namespace

void sweep_json(Json& j, const std::vector<SweepLine>& sweep) {
  j.begin_array();
  for (const auto& l : sweep) {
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
}

std::string plots_json(const Plots& p) {
  Json j;
  j.begin_object();
  j.field("title", p.title);
  j.key("objects");
  j.begin_array();
  for (const auto& o : p.objects) object_json(j, o);
  j.end_array();
  fuzz_json(j, p.fuzz);
  j.key("sweep");
  sweep_json(j, p.sweep);
  j.key("tables");
  j.begin_array();
  for (const auto& t : p.tables) table_json(j, t);
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

Plots report_plots(const ReportResult& r, const std::vector<ContactSet>& objects,
                   const std::vector<ContactSet>& objects3d) {
  Plots p;
  p.title = "fcv report: " + r.opt.corpus_label;
  for (const auto* set : {&objects, &objects3d})
    for (const ContactSet& cs : *set) {
      std::vector<const CompareResult*> runs;
      for (const auto& run : r.runs)
        if (run.cmp.object == cs.object && run.cmp.file == cs.file) runs.push_back(&run.cmp);
      for (const auto& c : r.external)
        if (c.object == cs.object && c.file == cs.file) runs.push_back(&c);
      if (!runs.empty()) p.objects.push_back(report_object(cs, runs));
    }
  if (r.fuzz) add_fuzz(p, r.fz, "2d/");
  if (r.fuzz3) add_fuzz(p, r.fz3, "3d/");
  p.sweep = r.sweep;
  p.tables.push_back(summary_table(r));
  return p;
}

}  // namespace fcv::report
