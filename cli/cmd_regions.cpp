// cli/cmd_regions.cpp — `fcv regions MESH --faces a,b,c,d [--pattern ++++|all|LIST] [--mu X] [--m M]
// [--circumscribed] [--turned] [--methods …] [--sample K] [--seed S] [--json OUT]` (docs/cli.md §regions): seed 004's
// projections and independent contact regions (harness/regions.cpp) for four faces of an OFF mesh. MESH is a file or
// the name of a 3D corpus mesh (corpus/3d/meshes/NAME.off, embedded in the binary).
#include <cstdio>

#include "cli/commands.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/regions.hpp"
#include "model/contacts_io.hpp"

namespace fcv::cli {

namespace {

struct RegionsArgs {
  std::string mesh, faces, pattern = "++++", methods, json;
  double mu = 0.17632698070846498;
  int m = 4;
  bool circumscribed = false, turned = false;
  std::size_t sample = 1000;
  std::uint64_t seed = 1;
};

OffMesh load_mesh(const std::string& name) {
  for (const auto& f : embedded_corpus())
    if (f.name == "corpus/3d/meshes/" + name + ".off") return parse_off(std::string_view(f.data, f.size), f.name);
  return read_off_file(name);
}

int run_regions_cmd(const RegionsArgs& a, const Common& c) {
  RegionsOptions o;
  const auto fs = split_commas(a.faces);
  if (fs.size() != 4) throw UsageError("--faces takes four face indices a,b,c,d");
  for (int i = 0; i < 4; ++i) {
    try {
      o.faces[static_cast<std::size_t>(i)] = std::stoi(fs[static_cast<std::size_t>(i)]);
    } catch (const std::exception&) {
      throw UsageError("--faces: '" + fs[static_cast<std::size_t>(i)] + "' is not a face index");
    }
  }
  try {
    o.patterns = parse_patterns(a.pattern);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (!(a.mu >= 0) || !(a.mu < 1e6)) throw UsageError("--mu must be >= 0 (and below 1e6)");
  if (a.m < 3 || a.m > 16) throw UsageError("--m must be in 3..16");
  o.mu = a.mu;
  o.spec = {a.m, a.circumscribed, a.turned};
  if (!a.methods.empty()) o.methods = split_commas(a.methods);
  o.sample = a.sample;
  o.seed = a.seed;
  o.progress = !c.quiet;
  const OffMesh mesh = load_mesh(a.mesh);
  RegionsResult r;
  try {
    r = run_regions(mesh, o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::fputs(regions_text(r).c_str(), stdout);
  if (!a.json.empty()) {
    Json j;
    regions_json(j, r, !c.no_timing);
    write_text(a.json, j.str() + "\n");
  }
  return 0;
}

}  // namespace

void add_regions(CLI::App& app, Commands& c) {
  static RegionsArgs args;
  RegionsArgs* a = &args;
  CLI::App* s = app.add_subcommand("regions", "seed 004: project the concurrent-grasp polytope of four faces, and "
                                              "its independent contact regions (docs/ponce.md)");
  s->add_option("MESH", a->mesh, "an OFF mesh, or a 3D corpus mesh name (cube, tetrahedron, polyhedron-18, l-prism)")->required();
  s->add_option("--faces", a->faces, "four face indices of the mesh, a,b,c,d (0-based, as in the OFF file)")->required();
  s->add_option("--pattern", a->pattern, "internal/external pattern: ++++ (default), all (the 16), or a comma list");
  s->add_option("--mu", a->mu, "friction coefficient (default tan 10 degrees, the 3D corpus')");
  s->add_option("--m", a->m, "sides of the friction pyramids (default 4)");
  s->add_flag("--circumscribed", a->circumscribed, "circumscribed pyramids (default inscribed)");
  s->add_flag("--turned", a->turned, "pyramids turned by half a side (default: sides aligned with the face axes)");
  s->add_option("--methods", a->methods, "region algorithms, comma-separated (default: all; fcv methods lists them)");
  s->add_option("--sample", a->sample, "points of the region sample (default 1000)");
  s->add_option("--seed", a->seed, "seed of the region sample (default 1)");
  s->add_option("--json", a->json, "write the regions JSON (docs/cli.md §regions) to this file");
  Common& co = c.common_for("regions");
  add_common(s, co, true);
  c.runners["regions"] = [a, &co] { return run_regions_cmd(*a, co); };
}

}  // namespace fcv::cli
