// cli/cmd_gate.cpp — `fcv gate CONFIG [--junit OUT] [--plots DIR] [--baseline FILE [--update-baseline]]`,
// `fcv gate CONFIG --shard K/N --partial OUT` and `fcv gate CONFIG --merge PARTIAL… [outputs]` (docs/gate.md): the CI gate. Exit 0 within the thresholds (or no regression against the baseline), 1 when a
// test case fails or fcv's exact paths disagree, 2 for a bad config or input.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/commands.hpp"
#include "gate/gate.hpp"
#include "model/contacts_io.hpp"
#include "peers/python_peer.hpp"

namespace fcv::cli {

namespace {

struct GateArgs {
  std::string config, junit, plots, baseline, json, reproducers, shard, partial;
  std::vector<std::string> merge;
  bool update_baseline = false, github = false, no_github = false;
};

// --shard K/N --partial OUT: the shard's partial result only (docs/gate.md §Shards).
int run_gate_shard_cmd(const GateArgs& a, const gate::GateConfig& c, const Common& common) {
  if (a.partial.empty() || a.shard.empty()) throw UsageError("--shard K/N and --partial OUT go together");
  if (!a.merge.empty()) throw UsageError("--merge joins the shards' partial results; it does not take --shard");
  if (!a.junit.empty() || !a.json.empty() || !a.plots.empty() || !a.baseline.empty() || !a.reproducers.empty())
    throw UsageError("a gate shard writes its --partial file only; give --junit, --json, --plots, --baseline and "
                     "--reproducers to the --merge run");
  gate::GateOptions o;
  o.shard = parse_shard(a.shard);
  o.progress = !common.quiet;
  write_text(a.partial, gate::run_gate_shard(c, o));
  return 0;
}

int run_gate_cmd(const GateArgs& a, const Common& common) {
  if (a.update_baseline && a.baseline.empty()) throw UsageError("--update-baseline needs --baseline FILE");
  const gate::GateConfig c = gate::read_gate_config(a.config);
  if (!a.shard.empty() || !a.partial.empty()) return run_gate_shard_cmd(a, c, common);
  gate::GateOptions o;
  o.merge = a.merge;
  o.baseline = a.baseline;
  o.update_baseline = a.update_baseline;
  o.progress = !common.quiet;
  o.pictures = !a.plots.empty();
  o.reproducers = a.reproducers;
  if (o.reproducers.empty() && !a.junit.empty()) {
    const std::filesystem::path j(a.junit);
    o.reproducers = (j.parent_path() / (j.stem().string() + "-reproducers")).string();
  }
  gate::GateResult r = gate::run_gate(c, o);
  if (a.update_baseline) {
    write_text(a.baseline, gate::baseline_json(r));
    r.baseline_written = true;
  }
  std::fputs(gate::gate_summary(r).c_str(), stdout);
  const char* gh = std::getenv("GITHUB_ACTIONS");
  if (!a.no_github && (a.github || (gh && std::string(gh) == "true"))) std::fputs(gate::gate_annotations(r).c_str(), stdout);
  if (!a.junit.empty()) write_text(a.junit, gate::gate_junit(r, !common.no_timing));
  if (!a.json.empty()) {
    Json j;
    gate::gate_json(j, r, !common.no_timing);
    write_text(a.json, j.str() + "\n");
  }
  if (!a.plots.empty()) {
    std::filesystem::create_directories(a.plots);
    const std::string pj = (std::filesystem::path(a.plots) / "plots.json").string();
    write_text(pj, gate::gate_plots_json(r));
    std::fflush(stdout);
    if (run_peer_script("fcv_plots.py", {pj, "--out", a.plots}) != 0)
      throw std::runtime_error("scripts/fcv_plots.py failed on " + pj);
  }
  if (a.update_baseline) {
    std::fprintf(stderr, "fcv gate: baseline written to %s\n", a.baseline.c_str());
    return r.bugs.empty() ? 0 : 1;
  }
  return r.status();
}

}  // namespace

void add_gate(CLI::App& app, Commands& c) {
  static GateArgs args;
  GateArgs* a = &args;
  CLI::App* s = app.add_subcommand("gate", "the CI gate: methods × corpus and fuzz classes against thresholds or a baseline");
  s->add_option("CONFIG", a->config, "the gate's config, gate.toml or gate.json (docs/gate.md)")->required();
  s->add_option("--junit", a->junit, "write JUnit XML here (one test case per object × method and class × method)");
  s->add_option("--json", a->json, "write the gate JSON (docs/gate.md §Outputs) here");
  s->add_option("--plots", a->plots, "write pictures and report.html into this directory (matplotlib)");
  s->add_option("--baseline", a->baseline, "fail only on regressions against this baseline file");
  s->add_flag("--update-baseline", a->update_baseline, "write the baseline file (--baseline) from this run");
  s->add_option("--reproducers", a->reproducers,
                "write the failing cases' reproducers (contacts files) here (default: beside --junit)");
  s->add_option("--shard", a->shard, "K/N: only shard K of N of the all-quadruple corpus objects, to --partial (docs/gate.md §Shards)");
  s->add_option("--partial", a->partial, "write the shard's mergeable partial result here");
  s->add_option("--merge", a->merge, "judge the corpus from these shards' --partial files (every shard once), then fuzz")
      ->expected(1, -1);
  s->add_flag("--github", a->github, "print GitHub Actions annotations (default: when GITHUB_ACTIONS=true)");
  s->add_flag("--no-github", a->no_github, "never print GitHub Actions annotations");
  Common& common = c.common_for("gate");
  add_common(s, common, true);
  c.runners["gate"] = [a, &common] { return run_gate_cmd(*a, common); };
}

}  // namespace fcv::cli
