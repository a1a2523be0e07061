// report/extras.cpp — the parts of `fcv report` beyond the thesis' tables: the external methods the user named
// (`fcv report --method …`, docs/external-methods.md) on every corpus object, the precision sweep (the planar
// `naive` test and seed 000's filter as the mantissa grows: double, long double, MPFR 64 … 256; docs/cli.md
// §Pictures), and the plots JSON the pictures are drawn from (scripts/fcv_plots.py).
#include <cstdio>

#include "harness/compare_render.hpp"
#include "harness/registry.hpp"
#include "report/report_result.hpp"

namespace fcv::report {

namespace {

// The sweep's methods in precision order, with their labels and mantissa bits.
struct Rung {
  const char* method;
  const char* label;
  std::uint64_t bits;
};
const Rung kNaive[] = {{"naive", "double", 53},        {"naive-ld", "long double", 64}, {"naive-p64", "mpfr-64", 64},
                       {"naive-p96", "mpfr-96", 96},     {"naive-p128", "mpfr-128", 128},
                       {"naive-p192", "mpfr-192", 192},  {"naive-p256", "mpfr-256", 256}};
const Rung kFilter[] = {{"nsc-filter", "double", 53},       {"nsc-filter-p64", "mpfr-64", 64},
                        {"nsc-filter-p113", "mpfr-113", 113}, {"nsc-filter-p128", "mpfr-128", 128},
                        {"nsc-filter-p192", "mpfr-192", 192}, {"nsc-filter-p256", "mpfr-256", 256}};

template <std::size_t N>
SweepLine sweep(const char* name, const char* what, const Rung (&rungs)[N], const std::vector<ContactSet>& objects,
                std::uint64_t sample, bool progress) {
  SweepLine line{name, what, {}};
  std::vector<std::string> names;
  for (const Rung& g : rungs) {
    names.push_back(g.method);
    line.points.push_back({g.label, g.bits, 0, 0, 0, 0});
  }
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    CompareOptions co;
    co.progress = false;
    co.sample = sample;
    co.seed = 0x5eedULL + oi;
    co.filters_exactly_everywhere = false;  // the filter's faults are re-evaluated exactly (attribution) only
    if (progress) std::fprintf(stderr, "fcv report: precision sweep of %s on %s\n", name, objects[oi].object.c_str());
    const CompareResult r = compare(objects[oi], names, co);
    for (std::size_t k = 0; k < N; ++k) {
      const MethodResult& m = r.methods[k];
      SweepPoint& p = line.points[k];
      p.queries += r.queries - r.oracle_undecided;
      p.faults += m.faults();
      const Attribution& fp = m.fp_attr;
      const Attribution& fn = m.fn_attr;
      const bool filter = m.method->filter();
      p.algorithmic += fn.algorithmic + (filter ? 0 : fp.algorithmic);
      p.rounding += fn.rounding + fn.input + (filter ? 0 : fp.rounding + fp.input);
    }
  }
  return line;
}

}  // namespace

void external_runs(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d,
                   ReportResult& r) {
  std::vector<std::string> planar, spatial;
  for (const auto& name : r.opt.external) {
    const Method* m = find_method(name);
    (m->spatial() ? spatial : planar).push_back(name);
  }
  auto runs = [&](const std::vector<ContactSet>& objs, const std::vector<std::string>& names, std::uint64_t sample) {
    if (names.empty()) return;
    for (std::size_t oi = 0; oi < objs.size(); ++oi) {
      CompareOptions co;
      co.progress = r.opt.progress;
      co.sample = sample;
      co.seed = 0xe7ULL + oi;
      co.per_contact = r.opt.pictures;
      if (r.opt.progress) std::fprintf(stderr, "fcv report: external methods on %s\n", objs[oi].object.c_str());
      r.external.push_back(compare(objs[oi], names, co));
    }
  };
  runs(objects, planar, r.opt.peer_sample ? r.opt.peer_sample : 20000);
  runs(objects3d, spatial, r.opt.spatial_sample ? r.opt.spatial_sample : 1000);
}

void sweep_runs(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d, ReportResult& r) {
  if (!r.opt.sweep_sample) return;
  if (!objects.empty())
    r.sweep.push_back(sweep("naive", "the planar direct test on every corpus object (a fixed-seed sample each)", kNaive,
                            objects, r.opt.sweep_sample, r.opt.progress));
  if (!objects3d.empty())
    r.sweep.push_back(sweep("nsc-filter", "seed 000's filter on every solid (soundness violations)", kFilter,
                            objects3d, std::max<std::uint64_t>(1, r.opt.sweep_sample / 10), r.opt.progress));
}

std::string extras_markdown(const ReportResult& r) {
  std::string s;
  char b[512];
  if (!r.external.empty()) {
    s += "\n## External methods\n\nThe methods named with `--method` (docs/external-methods.md), on a fixed-seed sample "
         "of every corpus object, judged by the exact oracle with their declared contract; boundary grasps apart.\n\n"
         "| object | method | contract | boundary | grasps | FP | FN | fault ratio | boundary faults | failed |\n"
         "|---|---|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& c : r.external)
      for (const auto& m : c.methods) {
        std::snprintf(b, sizeof b, "| %s | `%s` | %s | %s | %llu | %llu | %llu | %.6g | %llu | %llu |\n",
                      c.object.c_str(), m.method->name().c_str(), contract_name(m.method->info.contract),
                      boundary_name(m.method->info.boundary), (unsigned long long)(c.queries - c.oracle_undecided),
                      (unsigned long long)m.false_positive, (unsigned long long)m.false_negative,
                      c.queries ? double(m.faults()) / double(c.queries) : 0.0, (unsigned long long)m.boundary_faults,
                      (unsigned long long)m.failed);
        s += b;
      }
  }
  if (!r.sweep.empty()) {
    s += "\n## Precision sweep\n\nThe same algorithm at a growing mantissa (picture: precision-sweep.png). A fault "
         "that persists in the algorithm's exact evaluation is algorithmic; the others are rounding (docs/faults.md "
         "§Attribution). Rounding faults vanish as the precision grows; algorithmic ones stay.\n\n"
         "| method | precision | bits | grasps | faults | rounding | algorithmic |\n|---|---|---:|---:|---:|---:|---:|\n";
    for (const auto& l : r.sweep)
      for (const auto& p : l.points) {
        std::snprintf(b, sizeof b, "| `%s` | %s | %llu | %llu | %llu | %llu | %llu |\n", l.method.c_str(),
                      p.precision.c_str(), (unsigned long long)p.bits, (unsigned long long)p.queries,
                      (unsigned long long)p.faults, (unsigned long long)p.rounding, (unsigned long long)p.algorithmic);
        s += b;
      }
  }
  return s;
}

void extras_json(Json& j, const ReportResult& r) {
  if (!r.external.empty()) {
    j.key("external");
    j.begin_array();
    for (const auto& c : r.external) compare_json(j, c, r.opt.timing);
    j.end_array();
  }
  if (r.sweep.empty()) return;
  j.key("sweep");
  sweep_json(j, r.sweep);
}

}  // namespace fcv::report
