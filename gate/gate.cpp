// gate/gate.cpp — see gate.hpp. One comparison per corpus object (all its domain's methods at once), one fuzz
// campaign per dimension, then every (object|class × method) case judged by its bounds or by the baseline.
#include "gate/gate.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "fuzz/campaign.hpp"
#include "fuzz/generators.hpp"
#include "fuzz/generators3d.hpp"
#include "harness/compare.hpp"
#include "harness/compare_partial.hpp"
#include "harness/shard_documents.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/external.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "support/clock.hpp"
#include "support/fnv.hpp"

namespace fcv::gate {

namespace {

struct Object {
  std::string name;          // SET/NAME
  ContactSet cs;
  ContactSet geometry;       // the exact twin (2d-exact, 3d-exact)
  bool has_geometry = false;
};

std::string short_name(const std::string& n) {
  const auto s = n.rfind('/');
  return s == std::string::npos ? n : n.substr(s + 1);
}

bool wanted(const GateConfig& c, const std::string& name) {
  if (c.objects.empty()) return true;
  for (const auto& o : c.objects)
    if (o == name || o == short_name(name)) return true;
  return false;
}

std::vector<Object> objects_of(const GateConfig& c) {
  std::vector<Object> out;
  for (const auto& set : c.embedded) {
    if (set == "2d" || set == "3d")
      for (auto& cs : set == "2d" ? embedded_objects() : embedded_objects_3d())
        out.push_back({set + "/" + cs.object, std::move(cs), {}, false});
    else
      for (auto& v : set == "2d-exact" ? embedded_exact_objects() : embedded_exact_objects_3d())
        out.push_back({set + "/" + v.unit.object, std::move(v.unit), std::move(v.exact), true});
  }
  for (const auto& f : c.files) {
    ContactSet cs = read_contacts_file(f);
    out.push_back({"file/" + std::filesystem::path(f).stem().string(), std::move(cs), {}, false});
  }
  std::vector<Object> kept;
  for (auto& o : out)
    if (wanted(c, o.name)) kept.push_back(std::move(o));
  for (const auto& name : c.objects) {
    bool found = false;
    for (const auto& o : kept) found = found || name == o.name || name == short_name(o.name);
    if (!found) throw InputError(c.file, 0, "corpus.objects: no object '" + name + "' in the chosen corpus");
  }
  return kept;
}

const Method& method_of(const GateConfig& c, const MethodEntry& e) {
  if (e.builtin.empty()) return register_external(e.decl);
  const Method* m = find_method(e.builtin);
  if (!m) throw InputError(c.file, 0, "method '" + e.builtin + "': no such built-in method (fcv methods lists them)");
  if (!m->is_available())
    throw InputError(c.file, 0, "method '" + e.builtin + "' is not available: " + m->why_unavailable);
  return *m;
}

Case case_of(const std::string& suite, const std::string& object, const Method& m) {
  Case k;
  k.suite = suite;
  k.object = object;
  k.method = m.name();
  k.contract = contract_name(m.info.contract);
  k.boundary = boundary_name(m.info.boundary);
  return k;
}

void finish_counts(Case& k, const Method& m) {
  switch (m.info.contract) {
    case Contract::DecidesFC: k.faults = k.false_positive + k.false_negative; break;
    case Contract::Necessary: k.faults = k.soundness_violations = k.false_negative; break;
    case Contract::Sufficient: k.faults = k.soundness_violations = k.false_positive; break;
  }
  k.fault_ratio = k.queries ? double(k.faults) / double(k.queries) : 0.0;
}

std::string quad_text(const Quad& q) {
  return std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]);
}

Reproducer reproducer(const ContactSet& four, const std::string& kind, const std::string& comment, const Quad& q) {
  Reproducer r;
  r.kind = kind;
  r.contacts = format_contacts(four, comment);
  r.quad = q;
  return r;
}

