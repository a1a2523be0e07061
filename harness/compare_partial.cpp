// harness/compare_partial.cpp — see compare_partial.hpp. nlohmann/json reads and writes the document (its field
// order is not a contract: only merge reads it).
#include "harness/compare_partial.hpp"

#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/registry.hpp"
#include "support/fnv.hpp"

namespace fcv {

namespace {

using nlohmann::json;
constexpr const char* kFormat = "fcv-compare-partial";

json stages_of(const StageCounts& c) {
  return {{"interval", c.interval}, {"error_free", c.error_free}, {"mpzf", c.mpzf},
          {"gmp", c.gmp},           {"core", c.core},             {"undecided", c.undecided}};
}
StageCounts stages_from(const json& j) {
  StageCounts c;
  c.interval = j.at("interval"), c.error_free = j.at("error_free"), c.mpzf = j.at("mpzf");
  c.gmp = j.at("gmp"), c.core = j.at("core"), c.undecided = j.at("undecided");
  return c;
}
json attr_of(const Attribution& a) { return {a.input, a.rounding, a.algorithmic}; }
Attribution attr_from(const json& j) { return {j.at(0), j.at(1), j.at(2)}; }
json quads_of(const std::vector<Quad>& qs) {
  json a = json::array();
  for (const auto& q : qs) a.push_back({q[0], q[1], q[2], q[3]});
  return a;
}
std::vector<Quad> quads_from(const json& j) {
  std::vector<Quad> out;
  for (const auto& q : j) out.push_back({q.at(0), q.at(1), q.at(2), q.at(3)});
  return out;
}

// What rendering needs of a method (a method fcv does not know is rebuilt from it).
json method_of(const Method& m) {
  return {{"name", m.name()},
          {"tier", tier_name(m.info.tier)},
          {"contract", contract_name(m.info.contract)},
          {"domain", domain_name(m.info.domain)},
          {"source", m.info.source},
          {"tags", m.info.tags},
          {"boundary", boundary_name(m.info.boundary)},
          {"property", m.info.property},
          {"failure", failure_name(m.failure)},
          {"can_fail", m.can_fail},
          {"certifies", static_cast<bool>(m.certify)},
          {"persists_label", m.persists_label}};
}

template <class E>
E named(const std::string& s, std::initializer_list<E> all, const char* (*name)(E)) {
  for (E e : all)
    if (s == name(e)) return e;
  throw std::invalid_argument("unknown value '" + s + "'");
}

const Method* method_from(const json& j) {
  const std::string name = j.at("name");
  if (const Method* m = find_method(name)) {
    if (tier_name(m->info.tier) != j.at("tier").get<std::string>() ||
        contract_name(m->info.contract) != j.at("contract").get<std::string>())
      throw std::invalid_argument("method '" + name + "' is not the method of this fcv");
    return m;
  }
  Method m;  // a method of the shard's run only (external): described, not runnable
  m.info.name = name;
  m.info.tier = named(j.at("tier").get<std::string>(), {Tier::Float, Tier::Exact, Tier::Oracle}, tier_name);
  m.info.contract = named(j.at("contract").get<std::string>(),
                          {Contract::DecidesFC, Contract::Necessary, Contract::Sufficient}, contract_name);
  m.info.domain = named(j.at("domain").get<std::string>(),
                        {Domain::PlanarFrictionless, Domain::SpatialFrictional}, domain_name);
  m.info.source = j.at("source");
  m.info.tags = j.at("tags").get<std::vector<std::string>>();
  m.info.boundary = named(j.at("boundary").get<std::string>(),
                          {Boundary::Undeclared, Boundary::NotFC, Boundary::FC, Boundary::Either}, boundary_name);
  m.info.property = j.at("property");
  m.failure = named(j.at("failure").get<std::string>(), {Failure::HullFailed, Failure::SolverFailed}, failure_name);
  m.can_fail = j.at("can_fail");
  m.persists_label = j.at("persists_label");
  m.decide = [name](const ContactSet&, const Quads&, std::vector<Verdict>&) {
    throw std::runtime_error("method '" + name + "' was read from a partial result; it cannot run here");
  };
  if (j.at("certifies").get<bool>()) m.certify = [](const ContactSet&, const Quads&, int, bool, CertifiedBatch&) {};
  m.available = [] { return false; };
  m.why_unavailable = "read from a partial result";
  return &register_method(std::move(m));
}

json result_of(const MethodResult& m) {
  const ExactEvaluation& e = m.exact;
  return {{"method", method_of(*m.method)},
          {"fc", m.fc},
          {"failed", m.failed},
          {"failed_fc", m.failed_fc},
          {"false_positive", m.false_positive},
          {"false_negative", m.false_negative},
          {"fc_on_undecided", m.fc_on_undecided},
          {"rejected_not_fc", m.rejected_not_fc},
          {"seconds", m.seconds},
          {"attributed", m.attributed},
          {"fp_attr", attr_of(m.fp_attr)},
          {"fn_attr", attr_of(m.fn_attr)},
          {"float_wrench", m.float_wrench},
          {"fw", {m.fw_fc, m.fw_false_positive, m.fw_false_negative}},
          {"violations_by_branch", m.violations_by_branch},
          {"exact",
           {{"present", e.present},
            {"seconds", e.seconds},
            {"counts", {e.float_vs_exact, e.soundness_violations, e.rejected_not_fc}},
            {"stages", stages_of(e.stages)},
            {"violations_by_branch", e.violations_by_branch}}},
          {"examples", quads_of(m.examples)},
          {"example_truth", m.example_truth},
          {"geo", {m.geo_false_positive, m.geo_false_negative, m.geo_boundary_fc}},
          {"boundary", {m.boundary_declared ? 1 : 0, m.boundary_grasps, m.boundary_fc, m.boundary_faults}},
          {"boundary_examples", quads_of(m.boundary_examples)},
          {"fp_per_contact", m.fp_per_contact},
          {"fn_per_contact", m.fn_per_contact}};
}

MethodResult result_from(const json& j) {
  MethodResult m;
  m.method = method_from(j.at("method"));
  m.fc = j.at("fc"), m.failed = j.at("failed"), m.failed_fc = j.at("failed_fc");
  m.false_positive = j.at("false_positive"), m.false_negative = j.at("false_negative");
  m.fc_on_undecided = j.at("fc_on_undecided"), m.rejected_not_fc = j.at("rejected_not_fc");
  m.seconds = j.at("seconds");
  m.attributed = j.at("attributed");
  m.fp_attr = attr_from(j.at("fp_attr"));
  m.fn_attr = attr_from(j.at("fn_attr"));
  m.float_wrench = j.at("float_wrench");
  m.fw_fc = j.at("fw").at(0), m.fw_false_positive = j.at("fw").at(1), m.fw_false_negative = j.at("fw").at(2);
  m.violations_by_branch = j.at("violations_by_branch").get<std::map<std::string, std::uint64_t>>();
  const json& e = j.at("exact");
  m.exact.present = e.at("present");
  m.exact.seconds = e.at("seconds");
  m.exact.float_vs_exact = e.at("counts").at(0), m.exact.soundness_violations = e.at("counts").at(1);
  m.exact.rejected_not_fc = e.at("counts").at(2);
  m.exact.stages = stages_from(e.at("stages"));
  m.exact.violations_by_branch = e.at("violations_by_branch").get<std::map<std::string, std::uint64_t>>();
  m.examples = quads_from(j.at("examples"));
  m.example_truth = j.at("example_truth").get<std::vector<bool>>();
  m.geo_false_positive = j.at("geo").at(0), m.geo_false_negative = j.at("geo").at(1);
  m.geo_boundary_fc = j.at("geo").at(2);
  const json& b = j.at("boundary");
  m.boundary_declared = b.at(0).get<int>() != 0;
  m.boundary_grasps = b.at(1), m.boundary_fc = b.at(2), m.boundary_faults = b.at(3);
  m.boundary_examples = quads_from(j.at("boundary_examples"));
  m.fp_per_contact = j.at("fp_per_contact").get<std::vector<std::uint64_t>>();
  m.fn_per_contact = j.at("fn_per_contact").get<std::vector<std::uint64_t>>();
  return m;
}

}  // namespace

std::string contacts_digest(const ContactSet& cs) {
  Fnv1a f;
  f.mix(&cs.dim, sizeof cs.dim);
  f.mix(&cs.mu, sizeof cs.mu);
  for (const auto& c : cs.contacts) {
    f.mix(c.p.data(), sizeof(double) * static_cast<std::size_t>(cs.dim));
    f.mix(c.n.data(), sizeof(double) * static_cast<std::size_t>(cs.dim));
  }
  return f.hex();
}

// The planar kernel checker's tallies (harness/oracle_check.hpp; a sharded run checks each shard).
static json check_of(const CompareResult& r) {
  const OracleCheck& c = r.check;
  json paths = json::array();
  for (const auto& p : c.paths) paths.push_back({p.name, p.decided, p.disagreements});
  return {{"checked", r.checked}, {"queries", c.queries}, {"reference_decided", c.reference_decided},
          {"disagreements", c.disagreements}, {"paths", paths}, {"bugs", c.bugs}, {"notes", c.notes}};
}

static void check_from(const json& j, CompareResult& r) {
  r.checked = j.at("checked");
  OracleCheck& c = r.check;
  c.queries = j.at("queries"), c.reference_decided = j.at("reference_decided");
  c.disagreements = j.at("disagreements");
  for (const auto& p : j.at("paths")) c.paths.push_back({p.at(0), p.at(1), p.at(2)});
  c.bugs = j.at("bugs").get<std::vector<std::string>>();
  c.notes = j.at("notes").get<std::vector<std::string>>();
}

nlohmann::json partial_doc(const CompareResult& r, const ContactSet& cs, std::size_t max_examples) {
  json methods = json::array();
  for (const auto& m : r.methods) methods.push_back(result_of(m));
  const GeometryReference& g = r.geometry;
  json doc = {
      {"format", kFormat},
      {"version", 2},
      {"input", {{"file", r.file}, {"object", r.object}, {"dim", r.dim}, {"n", r.n}, {"mu", r.mu},
                 {"digest", contacts_digest(cs)}}},
      {"shard", {{"k", r.shard.k}, {"count", r.shard.count}}},
      {"max_examples", max_examples},
      {"queries", r.queries},
      {"oracle", method_of(*r.oracle)},
      {"oracle_counts", {r.oracle_fc, r.oracle_not_fc, r.oracle_undecided}},
      {"oracle_seconds", r.oracle_seconds},
      {"certificate_stages", r.certificate_stages},
      {"methods", methods},
      {"boundary", {r.boundary_computed, r.boundary_grasps}},
      {"check", check_of(r)},
      {"geometry",
       {{"present", g.present}, {"file", g.file}, {"object", g.object},
        {"counts", {g.fc, g.boundary, g.undecided, g.input_false_positive, g.input_false_negative}},
        {"seconds", g.seconds}}}};
  return doc;
}

std::string partial_json(const CompareResult& r, const ContactSet& cs, std::size_t max_examples) {
  return partial_doc(r, cs, max_examples).dump() + "\n";
}

PartialResult read_partial(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return partial_from_text(text, path);
}

PartialResult partial_from_text(const std::string& text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": not a partial result (" + std::string(e.what()) + ")");
  }
  return partial_from_json(j, path);
}

