// gate/config.cpp — see config.hpp. A TOML file is read by toml++ and turned into the same JSON tree a JSON file
// gives (keeping each key's line), and one schema walk reads that tree.
#include "gate/config.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <toml++/toml.h>

#include "fuzz/generators.hpp"
#include "fuzz/generators3d.hpp"
#include "harness/external.hpp"
#include "model/contacts_io.hpp"

namespace fcv::gate {

namespace {

using nlohmann::json;

struct Tree {
  std::string file;
  json root;
  std::map<std::string, long> lines;  // JSON pointer → line (TOML)
  [[noreturn]] void fail(const std::string& path, const std::string& msg) const {
    auto it = lines.find(path);
    std::string where = path.empty() ? "" : path.substr(1);
    for (auto& c : where)
      if (c == '/') c = '.';
    throw InputError(file, it == lines.end() ? 0 : it->second, (where.empty() ? "" : where + ": ") + msg);
  }
};

json from_toml(const toml::node& n, const std::string& path, std::map<std::string, long>& lines) {
  lines[path] = static_cast<long>(n.source().begin.line);
  if (const auto* t = n.as_table()) {
    json o = json::object();
    for (const auto& [k, v] : *t) o[std::string(k.str())] = from_toml(v, path + "/" + std::string(k.str()), lines);
    return o;
  }
  if (const auto* a = n.as_array()) {
    json arr = json::array();
    for (std::size_t i = 0; i < a->size(); ++i) arr.push_back(from_toml((*a)[i], path + "/" + std::to_string(i), lines));
    return arr;
  }
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* b = n.as_boolean()) return b->get();
  return nullptr;  // dates and times: refused by the schema
}

Tree read_tree(const std::string& path) {
  Tree t;
  t.file = path;
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot read file");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  const auto ext = std::filesystem::path(path).extension().string();
  if (ext == ".toml") {
    try {
      const toml::table tbl = toml::parse(text, path);
      t.root = from_toml(tbl, "", t.lines);
    } catch (const toml::parse_error& e) {
      throw InputError(path, static_cast<long>(e.source().begin.line), std::string(e.description()));
    }
  } else if (ext == ".json") {
    try {
      t.root = json::parse(text);
    } catch (const json::parse_error& e) {
      long line = 1;
      for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) line += text[i] == '\n';
      std::string msg = e.what();
      const auto p = msg.find("parse error");
      throw InputError(path, line, "JSON " + (p == std::string::npos ? msg : msg.substr(p)));
    }
    if (!t.root.is_object()) t.fail("", "the config must be an object");
  } else {
    throw InputError(path, 0, "a gate config is a .toml or a .json file");
  }
  return t;
}

// Typed reads with the key's path in every message.
struct Walk {
  const Tree& t;
  void keys(const json& o, const std::string& path, std::initializer_list<const char*> allowed) const {
    if (!o.is_object()) t.fail(path, "must be a table");
    for (const auto& [k, v] : o.items()) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        t.fail(path + "/" + k, "unknown key (expected one of: " + list + ")");
      }
    }
  }
  std::string str(const json& v, const std::string& path) const {
    if (!v.is_string()) t.fail(path, "must be a string");
    return v.get<std::string>();
  }
  std::uint64_t count(const json& v, const std::string& path) const {
    if (!v.is_number_integer() || v.get<long long>() < 0) t.fail(path, "must be a whole number >= 0");
    return v.get<std::uint64_t>();
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number() || !(v.get<double>() >= 0)) t.fail(path, "must be a number >= 0");
    return v.get<double>();
  }
  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) t.fail(path, "must be true or false");
    return v.get<bool>();
  }
  std::vector<std::string> strings(const json& v, const std::string& path) const {
    if (!v.is_array()) t.fail(path, "must be a list of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(str(v[i], path + "/" + std::to_string(i)));
    return out;
  }
  Limits limits(const json& o, const std::string& path) const {
    keys(o, path, {"fault_ratio", "faults", "boundary_faults", "failures", "soundness_violations"});
    Limits l;
    if (o.contains("fault_ratio")) {
      l.fault_ratio = number(o["fault_ratio"], path + "/fault_ratio");
      if (*l.fault_ratio > 1) t.fail(path + "/fault_ratio", "is a ratio: 0 to 1");
    }
    if (o.contains("faults")) l.faults = count(o["faults"], path + "/faults");
    if (o.contains("boundary_faults")) l.boundary_faults = count(o["boundary_faults"], path + "/boundary_faults");
    if (o.contains("failures")) l.failures = count(o["failures"], path + "/failures");
    if (o.contains("soundness_violations"))
      l.soundness_violations = count(o["soundness_violations"], path + "/soundness_violations");
    return l;
  }
};

