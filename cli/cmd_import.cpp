// cli/cmd_import.cpp — `fcv import FILE --out OUT [--count N --seed S] [--mu X] [--object NAME]` (docs/formats.md
// §Import): contacts from CSV or NPY tables and from OFF or OBJ meshes (the 3D corpus' area-weighted sampler),
// written as a contacts file whose every number round-trips. The work is scripts/import_contacts.py (the sampler is
// the corpus generator's, in Python with exact rationals); this command passes the options through and returns
// its exit status (2 with one `fcv: FILE:LINE:` line for bad input).
#include <cstdio>

#include "cli/commands.hpp"
#include "peers/python_peer.hpp"

namespace fcv::cli {

namespace {

struct ImportArgs {
  std::string file, out, mu, object;
  std::uint64_t count = 0, seed = 1;
  CLI::Option *count_opt = nullptr, *seed_opt = nullptr, *mu_opt = nullptr, *object_opt = nullptr;
};

int run_import(const ImportArgs& a) {
  std::vector<std::string> args = {a.file, "--out", a.out};
  if (a.count_opt->count()) args.insert(args.end(), {"--count", std::to_string(a.count)});
  if (a.seed_opt->count()) args.insert(args.end(), {"--seed", std::to_string(a.seed)});
  if (a.mu_opt->count()) args.insert(args.end(), {"--mu", a.mu});
  if (a.object_opt->count()) args.insert(args.end(), {"--object", a.object});
  std::fflush(stdout);
  const int rc = run_peer_script("import_contacts.py", args);
  if (rc < 0) throw std::runtime_error("scripts/import_contacts.py could not be run (" + peer_python() + ")");
  return rc;
}

}  // namespace

void add_import(CLI::App& app, Commands& c) {
  static ImportArgs args;
  ImportArgs* a = &args;
  CLI::App* s = app.add_subcommand("import", "a contacts file from CSV/NPY (points + normals) or an OFF/OBJ mesh");
  s->add_option("FILE", a->file, "a .csv, .npy, .off or .obj file")->required();
  s->add_option("--out", a->out, "the contacts file to write")->required();
  a->count_opt = s->add_option("--count", a->count, "contacts to sample (meshes: required; tables: a subsample)");
  a->seed_opt = s->add_option("--seed", a->seed, "the sampler's seed (default 1)");
  a->mu_opt = s->add_option("--mu", a->mu, "friction coefficient (dim 3: required)");
  a->object_opt = s->add_option("--object", a->object, "the object name (default: the file's stem)");
  c.runners["import"] = [a] { return run_import(*a); };
}

}  // namespace fcv::cli
