// cli/cmd_report.cpp — `fcv report [--corpus DIR] [--out DIR]` (docs/cli.md §report): the default campaign on the
// embedded corpus (or DIR) → OUT/report.md and OUT/report.json.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/contacts_io.hpp"
#include "report/report.hpp"

namespace fcv::cli {

namespace {

struct ReportArgs {
  std::string corpus, out = ".", exact_corpus;
  unsigned sample = 20000, peer_sample = 20000, fuzz_count = 256, fuzz_count_3d = 16, table1_n = 30,
           spatial_sample = 1000;
  unsigned sweep_sample = 2000;
  unsigned ponce_sample = 200, ponce_m_max = 0;
  bool full = false, no_pictures = false;
  std::string shard, partial;
  std::vector<std::string> merge;
  CLI::Option* table1_opt = nullptr;
  CLI::Option* out_opt = nullptr;
  ExternalArgs external;
};

// The exact-geometry variants with their unit-normal twins: from DIR, or embedded (none with --corpus alone).
void exact_variants(const ReportArgs& a, std::vector<ExactVariant>& exact2d, std::vector<ExactVariant>& exact3d) {
  if (!a.exact_corpus.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(a.exact_corpus, ec)) throw InputError(a.exact_corpus, 0, "cannot read directory");
    for (auto& v : exact_objects_in(a.exact_corpus)) {
      const bool planar = v.exact.dim == 2 && v.exact.mu == 0.0;
      if (v.unit.dim != v.exact.dim || v.unit.mu != v.exact.mu || v.unit.size() != v.exact.size() ||
          (v.exact.dim == 2 && !planar))
        throw InputError(v.unit.file, 0, "must be the twin of " + v.exact.file +
                                             " (same dim, mu and count; planar ones frictionless)");
      (planar ? exact2d : exact3d).push_back(std::move(v));
    }
  } else if (a.corpus.empty()) {
    exact2d = embedded_exact_objects();
    exact3d = embedded_exact_objects_3d();
  }
}

// The objects: every .contacts file of DIR (sorted), or the embedded corpus.
void corpus_objects(const ReportArgs& a, std::vector<ContactSet>& objects, std::vector<ContactSet>& objects3d) {
  if (a.corpus.empty()) {
    objects = embedded_objects();
    objects3d = embedded_objects_3d();
    return;
  }
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(a.corpus, ec))
    if (e.path().extension() == ".contacts") files.push_back(e.path().string());
  if (ec) throw InputError(a.corpus, 0, "cannot read directory");
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    ContactSet cs = read_contacts_file(f);
    if (cs.dim == 3) {
      objects3d.push_back(std::move(cs));
      continue;
    }
    if (cs.mu != 0.0) {
      std::fprintf(stderr, "fcv: %s: planar with friction (mu %g): not in this report\n", f.c_str(), cs.mu);
      continue;
    }
    objects.push_back(std::move(cs));
  }
  if (objects.empty() && objects3d.empty()) throw InputError(a.corpus, 0, "no .contacts files for the report");
}