std::string resolve(const std::string& dir, const std::string& p) {
  const std::filesystem::path x(p);
  return x.is_relative() ? (std::filesystem::path(dir) / x).lexically_normal().string() : p;
}

// ${NAME} replaced by the environment variable NAME (fcv_add_gate passes plugin paths so).
std::string expand(const Walk& w, const std::string& s, const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
      const auto e = s.find('}', i + 2);
      if (e == std::string::npos) w.t.fail(path, "unterminated ${ in '" + s + "'");
      const std::string name = s.substr(i + 2, e - i - 2);
      const char* v = std::getenv(name.c_str());
      if (!v) w.t.fail(path, "the environment variable " + name + " is not set");
      out += v;
      i = e;
    } else {
      out += s[i];
    }
  }
  return out;
}

MethodEntry method_entry(const Walk& w, const json& m, const std::string& path, const GateConfig& c) {
  w.keys(m, path, {"name", "builtin", "plugin", "cmd", "contract", "boundary", "dim", "arg"});
  MethodEntry e;
  if (!m.contains("name")) w.t.fail(path, "a method needs a name");
  e.name = w.str(m["name"], path + "/name");
  const int kinds = m.contains("builtin") + m.contains("plugin") + m.contains("cmd");
  if (kinds != 1) w.t.fail(path, "a method has exactly one of builtin, plugin, cmd");
  if (m.contains("builtin")) {
    e.builtin = w.str(m["builtin"], path + "/builtin");
    for (const char* k : {"contract", "boundary", "dim", "arg"})
      if (m.contains(k)) w.t.fail(path + "/" + k, "is declared by fcv for a built-in method");
    if (e.name != e.builtin) w.t.fail(path + "/name", "a built-in method keeps its name ('" + e.builtin + "')");
    return e;
  }
  ExternalDecl& d = e.decl;
  d.name = e.name;
  d.kind = m.contains("plugin") ? "plugin" : "cmd";
  d.target = expand(w, w.str(m[d.kind], path + "/" + d.kind), path + "/" + d.kind);
  d.base_dir = c.dir;
  d.timeout = c.timeout;
  d.origin = c.file;
  for (const char* k : {"contract", "boundary", "arg", "dim"}) {
    if (!m.contains(k)) continue;
    const std::string kp = path + "/" + k;
    const std::string v = std::string(k) == "dim" ? std::to_string(w.count(m[k], kp)) : w.str(m[k], kp);
    try {
      set_declaration(d, k, v);
    } catch (const std::invalid_argument& ex) {
      w.t.fail(kp, ex.what());
    }
  }
  return e;
}

}  // namespace

Limits GateConfig::limits_for(const std::string& suite, const std::string& object, const std::string& method) const {
  Limits l = defaults;
  auto over = [&l](const Limits& x) {
    if (x.fault_ratio) l.fault_ratio = x.fault_ratio;
    if (x.faults) l.faults = x.faults;
    if (x.boundary_faults) l.boundary_faults = x.boundary_faults;
    if (x.failures) l.failures = x.failures;
    if (x.soundness_violations) l.soundness_violations = x.soundness_violations;
  };
  if (auto it = per_method.find(method); it != per_method.end()) over(it->second);
  // an object or class by its short name (hexagon, nudged-exact), then by its full one (2d/hexagon)
  const auto& m = suite == "fuzz" ? per_class : per_object;
  const auto slash = object.rfind('/');
  if (slash != std::string::npos)
    if (auto it = m.find(object.substr(slash + 1)); it != m.end()) over(it->second);
  if (auto it = m.find(object); it != m.end()) over(it->second);
  return l;
}

