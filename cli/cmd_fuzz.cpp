// cli/cmd_fuzz.cpp — `fcv fuzz` (a seeded differential campaign over the degeneracy classes, docs/cli.md §fuzz) and
// `fcv shrink FILE --method NAME` (a minimal disagreeing contact set into corpus/regressions/).
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "fuzz/campaign.hpp"
#include "fuzz/fuzz_partial.hpp"
#include "fuzz/generators.hpp"
#include "fuzz/shrink.hpp"
#include "harness/compare.hpp"
#include "model/contacts_io.hpp"

namespace fcv::cli {

namespace {

struct FuzzArgs {
  unsigned dim = 2;
  std::uint64_t seconds = 0, count = 0, seed = 1, whole_max = 40, whole_oracle_quads = 256;
  std::uint64_t whole_sets = 0;
  CLI::Option* whole_opt = nullptr;
  std::string methods, json, reproducers, shard, partial;
  std::vector<std::string> merge;
  ExternalArgs external;
};

fuzz::FuzzOptions fuzz_options(const FuzzArgs& a, const Common& common) {
  fuzz::FuzzOptions fo;
  if (a.dim != 2 && a.dim != 3) throw UsageError("--dim is 2 (planar frictionless) or 3 (spatial frictional)");
  fo.dim = static_cast<int>(a.dim);
  fo.count = a.count;
  fo.seed = a.seed;
  // whole contact sets per whole-set class (dim 2): default one per 16 small sets of a class, at least 2
  fo.whole_count = a.dim == 2 ? std::max<std::uint64_t>(2, (fo.count ? fo.count : 200) / 16) : 0;
  if (a.whole_opt->count()) fo.whole_count = a.whole_sets;
  if (a.dim == 3 && fo.whole_count) throw UsageError("--whole-sets is for --dim 2");
  if (a.whole_max < 5 || a.whole_max > 40) throw UsageError("--whole-max-contacts is 5 to 40");
  fuzz::set_whole_set_max_contacts(static_cast<int>(a.whole_max));
  fo.whole_oracle_quads = a.whole_oracle_quads;
  fo.seconds = static_cast<double>(a.seconds);
  fo.progress = !common.quiet;
  fo.methods = split_commas(a.methods);
  for (const auto& n : register_external_args(a.external)) fo.methods.push_back(n);
  for (const auto& m : fo.methods) {
    const Method& mm = method_or_usage(m);
    if (mm.info.tier != Tier::Float) throw UsageError("fuzz compares float methods with the oracle; '" + m + "' is not one");
    if (mm.spatial() != (a.dim == 3))
      throw UsageError("method '" + m + "' takes " + (mm.spatial() ? "spatial" : "planar") + " contacts; use --dim " +
                       (mm.spatial() ? "3" : "2"));
  }
  return fo;
}

// The first reproducer of each method and class, as contacts files.
void write_reproducers(const fuzz::FuzzResult& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& c : r.classes)
    for (const auto& m : c.methods) {
      if (m.reproducers.empty()) continue;
      ContactSet s;
      s.object = c.name;
      s.dim = m.reproducers[0].dim;
      s.mu = m.reproducers[0].mu;
      s.contacts = m.reproducers[0].contacts;
      write_contacts_file(dir + "/" + m.name + "--" + c.name + ".contacts", s,
                          "fcv fuzz reproducer: " + m.name + " disagrees with " + (s.dim == 3 ? "complete" : "exact") +
                              " on 0 1 2 3 (class " + c.name + ")");
    }
}

void check_shard_args(const FuzzArgs& a, const fuzz::FuzzOptions& fo) {
  if (a.shard.empty() != a.partial.empty()) throw UsageError("--shard K/N and --partial FILE go together");
  if (!a.shard.empty() && !a.merge.empty()) throw UsageError("--merge takes every shard's partial result, not --shard");
  if ((!a.shard.empty() || !a.merge.empty()) && fo.seconds > 0)
    throw UsageError("a campaign with --seconds has no shards (its units depend on the clock): give --count");
  if (!a.shard.empty() && (!a.json.empty() || !a.reproducers.empty()))
    throw UsageError("a shard writes its partial result (--partial), not --json or --reproducers: merge the shards "
                     "with --merge");
}

int run_fuzz_cmd(const FuzzArgs& a, const Common& common) {
  const fuzz::FuzzOptions fo = fuzz_options(a, common);
  check_shard_args(a, fo);
  fuzz::FuzzResult r;
  try {
    if (!a.shard.empty()) {
      const Shard sh = parse_shard(a.shard);
      write_text(a.partial, fuzz::fuzz_partial_document(fo, sh, fuzz::run_fuzz_units(fo, sh)));
      if (!common.quiet)
        std::fprintf(stderr, "fcv: wrote %s (shard %u/%u of the campaign)\n", a.partial.c_str(), sh.k, sh.count);
      return 0;
    }
    r = a.merge.empty() ? fuzz::run_fuzz(fo) : fuzz::merge_fuzz_units(fo, fuzz::read_fuzz_partials(fo, a.merge));
  } catch (const fuzz::FuzzBug& e) {
    std::fprintf(stderr, "fcv: BUG: %s\n", e.what());
    return 1;
  }
  std::fputs(fuzz::fuzz_table(r).c_str(), stdout);
  if (!a.json.empty()) {
    Json j;
    fuzz::fuzz_json(j, r, !common.no_timing);
    write_text(a.json, j.str() + "\n");
  }
  if (!a.reproducers.empty()) write_reproducers(r, a.reproducers);
  return 0;
}

struct ShrinkArgs {
  std::string file, method, out = "corpus/regressions";
  ExternalArgs external;
};

int run_shrink(const ShrinkArgs& a) {
  const ContactSet cs = read_contacts_file(a.file);
  const Method& m = method_or_spec(a.method, a.external);
  if (m.info.tier != Tier::Float)
    throw UsageError("shrink reduces a float method's disagreement; '" + m.name() + "' is not one");
  run_method_check(m, cs);
  const fuzz::ShrinkResult r = fuzz::shrink(cs, m);
  const std::string path = fuzz::write_regression(r, m, a.out);
  std::printf("%s: %s says %s, %s says %s (%d simplifications)\n", path.c_str(), m.name().c_str(),
              r.said ? "fc" : "not-fc", cs.dim == 3 ? "complete" : "exact", r.exact ? "fc" : "not-fc",
              r.accepted_steps);
  return 0;
}

}  // namespace