CompareOptions corpus_options(const GateConfig& c, const GateOptions& o, const Object& ob) {
  const ContactSet& cs = ob.cs;
  CompareOptions co;
  co.sample = cs.dim == 3 ? c.sample_3d : c.sample;
  co.seed = c.seed;
  co.progress = false;  // the gate's own line per object is its progress (harness lines would bury it)
  co.check_oracles = c.check_oracles && cs.dim == 2;
  co.check_budget = 2000;
  co.max_examples = o.max_reproducers;
  co.per_contact = o.pictures;
  co.geometry = ob.has_geometry ? &ob.geometry : nullptr;
  return co;
}

// The object's comparison and the exact-path disagreements it found.
struct ObjectCompare {
  CompareResult r;
  std::vector<std::string> bugs;
};

// The planar kernel checker's disagreements (in the compare's own or merged check), then the spatial ones.
ObjectCompare with_bugs(CompareResult r, const std::string& name, const std::vector<std::string>& spatial) {
  ObjectCompare oc{std::move(r), {}};
  if (oc.r.checked && !oc.r.check.ok())
    for (const auto& b : oc.r.check.bugs) oc.bugs.push_back(name + ": " + b);
  for (const auto& b : spatial) oc.bugs.push_back(name + ": " + b);
  return oc;
}

ObjectCompare object_compare(const CompareOptions& co, const std::vector<const Method*>& ms, const Object& ob) {
  CompareResult r = compare(ob.cs, names_of(ms), co);
  const std::vector<std::string> spatial = r.spatial_check.bugs;
  return with_bugs(std::move(r), ob.name, spatial);
}

void corpus_cases(const GateOptions& o, const Object& ob, const ObjectCompare& oc, GateResult& res) {
  const ContactSet& cs = ob.cs;
  const CompareResult& r = oc.r;
  res.bugs.insert(res.bugs.end(), oc.bugs.begin(), oc.bugs.end());
  if (o.pictures) res.objects.push_back({ob.name, cs.file, cs.dim, cs.mu, cs.contacts});
  for (const auto& mr : r.methods) {
    const Method& m = *mr.method;
    Case k = case_of("corpus", ob.name, m);
    k.queries = r.queries - r.oracle_undecided;
    k.false_positive = mr.false_positive;
    k.false_negative = mr.false_negative;
    k.failures = mr.failed;
    k.boundary_grasps = mr.boundary_grasps;
    k.boundary_faults = mr.boundary_faults;
    k.fp_input = mr.fp_attr.input;
    k.fn_input = mr.fn_attr.input;
    k.seconds = mr.seconds;
    k.fp_per_contact = mr.fp_per_contact;
    k.fn_per_contact = mr.fn_per_contact;
    finish_counts(k, m);
    auto add = [&](const Quad& q, const std::string& kind, bool oracle_fc) {
      if (k.reproducers.size() >= o.max_reproducers) return;
      ContactSet four;
      four.object = short_name(ob.name) + "-" + std::to_string(k.reproducers.size() + 1);
      four.dim = cs.dim;
      four.mu = cs.mu;
      for (auto i : q) four.contacts.push_back(cs.contacts[i]);
      k.reproducers.push_back(reproducer(
          four, kind,
          "fcv gate reproducer: " + m.name() + " (" + kind + "; the oracle " + r.oracle->name() + " says " +
              (oracle_fc ? "fc" : "not-fc") + ") on 0 1 2 3 = quadruple " + quad_text(q) + " of " + ob.name,
          q));
    };
    for (std::size_t e = 0; e < mr.examples.size(); ++e)
      add(mr.examples[e], mr.example_truth[e] ? "false negative" : "false positive", mr.example_truth[e]);
    for (const auto& q : mr.boundary_examples) add(q, "boundary fault", false);
    res.cases.push_back(std::move(k));
  }
}