GateConfig read_gate_config(const std::string& path) {
  const Tree t = read_tree(path);
  const Walk w{t};
  const json& r = t.root;
  GateConfig c;
  c.file = path;
  c.dir = std::filesystem::absolute(std::filesystem::path(path)).parent_path().lexically_normal().string();
  w.keys(r, "", {"name", "seed", "timeout", "check_oracles", "method", "corpus", "fuzz", "thresholds"});
  if (r.contains("name")) c.name = w.str(r["name"], "/name");
  if (r.contains("seed")) c.seed = w.count(r["seed"], "/seed");
  c.fuzz_seed = c.seed;
  if (r.contains("timeout")) {
    c.timeout = w.number(r["timeout"], "/timeout");
    if (c.timeout <= 0) t.fail("/timeout", "must be > 0 seconds");
  }
  if (r.contains("check_oracles")) c.check_oracles = w.boolean(r["check_oracles"], "/check_oracles");
  if (!r.contains("method") || !r["method"].is_array() || r["method"].empty())
    t.fail("/method", "the config needs at least one method ([[method]] in TOML, \"method\": [...] in JSON)");
  for (std::size_t i = 0; i < r["method"].size(); ++i) {
    const std::string p = "/method/" + std::to_string(i);
    c.methods.push_back(method_entry(w, r["method"][i], p, c));
    for (std::size_t k = 0; k + 1 < c.methods.size(); ++k)
      if (c.methods[k].name == c.methods.back().name) t.fail(p + "/name", "'" + c.methods.back().name + "' twice");
  }
  if (r.contains("corpus")) {
    const json& o = r["corpus"];
    w.keys(o, "/corpus", {"embedded", "objects", "files", "sample", "sample_3d"});
    if (o.contains("embedded")) {
      if (o["embedded"].is_boolean()) c.embedded = o["embedded"].get<bool>() ? c.embedded : std::vector<std::string>{};
      else c.embedded = w.strings(o["embedded"], "/corpus/embedded");
      for (std::size_t i = 0; i < c.embedded.size(); ++i)
        if (c.embedded[i] != "2d" && c.embedded[i] != "3d" && c.embedded[i] != "2d-exact" && c.embedded[i] != "3d-exact")
          t.fail("/corpus/embedded/" + std::to_string(i), "'" + c.embedded[i] + "' (2d, 3d, 2d-exact or 3d-exact)");
    }
    if (o.contains("objects")) c.objects = w.strings(o["objects"], "/corpus/objects");
    if (o.contains("files"))
      for (const auto& f : w.strings(o["files"], "/corpus/files")) c.files.push_back(resolve(c.dir, f));
    if (o.contains("sample")) c.sample = w.count(o["sample"], "/corpus/sample");
    if (o.contains("sample_3d")) c.sample_3d = w.count(o["sample_3d"], "/corpus/sample_3d");
  }
  if (r.contains("fuzz")) {
    const json& o = r["fuzz"];
    w.keys(o, "/fuzz", {"enabled", "classes", "count", "seed"});
    if (o.contains("enabled")) c.fuzz = w.boolean(o["enabled"], "/fuzz/enabled");
    if (o.contains("classes")) c.classes = w.strings(o["classes"], "/fuzz/classes");
    for (std::size_t i = 0; i < c.classes.size(); ++i) {  // checked here, before any run
      bool known = false;
      for (const auto* all : {&fuzz::generator_classes(), &fuzz::spatial_generator_classes()})
        for (const auto& g : *all) known = known || g.name == c.classes[i];
      if (!known)
        t.fail("/fuzz/classes/" + std::to_string(i), "no class '" + c.classes[i] + "' (docs/corpus.md §Fuzz classes)");
    }
    if (o.contains("count")) c.fuzz_count = w.count(o["count"], "/fuzz/count");
    if (o.contains("seed")) c.fuzz_seed = w.count(o["seed"], "/fuzz/seed");
    if (c.fuzz && c.fuzz_count == 0) t.fail("/fuzz/count", "must be > 0 (or enabled = false)");
  }
  if (r.contains("thresholds")) {
    const json& o = r["thresholds"];
    w.keys(o, "/thresholds",
           {"fault_ratio", "faults", "boundary_faults", "failures", "soundness_violations", "object", "class", "method"});
    json base = json::object();
    for (const auto& [k, v] : o.items())
      if (k != "object" && k != "class" && k != "method") base[k] = v;
    c.defaults = w.limits(base, "/thresholds");
    for (const char* group : {"object", "class", "method"}) {
      if (!o.contains(group)) continue;
      const std::string gp = std::string("/thresholds/") + group;
      if (!o[group].is_object()) t.fail(gp, "must be a table of names");
      auto& into = std::string(group) == "object" ? c.per_object : std::string(group) == "class" ? c.per_class : c.per_method;
      for (const auto& [name, v] : o[group].items()) into[name] = w.limits(v, gp + "/" + name);
    }
  }
  return c;
}

}  // namespace fcv::gate
