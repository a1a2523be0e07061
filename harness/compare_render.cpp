// harness/compare_render.cpp — see compare_render.hpp.
#include "harness/compare_render.hpp"

#include <cstdio>

namespace fcv {

namespace {

double ratio(std::uint64_t a, std::uint64_t q) { return q ? static_cast<double>(a) / static_cast<double>(q) : 0.0; }

std::string pct(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5f", x * 100.0);
  return b;
}

// The fields every compare document opens with, in the contract's order.
void head_json(Json& j, const CompareResult& r) {
  j.key("input");
  j.begin_object();
  j.field("file", r.file);
  j.field("object", r.object);
  j.field("dim", r.dim);
  j.field("n", r.n);
  j.field("mu", r.mu);
  j.end_object();
  j.field("queries", r.queries);
  if (r.sampled) {
    j.key("sample");
    j.begin_object();
    j.field("count", r.queries);
    j.field("seed", r.seed);
    j.end_object();
  }
  j.field("oracle", r.oracle->name());
  j.field("oracle_fc", r.oracle_fc);
}

void identity_json(Json& j, const Method& m) {
  j.field("name", m.name());
  j.field("tier", tier_name(m.info.tier));
  j.field("contract", contract_name(m.info.contract));
  j.field("source", m.info.source);
}

void faults_per_fc_json(Json& j, std::uint64_t faults, std::uint64_t oracle_fc) {
  j.key("faults_per_fc");
  if (oracle_fc) j.value(static_cast<double>(faults) / static_cast<double>(oracle_fc));
  else j.null();
}

void seconds_json(Json& j, double s, bool with_timing) {
  if (with_timing) j.field("seconds", s);
  else j.key("seconds"), j.null();
}

void tail_json(Json& j, const CompareResult& r, const MethodResult& m) {
  if (r.geometry.present)
    geometry_method_json(j, m.geo_false_positive, m.geo_false_negative, m.geo_faults(), r.queries, m.geo_boundary_fc);
  j.key("examples");
  json_quads(j, m.examples);
}

void branches_json(Json& j, const std::map<std::string, std::uint64_t>& b) {
  j.key("soundness_violations_by_branch");
  j.begin_object();
  for (const auto& [k, v] : b) j.field(k, v);
  j.end_object();
}

bool external(const MethodResult& m) { return m.method->info.has_tag("external"); }

// An external method's attribution (docs/external-methods.md §Attribution): input (when it reports its wrenches)
// and the rest; fcv cannot tell rounding from algorithm in code it does not have.
void external_attribution_json(Json& j, const MethodResult& m) {
  j.key("attribution");
  j.begin_object();
  for (int s = 0; s < 2; ++s) {
    const Attribution& a = s == 0 ? m.fp_attr : m.fn_attr;
    j.key(s == 0 ? "false_positive" : "false_negative");
    j.begin_object();
    j.field("input", a.input);
    j.field("rest", a.rounding + a.algorithmic);
    j.end_object();
  }
  j.end_object();
}

// A declared boundary convention: the boundary grasps, judged apart.
void boundary_json(Json& j, const MethodResult& m) {
  j.field("boundary_convention", boundary_name(m.method->info.boundary));
  if (!m.boundary_declared) return;
  j.key("boundary");
  j.begin_object();
  j.field("grasps", m.boundary_grasps);
  j.field("fc", m.boundary_fc);
  j.field("faults", m.boundary_faults);
  j.key("examples");
  json_quads(j, m.boundary_examples);
  j.end_object();
}

// planar: attribution input / rounding / algorithmic, and the float-wrench reference
void planar_attribution_json(Json& j, const CompareResult& r, const MethodResult& m) {
  if (external(m)) {
    external_attribution_json(j, m);
    if (!m.float_wrench) return;  // it reports no wrenches
  } else {
    j.key("attribution");
    j.begin_object();
    for (int s = 0; s < 2; ++s) {
      const Attribution& a = s == 0 ? m.fp_attr : m.fn_attr;
      j.key(s == 0 ? "false_positive" : "false_negative");
      j.begin_object();
      j.field("input", a.input);
      j.field("rounding", a.rounding);
      j.field("algorithmic", a.algorithmic);
      j.end_object();
    }
    j.end_object();
  }
  j.key("float_wrench_reference");
  j.begin_object();
  j.field("fc", m.fw_fc);
  j.field("false_positive", m.fw_false_positive);
  j.field("false_negative", m.fw_false_negative);
  j.field("fault_ratio", ratio(m.fw_false_positive + m.fw_false_negative, r.queries));
  j.end_object();
}

void planar_method_json(Json& j, const CompareResult& r, const MethodResult& m, bool with_timing) {
  j.begin_object();
  identity_json(j, *m.method);
  j.field("fc", m.fc);
  j.field("false_positive", m.false_positive);
  j.field("false_negative", m.false_negative);
  j.field("fault_ratio", ratio(m.faults(), r.queries));
  faults_per_fc_json(j, m.faults(), r.oracle_fc);
  seconds_json(j, m.seconds, with_timing);
  j.field("hull_failed", m.failed);
  if (m.method->can_fail) j.field("hull_failed_fc", m.failed_fc);
  if (m.attributed) planar_attribution_json(j, r, m);
  if (m.method->info.boundary != Boundary::Undeclared) boundary_json(j, m);
  tail_json(j, r, m);
  j.end_object();
}

void planar_json(Json& j, const CompareResult& r, bool with_timing) {
  j.begin_object();
  head_json(j, r);
  if (with_timing) j.field("oracle_seconds", r.oracle_seconds);
  j.key("methods");
  j.begin_array();
  for (const auto& m : r.methods) planar_method_json(j, r, m, with_timing);
  j.end_array();
  if (r.geometry.present) geometry_reference_json(j, r.geometry, r.queries, with_timing);
  if (r.checked) {
    j.key("oracle_check");
    oracle_check_json(j, r.check);
  }
  if (with_timing) {  // how the run's work went, like its times: a sharded run's parts repeat their precomputation
    j.key("stages");
    j.begin_object();
    for (const auto& [name, c] : r.stages) {
      j.key(name);
      stages_json(j, c);
    }
    j.end_object();
  }
  j.end_object();
}

// A sufficient condition's accepted FC grasps (its claims the oracle confirms), the counterpart of a filter's
// rejected not-FC grasps: coverage = accepted FC / FC (docs/faults.md §Contracts).
std::uint64_t accepted_fc(const MethodResult& m) { return m.fc - m.false_positive - m.fc_on_undecided; }
void sufficient_json(Json& j, const CompareResult& r, const MethodResult& m) {
  j.field("soundness_violations", m.false_positive);
  j.key("coverage");
  if (r.oracle_fc) j.value(ratio(accepted_fc(m), r.oracle_fc));
  else j.null();
}

// spatial: a filter's soundness, specificity and exact evaluation
void filter_json(Json& j, const CompareResult& r, const MethodResult& m, bool with_timing) {
  j.field("soundness_violations", m.false_negative);
  j.key("specificity");
  if (r.oracle_not_fc) j.value(ratio(m.rejected_not_fc, r.oracle_not_fc));
  else j.null();
  branches_json(j, m.violations_by_branch);
  if (!m.exact.present) return;
  const ExactEvaluation& e = m.exact;
  j.key("exact_evaluation");
  j.begin_object();
  j.field("disagreements_with_float", e.float_vs_exact);
  j.field("soundness_violations", e.soundness_violations);
  j.field("undecided", e.stages.undecided);
  j.key("stages");
  stages_json(j, e.stages);
  j.key("specificity");
  if (r.oracle_not_fc) j.value(ratio(e.rejected_not_fc, r.oracle_not_fc));
  else j.null();
  branches_json(j, e.violations_by_branch);
  if (with_timing) j.field("seconds", e.seconds);
  j.end_object();
}

void spatial_method_json(Json& j, const CompareResult& r, const MethodResult& m, bool with_timing) {
  const Method& me = *m.method;
  j.begin_object();
  identity_json(j, me);
  j.field("fc", m.fc);
  if (&me == r.oracle || me.certify) j.field("undecided", m.failed);
  else j.field(failure_name(me.failure), m.failed);
  j.field("false_positive", m.false_positive);
  j.field("false_negative", m.false_negative);
  j.field("fault_ratio", ratio(m.faults(), r.queries));
  j.field("compared", r.queries - r.oracle_undecided);
  faults_per_fc_json(j, m.faults(), r.oracle_fc);
  j.field("fc_where_oracle_undecided", m.fc_on_undecided);
  if (me.filter()) filter_json(j, r, m, with_timing);
  if (me.info.contract == Contract::Sufficient) sufficient_json(j, r, m);
  if (m.attributed && external(m)) external_attribution_json(j, m);
  else if (m.attributed) {
    j.key("attribution");
    j.begin_object();
    for (int s = 0; s < 2; ++s) {
      const Attribution& a = s == 0 ? m.fp_attr : m.fn_attr;
      j.key(s == 0 ? "false_positive" : "false_negative");
      j.begin_object();
      j.field("rounding", a.rounding);
      j.field(me.persists_label, a.algorithmic);
      j.end_object();
    }
    j.end_object();
  }
  seconds_json(j, m.seconds, with_timing);
  if (me.info.boundary != Boundary::Undeclared) boundary_json(j, m);
  tail_json(j, r, m);
  j.end_object();
}

void spatial_json(Json& j, const CompareResult& r, bool with_timing) {
  j.begin_object();
  head_json(j, r);
  j.field("oracle_not_fc", r.oracle_not_fc);
  j.field("oracle_undecided", r.oracle_undecided);
  if (r.checked) {
    j.key("oracle_check");
    j.begin_object();
    j.field("fc_grasps", r.spatial_check.fc_grasps);
    j.field("corrected_filter_exactly", r.spatial_check.evaluated);
    j.field("undecided", r.spatial_check.undecided);
    j.field("disagreements", r.spatial_check.violations);
    j.end_object();
  }
  if (with_timing) j.field("oracle_seconds", r.oracle_seconds);
  if (!r.certificate_stages.empty()) {
    j.key("certificate_stages");
    j.begin_object();
    for (const auto& [k, v] : r.certificate_stages) j.field(k, v);
    j.end_object();
  }
  j.key("methods");
  j.begin_array();
  for (const auto& m : r.methods) spatial_method_json(j, r, m, with_timing);
  j.end_array();
  if (r.geometry.present) geometry_reference_json(j, r.geometry, r.queries, with_timing);
  j.end_object();
}

std::vector<GeometryRow> geometry_rows(const CompareResult& r) {
  std::vector<GeometryRow> rows;
  for (const auto& m : r.methods)
    rows.push_back({m.method->name(), m.fc, m.geo_false_positive, m.geo_false_negative, m.geo_faults(), m.geo_boundary_fc});
  return rows;
}

// The table's line under an external method: its attribution and its boundary grasps.
std::string external_lines(const MethodResult& m) {
  if (!external(m)) return "";
  char b[400];
  std::snprintf(b, sizeof b, "  %s (external, %s): attribution FP input %llu, rest %llu; FN input %llu, rest %llu\n",
                m.method->name().c_str(), m.method->info.source.c_str(), (unsigned long long)m.fp_attr.input,
                (unsigned long long)(m.fp_attr.rounding + m.fp_attr.algorithmic), (unsigned long long)m.fn_attr.input,
                (unsigned long long)(m.fn_attr.rounding + m.fn_attr.algorithmic));
  std::string s = b;
  if (m.boundary_declared) {
    std::snprintf(b, sizeof b, "  %s: boundary convention %s; %llu boundary grasps, FC on %llu, boundary faults %llu\n",
                  m.method->name().c_str(), boundary_name(m.method->info.boundary),
                  (unsigned long long)m.boundary_grasps, (unsigned long long)m.boundary_fc,
                  (unsigned long long)m.boundary_faults);
    s += b;
  }
  return s;
}

std::string planar_row(const CompareResult& r, const MethodResult& m) {
  std::string attr = "-";
  if (m.attributed && !external(m)) {
    char a[160];
    std::snprintf(a, sizeof a, "FP %llu/%llu/%llu  FN %llu/%llu/%llu", (unsigned long long)m.fp_attr.input,
                  (unsigned long long)m.fp_attr.rounding, (unsigned long long)m.fp_attr.algorithmic,
                  (unsigned long long)m.fn_attr.input, (unsigned long long)m.fn_attr.rounding,
                  (unsigned long long)m.fn_attr.algorithmic);
    attr = a;
  }
  const std::string failed = m.method->can_fail ? std::to_string(m.failed) : "-";
  char b[512];
  std::snprintf(b, sizeof b, "%-18s %-6s %-10s %12llu %10llu %10llu %12s %9.3f %11s  %s\n", m.method->name().c_str(),
                tier_name(m.method->info.tier), contract_name(m.method->info.contract), (unsigned long long)m.fc,
                (unsigned long long)m.false_positive, (unsigned long long)m.false_negative,
                pct(ratio(m.faults(), r.queries)).c_str(), m.seconds, failed.c_str(), attr.c_str());
  return b + external_lines(m);
}

std::string stages_text(const CompareResult& r) {
  std::string s;
  char b[512];
  for (const auto& [name, c] : r.stages) {
    std::snprintf(b, sizeof b,
                  "stages of %s: interval %llu, error-free %llu, Mpzf %llu, GMP %llu, CORE %llu, undecided %llu\n",
                  name.c_str(), (unsigned long long)c.interval, (unsigned long long)c.error_free,
                  (unsigned long long)c.mpzf, (unsigned long long)c.gmp, (unsigned long long)c.core,
                  (unsigned long long)c.undecided);
    s += b;
  }
  return s;
}

std::string planar_table(const CompareResult& r) {
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b, "%s: object %s, n = %llu, queries = %llu (%s), oracle %s: %llu FC\n", r.file.c_str(),
                r.object.c_str(), static_cast<unsigned long long>(r.n), static_cast<unsigned long long>(r.queries),
                r.sampled ? "a fixed-seed sample of distinct quadruples" : "all C(n,4) quadruples",
                r.oracle->name().c_str(), static_cast<unsigned long long>(r.oracle_fc));
  s += b;
  std::snprintf(b, sizeof b, "%-18s %-6s %-10s %12s %10s %10s %12s %9s %11s  %s\n", "method", "tier", "contract",
                "fc", "FP", "FN", "fault %", "seconds", "hull failed",
                "attribution FP / FN (input, rounding, algorithmic)");
  s += b;
  for (const auto& m : r.methods) s += planar_row(r, m);
  if (r.geometry.present) s += geometry_reference_text(r.geometry, r.file, r.queries, geometry_rows(r));
  if (r.checked) s += oracle_check_text(r.check);
  return s + stages_text(r);
}

std::string spatial_row(const CompareResult& r, const MethodResult& m) {
  const Method& me = *m.method;
  std::string attr = "-";
  if (m.attributed && !external(m)) {
    char a[200];
    std::snprintf(a, sizeof a, "FP %llu/%llu  FN %llu/%llu (%s)", (unsigned long long)m.fp_attr.rounding,
                  (unsigned long long)m.fp_attr.algorithmic, (unsigned long long)m.fn_attr.rounding,
                  (unsigned long long)m.fn_attr.algorithmic, me.persists_label.c_str());
    attr = a;
  }
  std::string sv = "-";
  if (me.filter()) {
    char a[64];
    std::snprintf(a, sizeof a, "%llu spec %.4f", (unsigned long long)m.false_negative,
                  ratio(m.rejected_not_fc, r.oracle_not_fc));
    sv = a;
  } else if (me.info.contract == Contract::Sufficient) {
    char a[64];
    std::snprintf(a, sizeof a, "%llu cov %.4f", (unsigned long long)m.false_positive, ratio(accepted_fc(m), r.oracle_fc));
    sv = a;
  }
  char b[512];
  std::snprintf(b, sizeof b, "%-16s %-6s %-10s %9llu %9llu %8llu %8llu %10.5f %9.3f %8s  %s\n", me.name().c_str(),
                tier_name(me.info.tier), contract_name(me.info.contract), (unsigned long long)m.fc,
                (unsigned long long)m.failed, (unsigned long long)m.false_positive,
                (unsigned long long)m.false_negative, 100.0 * ratio(m.faults(), r.queries), m.seconds, sv.c_str(),
                attr.c_str());
  return b + external_lines(m);
}

std::string filter_text(const CompareResult& r, const MethodResult& m) {
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b, "%s: soundness_violations %llu, specificity %.6f, false positives (passes not FC) %llu\n",
                m.method->name().c_str(), (unsigned long long)m.false_negative,
                ratio(m.rejected_not_fc, r.oracle_not_fc), (unsigned long long)m.false_positive);
  s += b;
  for (const auto& [k, v] : m.violations_by_branch) s += "  violation at " + k + ": " + std::to_string(v) + "\n";
  if (!m.exact.present) return s;
  std::snprintf(b, sizeof b,
                "  evaluated exactly: soundness_violations %llu (algorithmic), specificity %.6f, float vs exact "
                "disagreements %llu, undecided %llu\n",
                (unsigned long long)m.exact.soundness_violations, ratio(m.exact.rejected_not_fc, r.oracle_not_fc),
                (unsigned long long)m.exact.float_vs_exact, (unsigned long long)m.exact.stages.undecided);
  s += b;
  for (const auto& [k, v] : m.exact.violations_by_branch)
    s += "  exact violation at " + k + ": " + std::to_string(v) + "\n";
  return s;
}