void add_fuzz(CLI::App& app, Commands& c) {
  static FuzzArgs args;
  FuzzArgs* a = &args;
  CLI::App* s = app.add_subcommand("fuzz", "a seeded differential campaign over the degeneracy classes");
  s->add_option("--dim", a->dim, "2: planar frictionless classes; 3: spatial frictional classes")->capture_default_str();
  s->add_option("--seconds", a->seconds, "time budget");
  s->add_option("--count", a->count, "contact sets per class (default 200 without --seconds)");
  s->add_option("--seed", a->seed, "the campaign's seed")->capture_default_str();
  s->add_option("--methods", a->methods, "float methods, comma-separated (default: every available one)");
  add_external(s, a->external);
  a->whole_opt = s->add_option("--whole-sets", a->whole_sets, "whole contact sets per whole-set class (dim 2)");
  s->add_option("--whole-max-contacts", a->whole_max, "the whole sets' largest size (5 to 40)")->capture_default_str();
  s->add_option("--whole-oracle-quads", a->whole_oracle_quads, "quadruples per whole set for the slow exact paths")
      ->capture_default_str();
  s->add_option("--json", a->json, "write the fuzz JSON (docs/cli.md) to this file");
  s->add_option("--reproducers", a->reproducers, "write the first reproducer of each method and class here");
  s->add_option("--shard", a->shard, "K/N: run only shard K of N of the campaign's units, into --partial "
                "(docs/sharding.md §Fuzz shards)");
  s->add_option("--partial", a->partial, "with --shard: the shard's partial result");
  s->add_option("--merge", a->merge, "the campaign from these partial results, one per shard (any order)")
      ->expected(1, -1);
  Common& common = c.common_for("fuzz");
  add_common(s, common, true);
  c.runners["fuzz"] = [a, &common] { return run_fuzz_cmd(*a, common); };
}

void add_shrink(CLI::App& app, Commands& c) {
  static ShrinkArgs args;
  ShrinkArgs* a = &args;
  CLI::App* s = app.add_subcommand("shrink", "a minimal disagreeing contact set, written as a regression");
  s->add_option("FILE", a->file, "a contacts file on which the method disagrees with the oracle")->required();
  s->add_option("--method", a->method, "the float method: a name, or plugin:NAME=PATH / cmd:NAME=COMMAND")->required();
  add_declare(s, a->external);
  s->add_option("--out", a->out, "the directory of the regression file")->capture_default_str();
  Common& common = c.common_for("shrink");
  add_common(s, common, false);
  c.runners["shrink"] = [a] { return run_shrink(*a); };
}

}  // namespace fcv::cli
