// cli/fcv.cpp — the `fcv` executable (docs/cli.md), on CLI11: `fcv CMD --help` for every command, `--opt value`
// and `--opt=value`, an option given twice is an error. Commands: compare, enumerate, classify, report, fuzz,
// shrink, methods. Bad input: one line `fcv: FILE:LINE: what is wrong`, exit status 2. Usage errors: `fcv: ...`,
// exit status 2. A bug found by a check (exact paths disagree, a certificate rejected): exit status 1.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "harness/regions.hpp"
#include "harness/external.hpp"
#include "model/contacts_io.hpp"
#include "support/memory.hpp"
#include "support/parallel.hpp"

namespace fcv::cli {

// "K/N", 0 ≤ K < N: one shard of the anchors (model/quad.hpp Shard); "" the whole run.
Shard parse_shard(const std::string& text) {
  if (text.empty()) return {};
  unsigned long k = 0, n = 0;
  char tail = 0;
  if (text.find_first_not_of("0123456789/") != std::string::npos ||
      std::sscanf(text.c_str(), "%lu/%lu%c", &k, &n, &tail) != 2 || n == 0 || k >= n || n > 1000000)
    throw UsageError("--shard is K/N with 0 <= K < N <= 1000000, not '" + text + "'");
  return {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(n)};
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw InputError(path, 0, "cannot write file");
}

const Method& method_or_usage(const std::string& name) {
  const Method* m = find_method(name);
  if (!m) throw UsageError("unknown method '" + name + "' (fcv methods lists them)");
  return *m;
}

void add_external(CLI::App* c, ExternalArgs& e) {
  c->add_option("--method", e.specs, "an external method: plugin:NAME=PATH or cmd:NAME=COMMAND (repeatable; "
                                     "docs/external-methods.md)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->allow_extra_args(false);
  add_declare(c, e);
}

void add_declare(CLI::App* c, ExternalArgs& e) {
  c->add_option("--declare", e.declarations, "NAME:KEY=VALUE[,KEY=VALUE...]: an external method's contract, "
                                             "boundary, dim or arg (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->allow_extra_args(false);
  c->add_option("--timeout", e.timeout, "cmd methods: seconds to wait for each answer")->check(CLI::PositiveNumber);
}

const Method& method_or_spec(const std::string& s, const ExternalArgs& e) {
  if (s.rfind("plugin:", 0) == 0 || s.rfind("cmd:", 0) == 0)
    return *find_method(register_externals({s}, e.declarations, e.timeout).at(0));
  if (!e.declarations.empty()) throw UsageError("--declare is for external methods (--method plugin:... or cmd:...)");
  return method_or_usage(s);
}

std::vector<std::string> register_external_args(const ExternalArgs& e) {
  return register_externals(e.specs, e.declarations, e.timeout);
}

void add_common(CLI::App* c, Common& o, bool timing) {
  c->add_flag("--quiet", o.quiet, "no progress lines on stderr")->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  c->add_option("--threads", o.threads, "threads of the parallel loops (default: the hardware's)")
      ->check(CLI::Range(1u, 1024u));
  c->add_option("--max-memory", o.max_memory,
                "memory for the verdict vectors of all-quadruple runs, e.g. 4G (default: the physical memory)");
  if (timing)
    c->add_flag("--no-timing", o.no_timing, "leave times out of the outputs (same input, same bytes)")
        ->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

int Commands::run(const std::string& cmd) const {
  if (cmd == "methods") {
    for (const auto& m : registry()) {
      // a method of another property than force closure shows that property as its contract (docs/ponce.md)
      const std::string contract = m.info.property == "force-closure" ? contract_name(m.info.contract)
                                                                       : "decides-" + m.info.property;
      std::printf("%-16s %-6s %-10s %-22s %s%s\n", m.name().c_str(), tier_name(m.info.tier), contract.c_str(),
                  domain_name(m.info.domain), m.info.source.c_str(),
                  m.is_available() ? "" : "  [unavailable on this machine]");
    }
    // seed 004's projections and regions run on faces of a mesh (fcv regions), not on quadruples
    for (const auto& a : region_algorithms())
      std::printf("%-16s %-6s %-10s %-22s %s\n", a.name.c_str(), a.tier.c_str(), "region", "faces-of-a-mesh-4",
                  a.source.c_str());
    return 0;
  }
  return runners.at(cmd)();
}

}  // namespace fcv::cli

namespace {

int run(int argc, char** argv) {
  using namespace fcv::cli;
  CLI::App app{"fcv: exact-arithmetic verification of grasp force-closure predicates (docs/cli.md)", "fcv"};
  app.require_subcommand(1, 1);
  app.fallthrough(false);
  Commands cmds;
  add_compare(app, cmds);
  add_enumerate(app, cmds);
  add_classify(app, cmds);
  add_report(app, cmds);
  add_fuzz(app, cmds);
  add_shrink(app, cmds);
  add_gate(app, cmds);
  add_import(app, cmds);
  add_regions(app, cmds);
  add_merge(app, cmds);
  add_campaign(app, cmds);
  add_decode(app, cmds);
  app.add_subcommand("methods", "list every method: name, tier, contract, input domain, source");
  const auto known = app.get_subcommands([&](const CLI::App* s) { return argc >= 2 && s->get_name() == argv[1]; });
  if (argc >= 2 && argv[1][0] != '-' && known.empty()) {
    std::fprintf(stderr, "fcv: unknown command '%s'\nrun 'fcv --help' for the commands\n", argv[1]);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fcv: %s\nrun 'fcv --help' or 'fcv COMMAND --help' for usage\n", e.what());
    return 2;
  }
  for (CLI::App* sub : app.get_subcommands()) {
    const Common* c = cmds.common_of(sub->get_name());
    if (c && c->threads) fcv::set_threads(c->threads);
    if (c && !c->max_memory.empty()) {
      const auto b = fcv::parse_size(c->max_memory);
      if (!b) {
        std::fprintf(stderr, "fcv: --max-memory: '%s' is not a size (e.g. 4G, 512M, 100000)\n", c->max_memory.c_str());
        return 2;
      }
      fcv::set_memory_limit(*b);
    }
    return cmds.run(sub->get_name());
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using fcv::InputError;
  try {
    const int rc = run(argc, argv);
    fcv::shutdown_external_methods();
    return rc;
  } catch (const fcv::ExternalFailure& e) {
    std::fprintf(stderr, "fcv: %s\n", e.what());
    fcv::shutdown_external_methods();
    return 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "fcv: %s:%ld: %s\n", e.file().c_str(), e.line(), e.message().c_str());
    return 2;
  } catch (const fcv::cli::UsageError& e) {
    std::fprintf(stderr, "fcv: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fcv: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fcv: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcv: %s\n", e.what());
    return 1;
  }
}
