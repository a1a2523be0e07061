// gate/outputs.cpp — what `fcv gate` writes (docs/gate.md §Outputs): the one-screen summary, JUnit XML (one
// test case per object × method and class × method; a failure carries its reasons and the reproducers as contacts
// files), GitHub Actions annotations, the gate JSON, the baseline, and the plots JSON of scripts/fcv_plots.py.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gate/gate.hpp"
#include "model/contacts_io.hpp"
#include "report/plots.hpp"

namespace fcv::gate {

namespace {

std::string xml(const std::string& s) {
  std::string o;
  for (unsigned char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (c < 0x20 && c != '\n' && c != '\t' && c != '\r') o += "?";  // not allowed in XML 1.0
        else o += static_cast<char>(c);
    }
  }
  return o;
}

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::string counts_line(const Case& k) {
  std::string s = std::to_string(k.faults) + " faults in " + std::to_string(k.queries) + " grasps (ratio " +
                  num(k.fault_ratio) + "; FP " + std::to_string(k.false_positive) + ", FN " +
                  std::to_string(k.false_negative) + ")";
  if (k.boundary != "undeclared")
    s += ", boundary faults " + std::to_string(k.boundary_faults) + " of " + std::to_string(k.boundary_grasps) +
         " boundary grasps (convention " + k.boundary + ")";
  s += ", failures " + std::to_string(k.failures);
  return s;
}

// The failure text: reasons, then each reproducer as a file and the command that shrinks it.
std::string failure_text(const Case& k) {
  std::string s;
  for (const auto& r : k.reasons) s += r + "\n";
  s += counts_line(k) + "\n";
  for (const auto& rep : k.reproducers) {
    s += "\nreproducer (" + rep.kind + ")" + (rep.file.empty() ? "" : ": " + rep.file) + "\n";
    s += rep.contacts;
    std::string cmd = k.shrink;
    const auto at = cmd.find("FILE");
    if (at != std::string::npos && !rep.file.empty()) cmd.replace(at, 4, rep.file);
    s += "shrink it (from the config's directory): " + cmd + "\n";
  }
  return s;
}

}  // namespace

std::string gate_summary(const GateResult& r) {
  std::string s = "fcv gate: " + r.name + " (" + r.config + ")" + (r.baseline_used ? ", against the baseline" : "") + "\n";
  char b[512];
  for (const auto& k : r.cases) {
    std::snprintf(b, sizeof b, "%s %-6s %-28s %-16s faults %llu/%llu (%s)", k.failed() ? "FAIL" : "ok  ",
                  k.suite.c_str(), k.object.c_str(), k.method.c_str(), (unsigned long long)k.faults,
                  (unsigned long long)k.queries, num(k.fault_ratio).c_str());
    s += b;
    if (k.boundary != "undeclared") s += " boundary " + std::to_string(k.boundary_faults);
    if (k.failures) s += " failures " + std::to_string(k.failures);
    s += "\n";
    for (const auto& why : k.reasons) s += "       " + why + "\n";
  }
  for (const auto& bug : r.bugs) s += "BUG  " + bug + "\n";
  std::snprintf(b, sizeof b, "fcv gate: %zu of %zu test cases failed%s\n", r.failures(), r.cases.size(),
                r.bugs.empty() ? "" : "; fcv found a bug in its own exact paths");
  return s + b;
}