PartialResult partial_from_json(const nlohmann::json& j, const std::string& path) {
  PartialResult p;
  try {
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw std::invalid_argument("not a partial result of fcv compare (format " + std::string(kFormat) + ")");
    if (j.at("version") != 2) throw std::invalid_argument("partial result version " + j.at("version").dump() + " (this fcv reads version 2)");
    CompareResult& r = p.result;
    const json& in_ = j.at("input");
    r.file = in_.at("file"), r.object = in_.at("object"), r.dim = in_.at("dim"), r.n = in_.at("n");
    r.mu = in_.at("mu");
    r.domain = r.dim == 3 ? Domain::SpatialFrictional : Domain::PlanarFrictionless;
    p.digest = in_.at("digest");
    r.shard.k = j.at("shard").at("k"), r.shard.count = j.at("shard").at("count");
    if (r.shard.count == 0 || r.shard.k >= r.shard.count) throw std::invalid_argument("shard out of range");
    p.max_examples = j.at("max_examples");
    r.queries = j.at("queries");
    r.oracle = method_from(j.at("oracle"));
    const json& oc = j.at("oracle_counts");
    r.oracle_fc = oc.at(0), r.oracle_not_fc = oc.at(1), r.oracle_undecided = oc.at(2);
    r.oracle_seconds = j.at("oracle_seconds");
    r.certificate_stages = j.at("certificate_stages").get<std::map<std::string, std::uint64_t>>();
    for (const auto& m : j.at("methods")) r.methods.push_back(result_from(m));
    r.boundary_computed = j.at("boundary").at(0), r.boundary_grasps = j.at("boundary").at(1);
    check_from(j.at("check"), r);
    const json& g = j.at("geometry");
    GeometryReference& gr = r.geometry;
    gr.present = g.at("present"), gr.file = g.at("file"), gr.object = g.at("object");
    const json& gc = g.at("counts");
    gr.fc = gc.at(0), gr.boundary = gc.at(1), gr.undecided = gc.at(2);
    gr.input_false_positive = gc.at(3), gr.input_false_negative = gc.at(4);
    gr.seconds = g.at("seconds");
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": not a partial result (" + std::string(e.what()) + ")");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return p;
}

