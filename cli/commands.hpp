// cli/commands.hpp — the commands of `fcv` (docs/cli.md): each add_…() declares its options on the CLI11 app and
// registers the function that runs it; cli/fcv.cpp parses and dispatches.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/registry.hpp"

namespace fcv::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Options every computing command takes.
struct Common {
  bool quiet = false;
  bool no_timing = false;
  unsigned threads = 0;  // 0: the hardware's
  std::string max_memory;  // --max-memory SIZE ("": the machine's physical memory)
};

struct Commands {
  std::map<std::string, std::function<int()>> runners;
  std::map<std::string, Common> common;
  Common& common_for(const std::string& cmd) { return common[cmd]; }
  const Common* common_of(const std::string& cmd) const {
    auto it = common.find(cmd);
    return it == common.end() ? nullptr : &it->second;
  }
  int run(const std::string& cmd) const;
};

void add_compare(CLI::App& app, Commands& c);    // cli/cmd_compare.cpp
void add_enumerate(CLI::App& app, Commands& c);  // cli/cmd_enumerate.cpp
void add_classify(CLI::App& app, Commands& c);   // cli/cmd_enumerate.cpp
void add_report(CLI::App& app, Commands& c);     // cli/cmd_report.cpp
void add_fuzz(CLI::App& app, Commands& c);       // cli/cmd_fuzz.cpp
void add_shrink(CLI::App& app, Commands& c);     // cli/cmd_fuzz.cpp
void add_gate(CLI::App& app, Commands& c);       // cli/cmd_gate.cpp
void add_import(CLI::App& app, Commands& c);     // cli/cmd_import.cpp
void add_regions(CLI::App& app, Commands& c);    // cli/cmd_regions.cpp
void add_merge(CLI::App& app, Commands& c);      // cli/cmd_compare.cpp
void add_campaign(CLI::App& app, Commands& c);   // cli/cmd_campaign.cpp
void add_decode(CLI::App& app, Commands& c);     // cli/cmd_decode.cpp

// External methods (docs/external-methods.md): --method SPEC (repeated), --declare NAME:KEY=VALUE,…, --timeout.
struct ExternalArgs {
  std::vector<std::string> specs, declarations;
  double timeout = 60;
};
void add_external(CLI::App* c, ExternalArgs& e);
void add_declare(CLI::App* c, ExternalArgs& e);  // --declare and --timeout only (commands whose --method is one)
// A built-in method's name, or an external method's spec (plugin:…, cmd:…) with the declarations of e.
const Method& method_or_spec(const std::string& s, const ExternalArgs& e);
// Loads or starts the declared methods and registers them; their names, in order.
std::vector<std::string> register_external_args(const ExternalArgs& e);

// helpers (cli/fcv.cpp)
void add_common(CLI::App* c, Common& o, bool timing);
std::vector<std::string> split_commas(const std::string& s);
Shard parse_shard(const std::string& text);  // --shard K/N ("": the whole run); UsageError when malformed
void write_text(const std::string& path, const std::string& text);
const Method& method_or_usage(const std::string& name);

}  // namespace fcv::cli