std::vector<std::string> classes_for(const GateConfig& c, int dim) {
  const auto& all = dim == 3 ? fuzz::spatial_generator_classes() : fuzz::generator_classes();
  std::vector<std::string> out;
  for (const auto& name : c.classes)
    for (const auto& g : all)
      if (name == g.name) out.push_back(name);
  return out;
}

void fuzz_cases(const GateConfig& c, const GateOptions& o, const std::vector<const Method*>& ms, int dim,
                GateResult& res) {
  std::vector<std::string> names;
  for (const Method* m : ms)
    if (m->info.tier == Tier::Float) names.push_back(m->name());
  if (names.empty()) return;
  if (o.progress) std::fprintf(stderr, "fcv gate: fuzz classes of dim %d\n", dim);
  fuzz::FuzzOptions fo;
  fo.dim = dim;
  fo.count = c.fuzz_count;
  fo.seed = c.fuzz_seed;
  fo.methods = names;
  fo.progress = false;
  fo.reproducers = o.max_reproducers;
  fo.classes = classes_for(c, dim);
  if (!c.classes.empty() && fo.classes.empty()) return;  // none of the named classes is of this dimension
  fuzz::FuzzResult fr;
  try {
    fr = fuzz::run_fuzz(fo);
  } catch (const fuzz::FuzzBug& e) {
    res.bugs.push_back(std::string("fuzz dim ") + std::to_string(dim) + ": " + e.what());
    return;
  }
  for (const auto& cl : fr.classes)
    for (const auto& mt : cl.methods) {
      const Method& m = *find_method(mt.name);
      Case k = case_of("fuzz", (dim == 3 ? "3d/" : "2d/") + cl.name, m);
      k.queries = cl.queries - cl.undecided;
      k.false_positive = mt.false_positive;
      k.false_negative = mt.false_negative;
      k.failures = mt.hull_failed;
      k.boundary_faults = mt.boundary_faults;
      k.boundary_grasps = mt.boundary_grasps;
      finish_counts(k, m);
      for (const auto& rep : mt.reproducers) {
        ContactSet four;
        four.object = cl.name + "-" + std::to_string(k.reproducers.size() + 1);
        four.dim = rep.dim;
        four.mu = rep.mu;
        four.contacts = rep.contacts;
        const std::string kind = rep.exact ? "false negative" : "false positive";
        k.reproducers.push_back(reproducer(four, kind,
                                           "fcv gate reproducer: " + m.name() + " (" + kind + ") on 0 1 2 3, fuzz class " +
                                               cl.name + ", seed " + std::to_string(c.fuzz_seed),
                                           Quad{0, 1, 2, 3}));
      }
      res.cases.push_back(std::move(k));
    }
}