std::string spatial_table(const CompareResult& r) {
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b,
                "%s: object %s, n = %llu, mu = %.17g, queries = %llu (%s), oracle %s: %llu FC, %llu not FC, "
                "%llu undecided\n",
                r.file.c_str(), r.object.c_str(), (unsigned long long)r.n, r.mu, (unsigned long long)r.queries,
                r.sampled ? "a fixed-seed sample of distinct quadruples" : "all C(n,4) quadruples",
                r.oracle->name().c_str(), (unsigned long long)r.oracle_fc, (unsigned long long)r.oracle_not_fc,
                (unsigned long long)r.oracle_undecided);
  s += b;
  std::snprintf(b, sizeof b, "%-16s %-6s %-10s %9s %9s %8s %8s %10s %9s %8s  %s\n", "method", "tier", "contract", "fc",
                "undec/fail", "FP", "FN", "fault %", "seconds", "sound.viol",
                "attribution FP / FN (rounding, algorithmic|linearization)");
  s += b;
  for (const auto& m : r.methods) s += spatial_row(r, m);
  for (const auto& m : r.methods)
    if (m.method->filter()) s += filter_text(r, m);
  if (r.checked) {
    const SpatialOracleCheck& c = r.spatial_check;
    std::snprintf(b, sizeof b,
                  "oracle check: complete certifies %llu FC; nsc-filter-corrected evaluated exactly on %llu of them: "
                  "%llu rejections (bugs), %llu undecided\n",
                  (unsigned long long)c.fc_grasps, (unsigned long long)c.evaluated, (unsigned long long)c.violations,
                  (unsigned long long)c.undecided);
    s += b;
  }
  if (r.geometry.present) s += geometry_reference_text(r.geometry, r.file, r.queries, geometry_rows(r));
  return s;
}

}  // namespace

