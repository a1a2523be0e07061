// fuzz/fuzz_partial.cpp — see fuzz_partial.hpp. nlohmann/json writes and reads the units; doubles travel as C99
// hexadecimal floats (exact).
#include "fuzz/fuzz_partial.hpp"

#include <nlohmann/json.hpp>

#include "fuzz/generators.hpp"
#include "fuzz/generators3d.hpp"
#include "harness/shard_documents.hpp"
#include "model/contacts_io.hpp"
#include "support/fnv.hpp"

namespace fcv::fuzz {

using nlohmann::json;

namespace {

ShardDocumentKind fuzz_kind(const FuzzOptions& opt) {
  ShardDocumentKind k;
  k.format = "fcv-fuzz-partial";
  k.what = "fcv fuzz";
  k.list = "units";
  k.key = "key";
  k.digest = fuzz_inputs_digest(opt);
  k.other = "another campaign";
  k.inputs = "the campaign's options";
  k.compares = false;
  return k;
}

std::vector<std::string> methods_of(const FuzzOptions& opt) {
  return opt.methods.empty() ? default_fuzz_methods(opt.dim) : opt.methods;
}

json tally_json(const ClassTally& t) {
  json ms = json::array();
  for (const auto& m : t.methods) {
    json reps = json::array();
    for (const auto& r : m.reproducers) {
      json cs = json::array();
      for (const auto& c : r.contacts) {
        json x = json::array();
        if (r.dim == 3)
          for (double v : {c.p[0], c.p[1], c.p[2], c.n[0], c.n[1], c.n[2]}) x.push_back(hexfloat(v));
        else
          for (double v : {c.p[0], c.p[1], c.n[0], c.n[1]}) x.push_back(hexfloat(v));
        cs.push_back(x);
      }
      reps.push_back({{"dim", r.dim}, {"mu", hexfloat(r.mu)}, {"exact", r.exact}, {"said", r.said}, {"contacts", cs}});
    }
    ms.push_back({{"name", m.name}, {"false_positive", m.false_positive}, {"false_negative", m.false_negative},
                  {"hull_failed", m.hull_failed}, {"boundary_faults", m.boundary_faults},
                  {"boundary_grasps", m.boundary_grasps}, {"attributed", m.attributed},
                  {"fp_attr", {m.fp_attr[0], m.fp_attr[1], m.fp_attr[2]}},
                  {"fn_attr", {m.fn_attr[0], m.fn_attr[1], m.fn_attr[2]}}, {"reproducers", reps}});
  }
  return {{"sets", t.sets}, {"queries", t.queries}, {"fc", t.fc}, {"undecided", t.undecided}, {"methods", ms}};
}

double hex_of(const json& v, const std::string& where) {
  double d = 0;
  std::string why;
  if (!parse_double(v.get<std::string>(), d, why)) throw InputError(where, 0, "a number of a reproducer: " + why);
  return d;
}

// The unit's tally, into a copy of the empty tally of its class (names and order of the methods checked).
void read_tally(const json& j, ClassTally& t, const std::string& where) {
  t.sets = j.at("sets");
  t.queries = j.at("queries");
  t.fc = j.at("fc");
  t.undecided = j.at("undecided");
  const json& ms = j.at("methods");
  if (ms.size() != t.methods.size()) throw InputError(where, 0, "a unit with other methods than the campaign's");
  for (std::size_t k = 0; k < t.methods.size(); ++k) {
    MethodTally& m = t.methods[k];
    const json& x = ms[k];
    if (x.at("name") != m.name) throw InputError(where, 0, "a unit with other methods than the campaign's");
    m.false_positive = x.at("false_positive");
    m.false_negative = x.at("false_negative");
    m.hull_failed = x.at("hull_failed");
    m.boundary_faults = x.at("boundary_faults");
    m.boundary_grasps = x.at("boundary_grasps");
    m.attributed = x.at("attributed");
    for (int a = 0; a < 3; ++a) m.fp_attr[a] = x.at("fp_attr").at(a), m.fn_attr[a] = x.at("fn_attr").at(a);
    for (const auto& r : x.at("reproducers")) {
      Reproducer rep;
      rep.dim = r.at("dim");
      rep.mu = hex_of(r.at("mu"), where);
      rep.exact = r.at("exact");
      rep.said = r.at("said");
      for (const auto& c : r.at("contacts")) {
        Contact k{};
        if (rep.dim == 3)
          for (int d = 0; d < 3; ++d) k.p[d] = hex_of(c.at(d), where), k.n[d] = hex_of(c.at(3 + d), where);
        else
          for (int d = 0; d < 2; ++d) k.p[d] = hex_of(c.at(d), where), k.n[d] = hex_of(c.at(2 + d), where);
        rep.contacts.push_back(k);
      }
      m.reproducers.push_back(std::move(rep));
    }
  }
}

}  // namespace

std::string fuzz_inputs_digest(const FuzzOptions& opt) {
  Fnv1a f;
  std::string s = "fuzz dim " + std::to_string(opt.dim) + " count " + std::to_string(opt.count) + " seed " +
                  std::to_string(opt.seed) + " reproducers " + std::to_string(opt.reproducers) + " whole " +
                  std::to_string(opt.whole_count) + " " + std::to_string(whole_set_max_contacts()) + " " +
                  std::to_string(opt.whole_oracle_quads) + " methods";
  for (const auto& m : methods_of(opt)) s += " " + m;
  s += " classes";
  for (const auto& c : opt.classes) s += " " + c;
  f.mix(s);
  return f.hex();
}

std::string fuzz_partial_document(const FuzzOptions& opt, Shard shard, const std::vector<UnitResult>& units) {
  json items = json::array();
  for (const auto& u : units) {
    json t = tally_json(u.tally);
    items.push_back({{"key", "unit " + std::to_string(u.position)}, {"position", u.position},
                     {"whole", u.unit.whole}, {"class", u.unit.cls}, {"index", u.unit.index},
                     {"batch", u.unit.batch}, {"checked_paths", u.checked_paths}, {"seconds", u.seconds},
                     {"tally", t}});
  }
  return shard_document(fuzz_kind(opt), shard, items);
}

std::vector<UnitResult> read_fuzz_partials(const FuzzOptions& opt, const std::vector<std::string>& paths) {
  const auto by_key = read_shard_documents(fuzz_kind(opt), paths);
  const auto units = fuzz_units(opt);
  std::vector<UnitResult> out(units.size());
  std::vector<bool> seen(units.size(), false);
  for (const auto& [key, items] : by_key) {
    const std::string& where = items.where.at(0);
    if (items.items.size() != 1) throw InputError(items.where.at(1), 0, key + " is also in " + where);
    try {
      const json& j = items.items[0];
      const std::size_t p = j.at("position");
      if (p >= units.size() || seen[p]) throw InputError(where, 0, key + ": not a unit of the campaign");
      const FuzzUnit& u = units[p];
      if (j.at("whole") != u.whole || j.at("class") != u.cls || j.at("index") != u.index || j.at("batch") != u.batch)
        throw InputError(where, 0, key + ": not the campaign's unit at that position");
      seen[p] = true;
      UnitResult& r = out[p];
      r.unit = u;
      r.position = p;
      r.checked_paths = j.at("checked_paths");
      r.seconds = j.at("seconds");
      const auto& all = u.whole ? whole_set_classes() : (opt.dim == 3 ? spatial_generator_classes() : generator_classes());
      r.tally.name = all.at(u.cls).name;
      r.tally.what = all.at(u.cls).what;
      const std::vector<std::string> ms = u.whole ? whole_set_methods(methods_of(opt)) : methods_of(opt);
      for (const auto& m : ms) r.tally.methods.push_back(MethodTally{m, 0, 0, 0, 0, 0, {}});
      read_tally(j.at("tally"), r.tally, where);
    } catch (const json::exception& e) {
      throw InputError(where, 0, key + ": " + e.what());
    }
  }
  for (std::size_t p = 0; p < units.size(); ++p)
    if (!seen[p]) throw InputError(paths.at(0), 0, "unit " + std::to_string(p) + " of the campaign is in no shard");
  return out;
}

}  // namespace fcv::fuzz