int run_report(const ReportArgs& a, const Common& common) {
  ReportOptions ro;
  ro.out_dir = a.out;
  ro.timing = !common.no_timing;
  ro.progress = !common.quiet;
  ro.oracle_sample = a.sample;
  ro.peer_sample = a.peer_sample;
  ro.fuzz_count = a.fuzz_count;
  ro.fuzz_count_3d = a.fuzz_count_3d;
  ro.table1_n = a.full && !a.table1_opt->count() ? 100 : a.table1_n;
  ro.spatial_sample = a.spatial_sample;
  ro.sweep_sample = a.sweep_sample;
  ro.ponce_sample = a.ponce_sample;
  ro.ponce_m_max = a.ponce_m_max;
  ro.pictures = !a.no_pictures;
  ro.external = register_external_args(a.external);
  if (ro.table1_n < 4) throw UsageError("--table1-n needs at least 4 contacts");
  ro.shard = parse_shard(a.shard);
  ro.sharded = !a.shard.empty();
  ro.partial = a.partial;
  ro.merge = a.merge;
  if (a.shard.empty() != a.partial.empty()) throw UsageError("--shard K/N and --partial FILE go together");
  if (!a.shard.empty() && !a.merge.empty()) throw UsageError("--merge takes every shard's partial result, not --shard");
  if (!a.shard.empty() && a.out_opt->count())
    throw UsageError("a shard writes its partial result (--partial), not the report (--out): merge the shards with --merge");
  std::vector<ContactSet> objects, objects3d;
  std::vector<ExactVariant> exact2d, exact3d;
  exact_variants(a, exact2d, exact3d);
  corpus_objects(a, objects, objects3d);
  if (!a.corpus.empty()) ro.corpus_label = a.corpus;
  if (ro.sharded) {
    run_report(objects, objects3d, ro, exact2d, exact3d);
    std::fprintf(stderr, "fcv: wrote %s (shard %u/%u of the report)\n", ro.partial.c_str(), ro.shard.k, ro.shard.count);
    return 0;
  }
  std::filesystem::create_directories(ro.out_dir);
  run_report(objects, objects3d, ro, exact2d, exact3d);
  std::fprintf(stderr, "fcv: wrote %s/report.md and %s/report.json%s\n", ro.out_dir.c_str(), ro.out_dir.c_str(),
               ro.pictures ? " (pictures and report.html beside them)" : "");
  return 0;
}

}  // namespace

void add_report(CLI::App& app, Commands& c) {
  static ReportArgs args;
  ReportArgs* a = &args;
  CLI::App* s = app.add_subcommand("report", "the default campaign: the papers' tables, references, fuzzing");
  s->add_option("--corpus", a->corpus, "objects from this directory instead of the embedded corpus");
  a->out_opt = s->add_option("--out", a->out, "write report.md and report.json here")->capture_default_str();
  s->add_option("--exact-corpus", a->exact_corpus, "exact-geometry variants with unit/ twins from this directory");
  s->add_option("--sample", a->sample, "quadruples per object for the per-quadruple exact paths (--check-oracles)")
      ->capture_default_str();
  s->add_option("--peer-sample", a->peer_sample, "quadruples per object for the hull peers (0: no peer table)")
      ->capture_default_str();
  s->add_option("--fuzz-count", a->fuzz_count, "contact sets per planar degeneracy class (0: none)")->capture_default_str();
  s->add_option("--fuzz-count-3d", a->fuzz_count_3d, "contact sets per spatial class (0: none)")->capture_default_str();
  s->add_flag("--full", a->full, "seed 000's Table 1 at the paper's n = 100");
  a->table1_opt = s->add_option("--table1-n", a->table1_n, "contacts per object for seed 000's Table 1")
                      ->capture_default_str();
  s->add_option("--spatial-sample", a->spatial_sample, "3D grasps per object for the linearized table (0: none)")
      ->capture_default_str();
  s->add_option("--sweep-sample", a->sweep_sample, "the precision sweep: quadruples per planar object (0: none)")
      ->capture_default_str();
  s->add_option("--ponce-sample", a->ponce_sample, "seed 004: grasps per object for Lemma 1, the concurrent tests "
                "and Def. 6 (0: none)")->capture_default_str();
  s->add_option("--ponce-m-max", a->ponce_m_max, "seed 004: Fig. 10 / Table 1 on the tetrahedron for m = 3 … this, and "
                "on polyhedron-18 for m = 3 … min(6, this) (0: none)")->capture_default_str();
  s->add_flag("--no-pictures", a->no_pictures, "no plots.json, pictures or report.html");
  s->add_option("--shard", a->shard, "K/N: run the all-quadruple compares on shard K of N only, into --partial "
                "(docs/sharding.md §Report shards)");
  s->add_option("--partial", a->partial, "with --shard: the shard's partial result");
  s->add_option("--merge", a->merge, "the report from these partial results, one per shard (any order)")
      ->expected(1, -1);
  add_external(s, a->external);
  Common& common = c.common_for("report");
  add_common(s, common, true);
  c.runners["report"] = [a, &common] { return run_report(*a, common); };
}

}  // namespace fcv::cli