std::string gate_junit(const GateResult& r, bool timing) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<testsuites name=\"" << xml(r.name) << "\" tests=\"" << r.cases.size() + (r.bugs.empty() ? 0 : 1)
    << "\" failures=\"" << r.failures() + (r.bugs.empty() ? 0 : 1) << "\">\n";
  for (const char* suite : {"corpus", "fuzz"}) {
    std::size_t n = 0, f = 0;
    for (const auto& k : r.cases)
      if (k.suite == suite) ++n, f += k.failed();
    if (!n) continue;
    o << "  <testsuite name=\"fcv." << suite << "\" tests=\"" << n << "\" failures=\"" << f << "\">\n";
    for (const auto& k : r.cases) {
      if (k.suite != suite) continue;
      o << "    <testcase classname=\"fcv." << suite << "." << xml(k.object) << "\" name=\"" << xml(k.method) << "\"";
      if (timing) o << " time=\"" << num(k.seconds) << "\"";
      o << ">\n";
      if (k.failed()) {
        o << "      <failure type=\"" << (r.baseline_used && k.has_baseline ? "regression" : "threshold")
          << "\" message=\"" << xml(k.object + " / " + k.method + ": " + k.reasons.front()) << "\">"
          << xml(failure_text(k)) << "</failure>\n";
      }
      o << "      <system-out>" << xml(counts_line(k)) << "</system-out>\n";
      o << "    </testcase>\n";
    }
    o << "  </testsuite>\n";
  }
  if (!r.bugs.empty()) {
    o << "  <testsuite name=\"fcv.exact-paths\" tests=\"1\" failures=\"1\">\n    <testcase classname=\"fcv.exact-paths\" "
         "name=\"agree\">\n      <failure type=\"bug\" message=\"exact paths of fcv disagree\">";
    for (const auto& b : r.bugs) o << xml(b) << "\n";
    o << "</failure>\n    </testcase>\n  </testsuite>\n";
  }
  o << "</testsuites>\n";
  return o.str();
}

std::string gate_annotations(const GateResult& r) {
  // workflow commands: '%', CR and LF escaped in the message, also ':' and ',' in properties
  auto esc = [](const std::string& s, bool prop) {
    std::string o;
    for (char c : s) {
      if (c == '%') o += "%25";
      else if (c == '\r') o += "%0D";
      else if (c == '\n') o += "%0A";
      else if (prop && c == ':') o += "%3A";
      else if (prop && c == ',') o += "%2C";
      else o += c;
    }
    return o;
  };
  std::string s;
  for (const auto& k : r.cases) {
    if (!k.failed()) continue;
    std::string msg;
    for (const auto& why : k.reasons) msg += why + "\n";
    if (!k.reproducers.empty() && !k.reproducers[0].file.empty()) msg += "reproducer: " + k.reproducers[0].file;
    s += "::error file=" + esc(r.config, true) + ",title=" + esc("fcv gate: " + k.object + " / " + k.method, true) +
         "::" + esc(msg, false) + "\n";
  }
  for (const auto& b : r.bugs) s += "::error title=fcv gate%3A BUG::" + esc(b, false) + "\n";
  return s;
}