std::string ratio_text(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

void judge_limits(Case& k) {
  const Limits& l = k.limits;
  auto over = [&k](const char* what, std::uint64_t v, const std::optional<std::uint64_t>& lim) {
    if (lim && v > *lim) k.reasons.push_back(std::string(what) + " " + std::to_string(v) + " > " + std::to_string(*lim));
  };
  if (l.fault_ratio && k.fault_ratio > *l.fault_ratio)
    k.reasons.push_back("fault ratio " + ratio_text(k.fault_ratio) + " > " + ratio_text(*l.fault_ratio) + " (" +
                        std::to_string(k.faults) + " faults in " + std::to_string(k.queries) + " grasps)");
  over("faults", k.faults, l.faults);
  over("boundary faults", k.boundary_faults, l.boundary_faults);
  over("failures", k.failures, l.failures);
  std::optional<std::uint64_t> sv = l.soundness_violations;
  if (!sv && k.contract != "decides-FC") sv = 0;  // a filter or a sufficient test is sound, or it is wrong
  if (k.contract != "decides-FC") over("soundness violations", k.soundness_violations, sv);
}

void judge_baseline(Case& k) {
  auto worse = [&k](const char* what, std::uint64_t v, std::uint64_t base) {
    const bool same = k.queries == k.base_queries;
    const bool reg = same ? v > base
                          : double(v) / double(std::max<std::uint64_t>(1, k.queries)) >
                                double(base) / double(std::max<std::uint64_t>(1, k.base_queries));
    if (reg)
      k.reasons.push_back(std::string(what) + " " + std::to_string(v) + " (of " + std::to_string(k.queries) +
                          ") > baseline " + std::to_string(base) + " (of " + std::to_string(k.base_queries) + ")");
  };
  worse("faults", k.faults, k.base_faults);
  worse("boundary faults", k.boundary_faults, k.base_boundary_faults);
  worse("failures", k.failures, k.base_failures);
}

std::string safe(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.' ? ch : '-';
  return out;
}

void write_reproducers(GateResult& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (auto& k : r.cases) {
    if (!k.failed()) continue;
    for (std::size_t i = 0; i < k.reproducers.size(); ++i) {
      auto& rep = k.reproducers[i];
      rep.file = (std::filesystem::path(dir) / (safe(k.suite + "-" + k.object + "-" + k.method) + "-" +
                                                std::to_string(i + 1) + ".contacts"))
                     .string();
      FILE* f = std::fopen(rep.file.c_str(), "wb");
      if (!f || std::fwrite(rep.contacts.data(), 1, rep.contacts.size(), f) != rep.contacts.size())
        throw InputError(rep.file, 0, "cannot write file");
      std::fclose(f);
    }
  }
}

// `fcv shrink FILE --method …` for a method of the config (an external one by its spec and declarations).
std::string shrink_command(const GateConfig& c, const std::string& name) {
  auto q = [](const std::string& s) {
    std::string o = "'";
    for (char ch : s) o += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return o + "'";
  };
  for (const auto& e : c.methods) {
    if (e.name != name) continue;
    if (!e.builtin.empty()) return "fcv shrink FILE --method " + name;
    const ExternalDecl& d = e.decl;
    std::string s = "fcv shrink FILE --method " + q(d.kind + ":" + d.name + "=" + d.target) + " --declare " +
                    q(d.name + ":contract=" + std::string(d.contract == Contract::DecidesFC ? "decides-fc"
                                                          : d.contract == Contract::Necessary ? "necessary"
                                                                                               : "sufficient") +
                      ",boundary=" + boundary_name(d.boundary) + (d.dim ? ",dim=" + std::to_string(d.dim) : ""));
    return s;
  }
  return "fcv shrink FILE --method " + name;
}

// The config's methods, by domain (external ones registered here, before any partial result is read).
struct GateMethods {
  std::vector<const Method*> planar, spatial;
};

GateMethods methods_of(const GateConfig& c) {
  GateMethods g;
  for (const auto& e : c.methods) {
    const Method& m = method_of(c, e);
    (m.spatial() ? g.spatial : g.planar).push_back(&m);
  }
  return g;
}

// Every corpus object the gate judges, with its domain's methods.
template <class F>
void each_object(const GateConfig& c, const GateMethods& g, F&& f) {
  for (const auto& ob : objects_of(c)) {
    const bool is3 = ob.cs.dim == 3;
    const auto& ms = is3 ? g.spatial : g.planar;
    if (ms.empty() || (!is3 && ob.cs.mu != 0)) continue;
    f(ob, ms);
  }
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string text_digest(const std::string& text) {
  Fnv1a f;
  f.mix(text);
  return f.hex();
}

// The gate's shard documents (harness/shard_documents.hpp): one item per object, keyed by its name.
ShardDocumentKind partial_kind(const GateConfig& c) {
  return {"fcv-gate-partial", "fcv gate", "objects", "name", text_digest(file_text(c.file)), "another config", "the config's text"};
}

// The objects' comparisons merged from the shards' partial results (docs/gate.md §Shards), checked: one config,
// every shard once.
std::map<std::string, ObjectCompare> merged_compares(const GateConfig& c, const std::vector<std::string>& paths) {
  std::map<std::string, ObjectCompare> out;
  for (const auto& [name, s] : read_shard_documents(partial_kind(c), paths)) {
    std::vector<std::string> spatial_bugs;  // (a spatial check runs on a sampled object: one shard)
    for (const auto& item : s.items)
      for (const auto& b : item.at("spatial_bugs")) spatial_bugs.push_back(b.get<std::string>());
    out[name] = with_bugs(merge_items(s, name), name, spatial_bugs);
  }
  return out;
}

}  // namespace

int GateResult::status() const { return bugs.empty() && failures() == 0 ? 0 : 1; }

std::size_t GateResult::failures() const {
  return static_cast<std::size_t>(std::count_if(cases.begin(), cases.end(), [](const Case& k) { return k.failed(); }));
}

std::string run_gate_shard(const GateConfig& c, const GateOptions& o) {
  using nlohmann::json;
  const GateMethods g = methods_of(c);
  json objects = json::array();
  each_object(c, g, [&](const Object& ob, const std::vector<const Method*>& ms) {
    CompareOptions co = corpus_options(c, o, ob);
    co.per_contact = true;  // the merge keeps them when it draws the pictures
    const bool whole = co.sample == 0;
    if (!whole && o.shard.k != 0) return;  // a sampled object is shard 0's
    if (whole) co.shard = o.shard;  // (the planar kernel checker runs on each shard)
    if (o.progress)
      std::fprintf(stderr, "fcv gate: %s (shard %u/%u%s)\n", ob.name.c_str(), o.shard.k, o.shard.count,
                   whole ? "" : ", its sample");
    CompareResult r = compare(ob.cs, names_of(ms), co);
    if (!whole) r.shard = Shard{0, 1};
    objects.push_back({{"name", ob.name}, {"spatial_bugs", r.spatial_check.bugs},
                       {"compare", partial_doc(r, ob.cs, co.max_examples)}});
  });
  return shard_document(partial_kind(c), o.shard, objects);
}

GateResult run_gate(const GateConfig& c, const GateOptions& o) {
  const Stopwatch sw;
  GateResult res;
  res.name = c.name;
  res.config = c.file;
  const GateMethods g = methods_of(c);
  const auto& planar = g.planar;
  const auto& spatial = g.spatial;
  std::map<std::string, ObjectCompare> merged;
  if (!o.merge.empty()) merged = merged_compares(c, o.merge);
  each_object(c, g, [&](const Object& ob, const std::vector<const Method*>& ms) {
    if (o.progress) std::fprintf(stderr, "fcv gate: %s\n", ob.name.c_str());
    if (o.merge.empty()) return corpus_cases(o, ob, object_compare(corpus_options(c, o, ob), ms, ob), res);
    const auto it = merged.find(ob.name);
    if (it == merged.end()) throw InputError(o.merge[0], 0, "no result for the config's object " + ob.name);
    if (!o.pictures)
      for (auto& mr : it->second.r.methods) mr.fp_per_contact.clear(), mr.fn_per_contact.clear();
    corpus_cases(o, ob, it->second, res);
  });
  if (c.fuzz) {
    if (!planar.empty()) fuzz_cases(c, o, planar, 2, res);
    if (!spatial.empty()) fuzz_cases(c, o, spatial, 3, res);
  }
  for (auto& k : res.cases) {
    k.limits = c.limits_for(k.suite, k.object, k.method);
    k.shrink = shrink_command(c, k.method);
  }
  if (!o.baseline.empty() && !o.update_baseline) {
    apply_baseline(o.baseline, res);
    res.baseline_used = true;
  }
  for (auto& k : res.cases) {
    if (res.baseline_used && k.has_baseline) judge_baseline(k);
    else judge_limits(k);
  }
  if (!o.reproducers.empty()) write_reproducers(res, o.reproducers);
  res.seconds = sw.seconds();
  return res;
}

}  // namespace fcv::gate
