// report/ponce.cpp — the seed-004 section of `fcv report` (docs/ponce.md): Lemma 1's readings on a fixed-seed
// sample of every planar object; the concurrent-grasp tests and Proposition 1 against `complete` on every solid by
// their contract (soundness violations, coverage, attribution); Definition 6's tiers against their oracles; and
// `fcv regions` on the tetrahedron for m = 3 … --ponce-m-max (default 4): Fig. 10(b)/(c) (combinations, output and final sizes,
// vertices and edges, times) and Table 1 (m ≤ 6: planes, silhouette size, final convex size, time) with the paper's
// numbers beside ours, and the region faults.
#include <algorithm>
#include <cstdio>

#include "harness/compare_render.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/registry.hpp"
#include "model/off_mesh.hpp"
#include "report/report_result.hpp"

namespace fcv::report {

namespace {

// The paper's Fig. 10(b) (Gaussian elimination) and (c) (contour tracking), m = 3 … 8, and Table 1, m = 3 … 6.
struct PaperRow {
  int m, planes, combos_ge, output_ge, final_ge, combos_ct, vertices_ct, edges_ct, output_ct, final_ct;
  double total_ge, total_ct;
};
const PaperRow kPaper[] = {
    {3, 24, 495, 84, 84, 432, 196, 1078, 84, 84, 10, 5},          {4, 28, 1820, 173, 149, 1227, 368, 2112, 171, 149, 29, 8},
    {5, 32, 4845, 291, 214, 2355, 650, 3850, 291, 214, 67, 14},    {6, 36, 10626, 468, 310, 4088, 1044, 6336, 464, 310, 291, 28},
    {7, 40, 20475, 829, 492, 7651, 2058, 12691, 826, 492, 1535, 83}, {8, 44, 35960, 1356, 748, 13106, 3648, 22784, 1352, 748, 5229, 152},
};
struct PaperTable1 {
  int m, planes, silhouette, final_convex;
  double seconds;
};
const PaperTable1 kTable1[] = {{3, 24, 84, 2224, 35}, {4, 28, 149, 2224, 30}, {5, 32, 214, 12192, 1265}, {6, 36, 311, 11632, 1050}};

const std::vector<std::string> kConcurrent = {"ponce-concurrent-closed", "ponce-concurrent-closed-glpk",
                                              "ponce-concurrent-closed-exact", "ponce-concurrent-open",
                                              "ponce-concurrent-open-glpk", "ponce-concurrent-open-exact",
                                              "ponce-prop1-inscribed-4", "ponce-prop1-inscribed-4-exact"};

CompareOptions sample_options(const ReportResult& r) {
  CompareOptions o;
  o.progress = false;
  o.sample = r.opt.ponce_sample;
  o.seed = 2026;
  return o;
}

}  // namespace

void ponce_runs(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d, ReportResult& r) {
  if (!r.opt.ponce_sample && !r.opt.ponce_m_max) return;
  if (r.opt.ponce_sample) {
    for (const auto& cs : objects) {
      if (r.opt.progress) std::fprintf(stderr, "fcv report: seed 004 Lemma 1 on %s\n", cs.object.c_str());
      r.ponce.lemma1.push_back(compare(cs, {"ponce-lemma1-cofactors", "ponce-lemma1-combination", "ponce-lemma1-trihedron",
                                            "ponce-lemma1-cofactors-exact"}, sample_options(r)));
    }
    for (const auto& cs : objects3d) {
      if (r.opt.progress) std::fprintf(stderr, "fcv report: seed 004 concurrent grasps on %s\n", cs.object.c_str());
      r.ponce.concurrent.push_back(compare(cs, kConcurrent, sample_options(r)));
      for (const char* rd : {"inscribed-4", "circumscribed-4", "round"}) {
        CompareOptions o = sample_options(r);
        o.oracle = std::string("ponce-thetaspan-") + rd + "-oracle";
        r.ponce.theta.push_back(compare(cs, {std::string("ponce-thetaspan-") + rd, std::string("ponce-thetaspan-") + rd + "-exact"}, o));
      }
    }
  }
  OffMesh tet;
  for (const auto& f : embedded_corpus())
    if (std::string(f.name) == "corpus/3d/meshes/tetrahedron.off") tet = parse_off(std::string_view(f.data, f.size), f.name);
  // a 3D section: with solids in the report only
  for (unsigned m = 3; m <= r.opt.ponce_m_max && !tet.faces.empty() && !objects3d.empty(); ++m) {
    if (r.opt.progress) std::fprintf(stderr, "fcv report: seed 004 regions, tetrahedron, m = %u\n", m);
    RegionsOptions o;
    o.spec = {static_cast<int>(m), false, false};
    o.sample = 1000;
    o.seed = 2026;
    o.methods = {"ppl-projection", "cdd-vertex-projection", "ponce-projection-gauss", "ponce-projection-gauss-exact",
                 "ponce-projection-gauss-corrected-exact"};
    if (m <= 5) o.methods.push_back("ponce-projection-gauss-corrected");  // 842 s at m = 6 (the dense simplex)
    if (m <= 4) o.methods.push_back("ponce-projection-contour");
    if (m <= 6) o.methods.push_back("ponce-regions");
    if (m <= 3) o.methods.push_back("ponce-regions-exact");
    r.ponce.regions.push_back(run_regions(tet, o));
  }
}

namespace {

const PaperRow* paper_row(int m) {
  for (const auto& x : kPaper)
    if (x.m == m) return &x;
  return nullptr;
}

const ProjectionRow* row_of(const PatternResult& p, const std::string& name) {
  for (const auto& x : p.projections)
    if (x.name == name) return &x;
  return nullptr;
}
const RegionRow* region_of(const PatternResult& p, const std::string& name) {
  for (const auto& x : p.regions)
    if (x.name == name) return &x;
  return nullptr;
}

std::string point_tables(const ReportResult& r) {
  std::string s;
  char b[512];
  if (!r.ponce.lemma1.empty()) {
    s += "\n### Lemma 1, three readings\n\nOn the planar wrenches of a fixed-seed sample of every object, judged by `exact` "
         "(faults with attribution: rounding / algorithmic).\n\n| object | grasps | FC | cofactors | combination | trihedron | "
         "cofactors-exact |\n|---|---:|---:|---|---|---|---:|\n";
    for (const auto& c : r.ponce.lemma1) {
      std::snprintf(b, sizeof b, "| %s | %llu | %llu |", c.object.c_str(), (unsigned long long)c.queries, (unsigned long long)c.oracle_fc);
      s += b;
      for (const auto& m : c.methods) {
        if (m.method->info.tier == Tier::Float)
          std::snprintf(b, sizeof b, " %llu (%llu / %llu) |", (unsigned long long)m.faults(),
                        (unsigned long long)(m.fp_attr.rounding + m.fn_attr.rounding),
                        (unsigned long long)(m.fp_attr.algorithmic + m.fn_attr.algorithmic));
        else
          std::snprintf(b, sizeof b, " %llu |", (unsigned long long)m.faults());
        s += b;
      }
      s += "\n";
    }
  }
  if (!r.ponce.concurrent.empty()) {
    s += "\n### Concurrent grasps and Proposition 1 against `complete`\n\nSufficient conditions: a claim of FC where "
         "`complete` certifies not FC is a soundness violation (attribution: rounding / algorithmic, the same "
         "algorithm evaluated exactly); coverage = FC grasps accepted / FC grasps.\n\n"
         "| solid | method | grasps | FC (complete) | claims | soundness violations | rounding / algorithmic | coverage |\n"
         "|---|---|---:|---:|---:|---:|---|---:|\n";
    for (const auto& c : r.ponce.concurrent)
      for (const auto& m : c.methods) {
        const std::uint64_t acc = m.fc - m.false_positive - m.fc_on_undecided;
        std::string attr = "-";
        if (m.attributed) attr = std::to_string(m.fp_attr.rounding) + " / " + std::to_string(m.fp_attr.algorithmic);
        std::snprintf(b, sizeof b, "| %s | `%s` | %llu | %llu | %llu | %llu | %s | %.4f |\n", c.object.c_str(),
                      m.method->name().c_str(), (unsigned long long)c.queries, (unsigned long long)c.oracle_fc,
                      (unsigned long long)m.fc, (unsigned long long)m.false_positive, attr.c_str(),
                      c.oracle_fc ? double(acc) / double(c.oracle_fc) : 0.0);
        s += b;
      }
  }
  if (!r.ponce.theta.empty()) {
    s += "\n### Definition 6: θ-positive span\n\nEach reading against its oracle (a certified failing choice, or a sign "
         "table / enclosure; undecided grasps not judged).\n\n| solid | oracle | grasps | spans | undecided | float "
         "disagreements | exact disagreements |\n|---|---|---:|---:|---:|---:|---:|\n";
    for (const auto& c : r.ponce.theta) {
      std::snprintf(b, sizeof b, "| %s | `%s` | %llu | %llu | %llu | %llu | %llu |\n", c.object.c_str(),
                    c.oracle->name().c_str(), (unsigned long long)c.queries, (unsigned long long)c.oracle_fc,
                    (unsigned long long)c.oracle_undecided, (unsigned long long)c.methods[0].faults(),
                    (unsigned long long)c.methods[1].faults());
      s += b;
    }
  }
  return s;
}

std::string fig10(const ReportResult& r) {
  std::string s;
  char b[640];
  s += "\n### Fig. 10(b)/(c): projecting the tetrahedron's grasp polytope\n\nFaces 0–3 of corpus/3d/meshes/"
       "tetrahedron.off, μ = tan 10°, inscribed m-sided pyramids aligned with the face axes, pattern ++++ "
       "(`fcv regions tetrahedron --faces 0,1,2,3 --m M`). Sizes count facets of the projection, vertical face rows "
       "included; \"exact\" is PPL's canonical facet set. Paper's numbers in brackets (its μ is not given). "
       "Missing / spurious facets against the exact set; unsafe / conservative points of a 1000-point sample near the "
       "exact region. \"fcv exact\" is `ponce-projection-gauss-corrected-exact` (= when its facet set equals both "
       "oracles'); \"Gauss exact: missing\" is the faithful elimination evaluated over Q (algorithmic).\n\n"
       "| m | planes | exact (PPL, cdd) | fcv exact | Gauss: combos | output | final | missing / spurious | unsafe / "
       "cons. | Gauss exact: missing | Gauss-corrected: final | missing / spurious | unsafe / cons. | contour: combos | "
       "vertices | edges | output | final | missing / spurious |\n"
       "|---:|---:|---:|---|---|---|---|---|---|---:|---:|---|---|---|---|---|---|---|---|\n";
  for (const auto& rr : r.ponce.regions) {
    const PatternResult& p = rr.patterns.at(0);
    const int m = rr.spec.m;
    const PaperRow* pr = paper_row(m);
    const ProjectionRow* g = row_of(p, "ponce-projection-gauss");
    const ProjectionRow* gc = row_of(p, "ponce-projection-gauss-corrected");
    const ProjectionRow* ct = row_of(p, "ponce-projection-contour");
    const ProjectionRow* ge = row_of(p, "ponce-projection-gauss-exact");
    const ProjectionRow* fx = row_of(p, "ponce-projection-gauss-corrected-exact");
    std::snprintf(b, sizeof b, "| %d | %llu [%d] | %llu%s | %llu %s | %llu [%d] | %llu [%d] | %llu [%d] | %llu / %llu | %llu / %llu | %llu |",
                  m, (unsigned long long)p.rows, pr ? pr->planes : 0, (unsigned long long)p.reference_facets,
                  p.oracles_agree ? "" : " (oracles DISAGREE)", (unsigned long long)fx->final_size,
                  fx->equals_reference && p.oracles_agree ? "=" : "DIFFERS", (unsigned long long)g->combinations,
                  pr ? pr->combos_ge : 0, (unsigned long long)g->output, pr ? pr->output_ge : 0,
                  (unsigned long long)g->final_size, pr ? pr->final_ge : 0, (unsigned long long)g->missing,
                  (unsigned long long)g->spurious, (unsigned long long)g->unsafe, (unsigned long long)g->conservative,
                  (unsigned long long)ge->missing);
    s += b;
    if (gc)
      std::snprintf(b, sizeof b, " %llu | %llu / %llu | %llu / %llu |", (unsigned long long)gc->final_size,
                    (unsigned long long)gc->missing, (unsigned long long)gc->spurious, (unsigned long long)gc->unsafe,
                    (unsigned long long)gc->conservative);
    else
      std::snprintf(b, sizeof b, " not run (m > 5: 842 s at m = 6) | | |");
    s += b;
    if (ct)
      std::snprintf(b, sizeof b, " %llu [%d] | %llu [%d] | %llu [%d] | %llu [%d] | %llu [%d] | %llu / %llu |\n",
                    (unsigned long long)ct->combinations, pr ? pr->combos_ct : 0, (unsigned long long)ct->vertices,
                    pr ? pr->vertices_ct : 0, (unsigned long long)ct->edges, pr ? pr->edges_ct : 0,
                    (unsigned long long)ct->output, pr ? pr->output_ct : 0, (unsigned long long)ct->final_size,
                    pr ? pr->final_ct : 0, (unsigned long long)ct->missing, (unsigned long long)ct->spurious);
    else
      std::snprintf(b, sizeof b, " not run (m > 4: C(p, 10) subsets at degenerate vertices) | | | | | |\n");
    s += b;
  }
  if (r.opt.timing) {
    s += "\nTimes (seconds, this machine; the paper's SPARCstation 10 in brackets): contour / Gauss is the ratio the "
         "paper reports as 2× to 34×.\n\n| m | Gauss total | Gauss-corrected total | contour total | fcv exact | PPL | cdd (double description) |\n|---:|---|---:|---|---:|---:|---:|\n";
    for (const auto& rr : r.ponce.regions) {
      const PatternResult& p = rr.patterns.at(0);
      const PaperRow* pr = paper_row(rr.spec.m);
      const ProjectionRow* ct = row_of(p, "ponce-projection-contour");
      const ProjectionRow* gc = row_of(p, "ponce-projection-gauss-corrected");
      std::snprintf(b, sizeof b, "| %d | %.3f [%g] | %s | %s | %.3f | %.3f | %.3f |\n", rr.spec.m,
                    row_of(p, "ponce-projection-gauss")->total_seconds, pr ? pr->total_ge : 0.0,
                    gc ? std::to_string(gc->total_seconds).c_str() : "-",
                    ct ? (std::to_string(ct->total_seconds) + " [" + std::to_string(int(pr ? pr->total_ct : 0)) + "]").c_str() : "-",
                    row_of(p, "ponce-projection-gauss-corrected-exact")->total_seconds,
                    row_of(p, "ppl-projection")->total_seconds, row_of(p, "cdd-vertex-projection")->total_seconds);
      s += b;
    }
  }
  return s;
}

std::string table1(const ReportResult& r) {
  std::string s;
  char b[512];
  s += "\n### Table 1: the grasp-region polytope\n\nThe 18-variable LP of §3.3 (weights ½, ½): (2') written at the "
       "256 box vertices, one row per choice of ends of the parameters a facet involves. `ponce-regions` runs the "
       "paper's Dantzig simplex on the faithful projection (`ponce-projection-gauss`); `ponce-regions-exact` runs "
       "CGAL's exact LP on the exact projection (m = 3 only: minutes beyond). Every box vertex is checked exactly "
       "against the unprojected (2). Paper's numbers in brackets.\n\n| m | planes | silhouette (exact) | float: box "
       "rows | value | box vertices not grasps | exact: box rows | value | box vertices not grasps |\n"
       "|---:|---|---:|---|---:|---:|---:|---:|---:|\n";
  for (const auto& rr : r.ponce.regions) {
    const PatternResult& p = rr.patterns.at(0);
    const RegionRow* f = region_of(p, "ponce-regions");
    if (!f) continue;
    const RegionRow* e = region_of(p, "ponce-regions-exact");
    const PaperTable1* t = nullptr;
    for (const auto& x : kTable1)
      if (x.m == rr.spec.m) t = &x;
    char ev[64] = "-";
    if (e) std::snprintf(ev, sizeof ev, "%.9g", e->value);
    std::snprintf(b, sizeof b, "| %d | %llu [%d] | %llu [%d] | %llu [%d] | %.9g | %llu / 256 | %s | %s | %s |\n", rr.spec.m,
                  (unsigned long long)p.rows, t ? t->planes : 0, (unsigned long long)p.reference_facets,
                  t ? t->silhouette : 0, (unsigned long long)f->box_rows, t ? t->final_convex : 0, f->value,
                  (unsigned long long)f->vertices_infeasible, e ? std::to_string(e->box_rows).c_str() : "-", ev,
                  e ? (std::to_string(e->vertices_infeasible) + " / 256").c_str() : "-");
    s += b;
  }
  return s;
}

}  // namespace

std::string ponce_markdown(const ReportResult& r) {
  if (r.ponce.lemma1.empty() && r.ponce.concurrent.empty() && r.ponce.regions.empty()) return "";
  std::string s = "\n## Seed 004: Ponce et al.'s four-finger conditions\n\nFaithful double, the same algorithm "
                  "evaluated exactly, and an independent oracle for each item (docs/ponce.md).\n";
  s += point_tables(r);
  if (!r.ponce.regions.empty()) s += fig10(r) + table1(r);
  return s;
}

void ponce_json(Json& j, const ReportResult& r) {
  if (r.ponce.lemma1.empty() && r.ponce.concurrent.empty() && r.ponce.regions.empty()) return;
  j.key("ponce");
  j.begin_object();
  for (const auto& [k, v] : {std::pair<const char*, const std::vector<CompareResult>*>{"lemma1", &r.ponce.lemma1},
                             {"concurrent", &r.ponce.concurrent}, {"theta_span", &r.ponce.theta}}) {
    j.key(k);
    j.begin_array();
    for (const auto& c : *v) compare_json(j, c, r.opt.timing);
    j.end_array();
  }
  j.key("regions");
  j.begin_array();
  for (const auto& rr : r.ponce.regions) regions_json(j, rr, r.opt.timing);
  j.end_array();
  j.end_object();
}

}  // namespace fcv::report