void gate_json(Json& j, const GateResult& r, bool timing) {
  j.begin_object();
  j.field("gate", r.name);
  j.field("config", r.config);
  j.field("status", r.status() == 0 ? "pass" : "fail");
  j.field("baseline", r.baseline_used);
  if (timing) j.field("seconds", r.seconds);
  j.field("failed_cases", static_cast<std::uint64_t>(r.failures()));
  j.key("bugs");
  j.begin_array();
  for (const auto& b : r.bugs) j.value(b);
  j.end_array();
  j.key("cases");
  j.begin_array();
  for (const auto& k : r.cases) {
    j.begin_object();
    j.field("suite", k.suite);
    j.field("object", k.object);
    j.field("method", k.method);
    j.field("contract", k.contract);
    j.field("boundary_convention", k.boundary);
    j.field("status", k.failed() ? "fail" : "pass");
    j.field("queries", k.queries);
    j.field("faults", k.faults);
    j.field("fault_ratio", k.fault_ratio);
    j.field("false_positive", k.false_positive);
    j.field("false_negative", k.false_negative);
    j.field("soundness_violations", k.soundness_violations);
    j.field("boundary_grasps", k.boundary_grasps);
    j.field("boundary_faults", k.boundary_faults);
    j.field("failures", k.failures);
    j.key("attribution");
    j.begin_object();
    j.field("false_positive_input", k.fp_input);
    j.field("false_negative_input", k.fn_input);
    j.end_object();
    if (timing) j.field("seconds", k.seconds);
    j.key("reasons");
    j.begin_array();
    for (const auto& why : k.reasons) j.value(why);
    j.end_array();
    j.key("reproducers");
    j.begin_array();
    for (const auto& rep : k.reproducers) {
      j.begin_object();
      j.field("kind", rep.kind);
      j.field("file", rep.file);
      j.key("quad");
      j.begin_array();
      for (auto c : rep.quad) j.value(static_cast<std::uint64_t>(c));
      j.end_array();
      j.field("contacts", rep.contacts);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

std::string baseline_json(const GateResult& r) {
  Json j;
  j.begin_object();
  j.field("fcv_gate_baseline", static_cast<std::uint64_t>(1));
  j.field("gate", r.name);
  j.key("cases");
  j.begin_object();
  for (const auto& k : r.cases) {
    j.key(k.id());
    j.begin_object();
    j.field("queries", k.queries);
    j.field("faults", k.faults);
    j.field("boundary_faults", k.boundary_faults);
    j.field("failures", k.failures);
    j.end_object();
  }
  j.end_object();
  j.end_object();
  return j.str() + "\n";
}

void apply_baseline(const std::string& path, GateResult& r) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot read file (write it with --update-baseline)");
  nlohmann::json b;
  try {
    b = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not a gate baseline: ") + e.what());
  }
  if (!b.is_object() || !b.contains("fcv_gate_baseline") || !b.contains("cases") || !b["cases"].is_object())
    throw InputError(path, 0, "not a gate baseline (fcv gate --update-baseline writes one)");
  for (auto& k : r.cases) {
    if (!b["cases"].contains(k.id())) continue;
    const auto& e = b["cases"][k.id()];
    try {
      k.base_queries = e.at("queries").get<std::uint64_t>();
      k.base_faults = e.at("faults").get<std::uint64_t>();
      k.base_boundary_faults = e.at("boundary_faults").get<std::uint64_t>();
      k.base_failures = e.at("failures").get<std::uint64_t>();
    } catch (const nlohmann::json::exception&) {
      throw InputError(path, 0, "case '" + k.id() + "': queries, faults, boundary_faults and failures are whole numbers");
    }
    k.has_baseline = true;
  }
}

std::string gate_plots_json(const GateResult& r) {
  report::Plots p;
  p.title = "fcv gate: " + r.name;
  for (const auto& ob : r.objects) {
    report::PlotObject o{ob.object, ob.file, ob.dim, ob.mu, ob.contacts, 0, {}};
    for (const auto& k : r.cases) {
      if (k.suite != "corpus" || k.object != ob.object) continue;
      o.queries = k.queries;
      report::PlotMethod m{k.method, k.false_positive, k.false_negative, k.boundary_faults, k.fp_per_contact,
                           k.fn_per_contact, {}};
      for (const auto& rep : k.reproducers) m.examples.push_back({rep.quad, rep.kind == "false negative", rep.file});
      o.methods.push_back(std::move(m));
    }
    p.objects.push_back(std::move(o));
  }
  for (const auto& k : r.cases) {
    if (k.suite != "fuzz") continue;
    if (p.fuzz.empty() || p.fuzz.back().name != k.object) p.fuzz.push_back({k.object, k.queries, {}});
    p.fuzz.back().methods.push_back({k.method, k.false_positive, k.false_negative, k.failures});
  }
  report::PlotTable t{"Test cases", {"suite", "object", "method", "status", "faults", "grasps", "ratio",
                                     "boundary faults", "failures"}, {}};
  for (const auto& k : r.cases)
    t.rows.push_back({k.suite, k.object, k.method, k.failed() ? "FAIL" : "ok", std::to_string(k.faults),
                      std::to_string(k.queries), num(k.fault_ratio), std::to_string(k.boundary_faults),
                      std::to_string(k.failures)});
  p.tables.push_back(std::move(t));
  return report::plots_json(p);
}

}  // namespace fcv::gate
