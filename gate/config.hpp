// gate/config.hpp — the gate's config file (docs/gate.md §Config): methods (built-in or external), the corpus
// objects, the fuzz classes and budget, the seed, and the thresholds per object, class and method. TOML (toml++,
// Debian libtomlplusplus-dev) or JSON (nlohmann/json, Debian nlohmann-json3-dev), one schema; every defect is an
// InputError FILE:LINE (JSON: the line of a syntax error; line 0 with the key's path for the schema).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "peers/external_method.hpp"

namespace fcv::gate {

// Upper bounds of one test case; an absent bound is no bound.
struct Limits {
  std::optional<double> fault_ratio;                 // faults / judged queries (by contract; boundary apart)
  std::optional<std::uint64_t> faults, boundary_faults, failures, soundness_violations;
};

struct MethodEntry {
  std::string name;
  std::string builtin;  // a built-in method's name, or "" for an external one (decl)
  ExternalDecl decl;
};

struct GateConfig {
  std::string file, dir;        // the config and its directory (relative paths are taken from there)
  std::string name = "fcv gate";
  std::uint64_t seed = 1;
  double timeout = 60;
  bool check_oracles = true;    // the kernel checker on every planar object (an exact-path BUG: exit 1)
  std::vector<MethodEntry> methods;
  // corpus
  std::vector<std::string> embedded = {"2d", "3d"};  // sets of the embedded corpus: 2d, 3d, 2d-exact, 3d-exact
  std::vector<std::string> objects;                  // only these objects ("" : all)
  std::vector<std::string> files;                    // own contacts files (resolved)
  std::uint64_t sample = 20000, sample_3d = 500;     // quadruples per object (0: all C(n,4))
  // fuzz
  bool fuzz = true;
  std::vector<std::string> classes;                  // "": every class of each dimension a method needs
  std::uint64_t fuzz_count = 32, fuzz_seed = 1;
  // thresholds
  Limits defaults;
  std::map<std::string, Limits> per_object, per_class, per_method;
  // The bounds of one case: the defaults, then the method's, then the object's or class's.
  Limits limits_for(const std::string& suite, const std::string& object, const std::string& method) const;
};

GateConfig read_gate_config(const std::string& path);

}  // namespace fcv::gate
