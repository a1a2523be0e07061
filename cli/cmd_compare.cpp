// cli/cmd_compare.cpp — `fcv compare FILE --methods a,b,c` (docs/cli.md §compare): every method beside the oracle on
// every quadruple of FILE (or a sample), the table on stdout, the JSON contract with --json.
#include <cstdio>

#include "cli/commands.hpp"
#include "harness/compare.hpp"
#include "harness/compare_partial.hpp"
#include "harness/compare_render.hpp"
#include "harness/verdicts_file.hpp"
#include "model/contacts_io.hpp"
#include "peers/python_peer.hpp"

namespace fcv::cli {

namespace {

struct CompareArgs {
  std::string file, methods, oracle, json, certificates, claim_certificates, geometry, verdicts, shard, partial;
  ExternalArgs external;
  std::uint64_t sample = 0, seed = 1;
  bool check = false;
};

// The checks' bugs on stderr; the exit status (1 when a check found one).
int report_checks(const CompareResult& r, const CompareOptions& co, const CompareArgs& a, const ContactSet& cs) {
  int status = 0;
  if (a.check && !co.certificates.empty()) {
    // the independent checker (Python, exact rationals, no shared code) on every certificate just written
    std::fflush(stdout);
    const int rc = run_peer_script("check_certificates.py", {co.certificates, "--contacts", cs.file, "--quiet",
                                                             "--max-undecided", std::to_string(r.oracle_undecided)});
    if (rc != 0) {
      std::fprintf(stderr, "fcv: BUG: scripts/check_certificates.py rejects the certificates in %s (exit %d)\n",
                   co.certificates.c_str(), rc);
      status = 1;
    }
  }
  for (const auto& mr : r.methods) {
    if (mr.claim_certificates.empty()) continue;
    std::fprintf(stderr, "fcv: %s: %llu claims of FC with certificates in %s (%llu refuted by the oracle, in %s)\n",
                 mr.method->name().c_str(), static_cast<unsigned long long>(mr.fc), mr.claim_certificates.c_str(),
                 static_cast<unsigned long long>(mr.false_positive), mr.refuted_certificates.c_str());
    if (!a.check) continue;
    std::fflush(stdout);
    // the claims must pass the independent checker; the refuted ones must all fail it (else the oracle is wrong)
    const int rc = run_peer_script("check_certificates.py", {mr.claim_certificates, "--contacts", cs.file, "--quiet"});
    const int rr = run_peer_script("check_certificates.py",
                                   {mr.refuted_certificates, "--contacts", cs.file, "--quiet", "--expect-invalid"});
    if (rc != 0 || rr != 0) {
      std::fprintf(stderr, "fcv: BUG: scripts/check_certificates.py %s (exit %d)\n",
                   rc != 0 ? ("rejects the claim certificates in " + mr.claim_certificates).c_str()
                           : ("accepts a refuted claim's certificate in " + mr.refuted_certificates).c_str(),
                   rc != 0 ? rc : rr);
      status = 1;
    }
  }
  for (const auto& b : r.spatial_check.bugs) std::fprintf(stderr, "fcv: BUG: %s", b.c_str());
  if (r.spatial_check.violations) status = 1;
  if (r.checked && !r.check.ok()) {
    for (const auto& b : r.check.bugs) std::fprintf(stderr, "fcv: BUG: %s", b.c_str());
    std::fprintf(stderr, "fcv: BUG: exact paths disagree on %llu of %llu queries\n",
                 static_cast<unsigned long long>(r.check.disagreements),
                 static_cast<unsigned long long>(r.check.queries));
    return 1;
  }
  return status;
}

int run_compare(const CompareArgs& a, const Common& common) {
  const ContactSet cs = read_contacts_file(a.file);
  auto methods = split_commas(a.methods);
  for (const auto& n : register_external_args(a.external)) methods.push_back(n);
  if (methods.empty()) throw UsageError("--methods or --method: at least one method");
  ContactSet geometry;
  if (!a.geometry.empty()) geometry = read_contacts_file(a.geometry);
  if (cs.dim != 3 && !a.certificates.empty())
    throw UsageError("--certificates is for dim-3 contacts (the certificates of the oracle 'complete')");
  if (cs.dim != 3 && !a.claim_certificates.empty())
    throw UsageError("--claim-certificates is for dim-3 contacts (seed 004's exact sufficient tests)");
  const Shard shard = parse_shard(a.shard);
  if (!shard.all()) {
    if (a.sample) throw UsageError("--shard splits every quadruple; it does not take --sample");
    if (!a.verdicts.empty()) throw UsageError("--shard does not take --verdicts (per-grasp outputs of one shard)");
    if (a.check && cs.dim == 3)
      throw UsageError("--shard does not take --check-oracles on spatial contacts (its sample of complete's FC "
                       "grasps is the whole set's; run it unsharded)");
    if (!a.certificates.empty() || !a.claim_certificates.empty())
      throw UsageError("--shard does not take --certificates or --claim-certificates");
  }
  if (!a.partial.empty() && a.sample) throw UsageError("--partial is for all-quadruple runs (no --sample)");
  CompareOptions co;
  co.shard = shard;
  co.sample = a.sample;
  co.seed = a.seed;
  co.oracle = a.oracle;  // "": the domain's judge
  co.progress = !common.quiet;
  co.certificates = a.certificates;
  co.claim_certificates = a.claim_certificates;
  co.check_oracles = a.check;
  co.geometry = a.geometry.empty() ? nullptr : &geometry;
  co.keep_verdicts = !a.verdicts.empty();
  co.keep_oracle = co.keep_verdicts;
  const CompareResult r = compare(cs, methods, co);
  if (!a.verdicts.empty()) write_verdicts_file(a.verdicts, cs, r);
  if (!a.partial.empty()) write_text(a.partial, partial_json(r, cs, co.max_examples));
  std::fputs(compare_table(r).c_str(), stdout);
  if (!a.json.empty()) {
    Json j;
    compare_json(j, r, !common.no_timing);
    write_text(a.json, j.str() + "\n");
  }
  return report_checks(r, co, a, cs);
}

}  // namespace

void add_compare(CLI::App& app, Commands& c) {
  static CompareArgs args;  // one parse per process
  CompareArgs* a = &args;
  CLI::App* s = app.add_subcommand("compare", "every method beside the oracle on every quadruple of FILE (or a sample)");
  s->add_option("FILE", a->file, "a contacts file (docs/formats.md)")->required();
  s->add_option("--methods", a->methods, "methods to compare, comma-separated (fcv methods lists them)");
  add_external(s, a->external);
  s->add_option("--verdicts", a->verdicts, "write every query's verdict of the oracle and each method (docs/formats.md §Verdicts)");
  s->add_option("--oracle", a->oracle, "the judge (default: exact in 2D, complete in 3D)");
  s->add_option("--json", a->json, "write the compare JSON (docs/cli.md) to this file");
  s->add_option("--sample", a->sample, "K distinct quadruples drawn with a fixed seed instead of all C(n,4)");
  s->add_option("--seed", a->seed, "the sample's seed");
  s->add_option("--certificates", a->certificates, "3D: write the oracle's certificates (JSON) to this file");
  s->add_option("--claim-certificates", a->claim_certificates,
                "3D: write the certificate of every FC claim of each method that certifies its claims to DIR/NAME.json");
  s->add_flag("--check-oracles", a->check, "cross-check every exact path on the queries (a disagreement: exit 1)");
  s->add_option("--geometry", a->geometry, "the object's exact geometry: the third reference (docs/exact-geometry.md)");
  s->add_option("--shard", a->shard, "K/N: only shard K of N of the quadruples (docs/sharding.md); fcv merge joins the N --partial files");
  s->add_option("--partial", a->partial, "write this run's mergeable partial result (docs/formats.md §Partial results)");
  Common& common = c.common_for("compare");
  add_common(s, common, true);
  c.runners["compare"] = [a, &common] { return run_compare(*a, common); };
}

namespace {

struct MergeArgs {
  std::vector<std::string> partials;
  std::string json;
};

}  // namespace

void add_merge(CLI::App& app, Commands& c) {
  static MergeArgs args;
  MergeArgs* a = &args;
  CLI::App* s = app.add_subcommand("merge", "join the partial results of the N shards of one compare into its table and JSON");
  s->add_option("PARTIAL", a->partials, "the shards' --partial files, in any order")->required();
  s->add_option("--json", a->json, "write the compare JSON (docs/cli.md) to this file");
  Common& common = c.common_for("merge");
  add_common(s, common, true);
  c.runners["merge"] = [a, &common] {
    const CompareResult r = merge_partials(a->partials);
    std::fputs(compare_table(r).c_str(), stdout);
    if (!a->json.empty()) {
      Json j;
      compare_json(j, r, !common.no_timing);
      write_text(a->json, j.str() + "\n");
    }
    if (r.checked && !r.check.ok()) {  // the shards' kernel checkers, merged
      for (const auto& b : r.check.bugs) std::fprintf(stderr, "fcv: BUG: %s", b.c_str());
      std::fprintf(stderr, "fcv: BUG: exact paths disagree on %llu of %llu queries\n",
                   static_cast<unsigned long long>(r.check.disagreements),
                   static_cast<unsigned long long>(r.check.queries));
      return 1;
    }
    return 0;
  };
}

}  // namespace fcv::cli