CompareResult merge_partials(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::invalid_argument("merge: no partial results");
  std::vector<PartialResult> parts;
  for (const auto& p : paths) parts.push_back(read_partial(p));
  return merge_partial_results(parts, paths);
}

CompareResult merge_partial_results(const std::vector<PartialResult>& parts, const std::vector<std::string>& paths) {
  if (parts.empty()) throw std::invalid_argument("merge: no partial results");
  const PartialResult& first = parts[0];
  const std::uint32_t N = first.result.shard.count;
  std::vector<int> at(N, -1);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const CompareResult& r = parts[i].result;
    auto differ = [&](const std::string& what) {
      return std::invalid_argument(paths[i] + ": " + what + " differs from " + paths[0] + "'s");
    };
    if (parts[i].digest != first.digest || r.n != first.result.n) throw differ("the input");
    if (r.shard.count != N) throw differ("the shard count");
    if (r.oracle != first.result.oracle) throw differ("the oracle");
    if (r.methods.size() != first.result.methods.size()) throw differ("the method list");
    for (std::size_t m = 0; m < r.methods.size(); ++m)
      if (r.methods[m].method != first.result.methods[m].method) throw differ("the method list");
    if (parts[i].max_examples != first.max_examples) throw differ("the number of examples");
    if (at[r.shard.k] >= 0)
      throw std::invalid_argument(paths[i] + ": shard " + std::to_string(r.shard.k) + "/" + std::to_string(N) +
                                  " is also in " + paths[static_cast<std::size_t>(at[r.shard.k])]);
    at[r.shard.k] = static_cast<int>(i);
  }
  for (std::uint32_t k = 0; k < N; ++k)
    if (at[k] < 0) throw std::invalid_argument("merge: shard " + std::to_string(k) + "/" + std::to_string(N) + " is missing");
  CompareResult r = parts[static_cast<std::size_t>(at[0])].result;
  for (std::uint32_t k = 1; k < N; ++k)
    merge_compare(r, parts[static_cast<std::size_t>(at[k])].result, first.max_examples);
  r.shard = Shard{};
  r.stages.clear();
  return r;
}

}  // namespace fcv