void json_quads(Json& j, const std::vector<Quad>& qs) {
  j.begin_array();
  for (const auto& q : qs) {
    j.begin_array();
    for (auto i : q) j.value(static_cast<std::uint64_t>(i));
    j.end_array();
  }
  j.end_array();
}

void stages_json(Json& j, const StageCounts& c) {
  j.begin_object();
  j.field("interval", c.interval);
  j.field("error_free", c.error_free);
  j.field("mpzf", c.mpzf);
  j.field("gmp", c.gmp);
  j.field("core", c.core);
  j.field("undecided", c.undecided);
  j.end_object();
}

void compare_json(Json& j, const CompareResult& r, bool with_timing) {
  if (r.domain == Domain::SpatialFrictional) spatial_json(j, r, with_timing);
  else planar_json(j, r, with_timing);
}

std::string compare_table(const CompareResult& r) {
  return r.domain == Domain::SpatialFrictional ? spatial_table(r) : planar_table(r);
}

// The third reference (harness/geometry_reference.hpp), as text and JSON.
std::string geometry_reference_text(const GeometryReference& g, const std::string& file, std::uint64_t queries,
                                    const std::vector<GeometryRow>& rows) {
  std::string s;
  char b[768];
  std::snprintf(b, sizeof b,
                "exact geometry %s (object %s): %llu FC, %llu boundary grasps, %llu undecided; the oracle on %s "
                "against it: FP %llu, FN %llu (input faults: rounding of the file's data alone)\n",
                g.file.c_str(), g.object.c_str(), (unsigned long long)g.fc, (unsigned long long)g.boundary,
                (unsigned long long)g.undecided, file.c_str(), (unsigned long long)g.input_false_positive,
                (unsigned long long)g.input_false_negative);
  s += b;
  std::snprintf(b, sizeof b, "%-26s %12s %10s %10s %12s %14s\n", "vs exact geometry", "fc", "FP", "FN", "fault %",
                "boundary FP");
  s += b;
  for (const auto& m : rows) {
    std::snprintf(b, sizeof b, "%-26s %12llu %10llu %10llu %12s %14llu\n", m.name.c_str(), (unsigned long long)m.fc,
                  (unsigned long long)m.fp, (unsigned long long)m.fn,
                  pct(queries ? double(m.faults) / double(queries) : 0.0).c_str(), (unsigned long long)m.boundary_fc);
    s += b;
  }
  return s;
}

void geometry_reference_json(Json& j, const GeometryReference& g, std::uint64_t queries, bool with_timing) {
  j.key("geometry");
  j.begin_object();
  j.field("file", g.file);
  j.field("object", g.object);
  j.field("fc", g.fc);
  j.field("boundary", g.boundary);
  j.field("undecided", g.undecided);
  j.field("input_false_positive", g.input_false_positive);
  j.field("input_false_negative", g.input_false_negative);
  j.field("input_fault_ratio",
          queries ? static_cast<double>(g.input_false_positive + g.input_false_negative) / static_cast<double>(queries)
                  : 0.0);
  if (with_timing) j.field("seconds", g.seconds);
  j.end_object();
}

void geometry_method_json(Json& j, std::uint64_t fp, std::uint64_t fn, std::uint64_t faults, std::uint64_t queries,
                          std::uint64_t boundary_fc) {
  j.key("geometry_reference");
  j.begin_object();
  j.field("false_positive", fp);
  j.field("false_negative", fn);
  j.field("fault_ratio", queries ? static_cast<double>(faults) / static_cast<double>(queries) : 0.0);
  j.field("boundary_false_positive", boundary_fc);
  j.end_object();
}

}  // namespace fcv
