// report/ponce.cpp — the seed-004 section of `fcv report` (docs/ponce.md): Lemma 1's readings on a fixed-seed
// sample of every planar object; the concurrent-grasp tests and Proposition 1 against `complete` on every solid by
// their contract (soundness violations, coverage, attribution); Definition 6's tiers against their oracles; and
// `fcv regions` for m = 3 … --ponce-m-max on the tetrahedron (up to 8) and on four faces of polyhedron-18 (up to 5):
// Fig. 10(b)/(c) (combinations, output and final sizes, vertices and edges, times) and Table 1 (m ≤ 6: planes,
// silhouette size, final convex size, value), with the paper's numbers beside the tetrahedron's, and the region faults.
#include <algorithm>
#include <array>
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

// The projection cases of the report: the paper's tetrahedron (Fig. 10, Table 1), and four faces of polyhedron-18
// (two top and two bottom triangles, opposite in pairs: a grasp of the kind of the paper's Fig. 12). Its polytope
// has thousands of vertices (2642 at m = 3, against the tetrahedron's 12), so cddlib's double description declines
// it and PPL takes the projection-cone route; cddlib's block elimination is its second oracle. Those two routes'
// cost bounds its m: PPL 5 s at m = 3, 23 s at m = 4, 157 s at m = 5, 946 s at m = 6 (Table 1's range); the block
// elimination 8 s, 44 s, 147 s, and more at m = 6. On the tetrahedron, cddlib's double description is the second
// oracle at every m, and the block elimination runs as a third for m ≤ 4 (4 s, 20 s). The exact regions LP
// (QSopt_ex on its dual, certified over Q; exact/ponce_lp_qsopt.cpp) runs over Table 1's range, m = 3…6, on both:
// 10–25 s each (with its 256 box checks), where CGAL's solver took minutes on polyhedron-18 at m = 3.
struct RegionCase {
  const char* mesh;
  std::array<int, 4> faces;
  unsigned m_max, block_m_max, corrected_m_max, regions_exact_m_max, contour_exact_m_max, perturbed_exact_m_max;
};
// The perturbed tracking over Q visits every basis of the perturbed polytope's contour: on the tetrahedron 28,000,
// 51,000, 84,000 at m = 6, 7, 8 (59 s, 218 s, 392 s), so every m; on polyhedron-18, whose numbers are larger, 3,000
// at m = 3 (41 s) and 8,000 at m = 4 (121 s): m = 3.
const RegionCase kRegionCases[] = {{"tetrahedron", {0, 1, 2, 3}, 8, 4, 5, 6, 3, 8},
                                   {"polyhedron-18", {6, 9, 13, 16}, 6, 6, 4, 6, 0, 3}};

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
      CompareOptions lo = sample_options(r);
      lo.oracle = "lp-normals";
      r.ponce.lemma1_normals.push_back(compare(cs, {"ponce-lemma1-cofactors-normals", "ponce-lemma1-combination-normals",
                                                    "ponce-lemma1-trihedron-normals",
                                                    "ponce-lemma1-cofactors-normals-exact"}, lo));
      for (const char* rd : {"inscribed-4", "circumscribed-4", "round"}) {
        CompareOptions o = sample_options(r);
        o.oracle = std::string("ponce-thetaspan-") + rd + "-oracle";
        r.ponce.theta.push_back(compare(cs, {std::string("ponce-thetaspan-") + rd, std::string("ponce-thetaspan-") + rd + "-exact"}, o));
      }
    }
  }
  // a 3D section: with solids in the report only
  if (objects3d.empty()) return;
  for (const RegionCase& c : kRegionCases) {
    OffMesh mesh;
    for (const auto& f : embedded_corpus())
      if (std::string(f.name) == std::string("corpus/3d/meshes/") + c.mesh + ".off") mesh = parse_off(std::string_view(f.data, f.size), f.name);
    const unsigned m_max = std::min(r.opt.ponce_m_max, c.m_max);
    for (unsigned m = 3; m <= m_max && !mesh.faces.empty(); ++m) {
      if (r.opt.progress) std::fprintf(stderr, "fcv report: seed 004 regions, %s, m = %u\n", c.mesh, m);
      RegionsOptions o;
      o.faces = c.faces;
      o.spec = {static_cast<int>(m), false, false};
      o.sample = 1000;
      o.seed = 2026;
      o.progress = false;
      o.methods = {"ppl-projection", "cdd-vertex-projection", "ponce-projection-gauss", "ponce-projection-gauss-exact",
                   "ponce-projection-gauss-corrected-exact"};
      if (m <= c.block_m_max) o.methods.push_back("cdd-block-elimination");
      if (m <= c.corrected_m_max) o.methods.push_back("ponce-projection-gauss-corrected");
      if (m <= 4) o.methods.push_back("ponce-projection-contour");
      if (m <= 4) o.methods.push_back("ponce-projection-contour-corrected");
      o.methods.push_back("ponce-projection-contour-perturbed");  // every m: seconds in double
      if (m <= c.perturbed_exact_m_max) o.methods.push_back("ponce-projection-contour-perturbed-exact");
      if (m <= c.contour_exact_m_max) {  // 170 s each on the tetrahedron at m = 3 (C(p, 10) exact null vectors)
        o.methods.push_back("ponce-projection-contour-exact");
        o.methods.push_back("ponce-projection-contour-corrected-exact");
      }
      if (m <= 6) o.methods.push_back("ponce-regions");
      if (m <= c.regions_exact_m_max) o.methods.push_back("ponce-regions-exact");
      r.ponce.regions.push_back(run_regions(mesh, o));
    }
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

// Lemma 1's three readings and the exact cofactors, one row per object (faults with attribution).
std::string lemma1_table(const std::vector<CompareResult>& runs, const char* what) {
  if (runs.empty()) return "";
  std::string s = std::string("\n### Lemma 1, three readings\n\n") + what +
                  " (faults with attribution: rounding / algorithmic).\n\n| object | grasps | FC | cofactors | "
                  "combination | trihedron | cofactors-exact |\n|---|---:|---:|---|---|---|---:|\n";
  char b[512];
  for (const auto& c : runs) {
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
  return s;
}

std::string point_tables(const ReportResult& r) {
  std::string s;
  char b[512];
  s += lemma1_table(r.ponce.lemma1, "On the planar wrenches of a fixed-seed sample of every object, judged by `exact`");
  s += lemma1_table(r.ponce.lemma1_normals, "On the four contact normals of a fixed-seed sample of grasps of every solid "
                                            "(\"the normals positively span R³\"), judged by `lp-normals`");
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

// " [v]" when the paper gives the number (the tetrahedron), "" otherwise
std::string paper(const PaperRow* pr, int PaperRow::*f) {
  return pr ? " [" + std::to_string(pr->*f) + "]" : "";
}
std::string u(std::uint64_t v) { return std::to_string(v); }
bool is_tetrahedron(const RegionsResult& rr) { return rr.mesh.find("tetrahedron") != std::string::npos; }
std::string mesh_name(const RegionsResult& rr) { return is_tetrahedron(rr) ? "tetrahedron" : "polyhedron-18"; }

// The times of the Fig. 10 table's cases (left out with --no-timing).
std::string fig10_times(const ReportResult& r, bool tetrahedron) {
  std::string s;
  char b[64];
  if (!r.opt.timing) return s;
  s += "\nTimes (seconds, this machine, one pattern";
  s += tetrahedron ? "; the paper's SPARCstation 10 in brackets): contour / Gauss is the ratio the paper reports as "
                     "2× to 34×.\n\n"
                   : ").\n\n";
  s += "| m | Gauss total | Gauss-corrected total | contour total | contour-corrected total | contour exact | "
       "contour-corrected exact | fcv exact | PPL | cdd DD | cdd block |\n"
       "|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& rr : r.ponce.regions) {
    if (is_tetrahedron(rr) != tetrahedron) continue;
    const PatternResult& p = rr.patterns.at(0);
    const PaperRow* pr = tetrahedron ? paper_row(rr.spec.m) : nullptr;
    const ProjectionRow* ct = row_of(p, "ponce-projection-contour");
    const ProjectionRow* gc = row_of(p, "ponce-projection-gauss-corrected");
    const ProjectionRow* dd = row_of(p, "cdd-vertex-projection");
    const ProjectionRow* bl = row_of(p, "cdd-block-elimination");
    auto sec = [&](const ProjectionRow* x) {
      if (!x) return std::string("-");
      if (!x->error.empty()) return std::string("not run");
      std::snprintf(b, sizeof b, "%.3f", x->total_seconds);
      return std::string(b);
    };
    std::snprintf(b, sizeof b, "%.3f", row_of(p, "ponce-projection-gauss")->total_seconds);
    std::string line = "| " + std::to_string(rr.spec.m) + " | " + b;
    if (pr) line += " [" + std::to_string(static_cast<int>(pr->total_ge)) + "]";
    line += " | " + sec(gc) + " | " + sec(ct);
    if (ct && pr) line += " [" + std::to_string(static_cast<int>(pr->total_ct)) + "]";
    line += " | " + sec(row_of(p, "ponce-projection-contour-corrected")) + " | " +
            sec(row_of(p, "ponce-projection-contour-exact")) + " | " +
            sec(row_of(p, "ponce-projection-contour-corrected-exact"));
    line += " | " + sec(row_of(p, "ponce-projection-gauss-corrected-exact")) + " | " + sec(row_of(p, "ppl-projection")) +
            " | " + sec(dd) + " | " + sec(bl) + " |\n";
    s += line;
  }
  return s;
}

// Fig. 10(c) by the perturbed contour tracking (algo/ponce_contour_perturbed.hpp), which passes the degenerate
// vertices where the printed tracking stops (m ≥ 5): in double for every m, over Q where the report runs it.
std::string fig10_perturbed(const ReportResult& r, bool tetrahedron) {
  std::string s;
  bool any = false;
  for (const auto& rr : r.ponce.regions)
    any = any || (is_tetrahedron(rr) == tetrahedron && row_of(rr.patterns.at(0), "ponce-projection-contour-perturbed"));
  if (!any) return s;
  s += "\nFig. 10(c) by the perturbed contour tracking (`ponce-projection-contour-perturbed`, fcv's reading of "
       "§4.1's refinement: the rows' constants perturbed symbolically, the polytope walked by bases, cofactor support "
       "planes; docs/ponce.md §Projection). Vertices are the bases visited (the perturbed polytope's vertices), edges "
       "the contour edges between them";
  s += tetrahedron ? "; the paper's Fig. 10(c) in brackets.\n\n" : ".\n\n";
  s += "| m | combos | vertices | edges | output | final | missing / spurious | unsafe / cons. | exact: vertices | "
       "final | missing / spurious |";
  s += r.opt.timing ? " seconds | exact seconds |\n|---:|---|---|---|---|---|---|---|---:|---:|---|---:|---:|\n"
                    : "\n|---:|---|---|---|---|---|---|---|---:|---:|---|\n";
  char b[64];
  for (const auto& rr : r.ponce.regions) {
    if (is_tetrahedron(rr) != tetrahedron) continue;
    const PatternResult& p = rr.patterns.at(0);
    const ProjectionRow* f = row_of(p, "ponce-projection-contour-perturbed");
    if (!f) continue;
    const ProjectionRow* e = row_of(p, "ponce-projection-contour-perturbed-exact");
    const PaperRow* pr = tetrahedron ? paper_row(rr.spec.m) : nullptr;
    s += "| " + std::to_string(rr.spec.m) + " | " + u(f->combinations) + paper(pr, &PaperRow::combos_ct) + " | " +
         u(f->vertices) + paper(pr, &PaperRow::vertices_ct) + " | " + u(f->edges) + paper(pr, &PaperRow::edges_ct) +
         " | " + u(f->output) + paper(pr, &PaperRow::output_ct) + " | " + u(f->final_size) +
         paper(pr, &PaperRow::final_ct) + " | " + u(f->missing) + " / " + u(f->spurious) + " | " + u(f->unsafe) +
         " / " + u(f->conservative) + " | ";
    s += e ? u(e->vertices) + " | " + u(e->final_size) + " | " + u(e->missing) + " / " + u(e->spurious) + " |"
           : std::string("not run | | |");
    if (r.opt.timing) {
      std::snprintf(b, sizeof b, " %.3f |", f->total_seconds);
      s += b;
      if (e) std::snprintf(b, sizeof b, " %.3f |", e->total_seconds);
      s += e ? std::string(b) : std::string(" - |");
    }
    s += "\n";
  }
  return s;
}

std::string fig10_table(const ReportResult& r, bool tetrahedron) {
  std::string s;
  const RegionsResult* first = nullptr;
  for (const auto& rr : r.ponce.regions)
    if (is_tetrahedron(rr) == tetrahedron && !first) first = &rr;
  if (!first) return s;
  const std::string name = mesh_name(*first);
  std::string faces;
  for (int i = 0; i < 4; ++i) faces += (i ? "," : "") + std::to_string(first->faces[static_cast<std::size_t>(i)]);
  s += "\n### Fig. 10(b)/(c): projecting the " + name + "'s grasp polytope\n\nFaces " + faces + " of corpus/3d/meshes/" +
       name + ".off, μ = tan 10°, inscribed m-sided pyramids aligned with the face axes, pattern ++++ (`fcv regions " +
       name + " --faces " + faces + " --m M`). ";
  s += tetrahedron ? "Paper's numbers in brackets (its μ is not given). "
                   : "The paper gives no numbers for this object (its Fig. 12 shows grasps of it). ";
  s += "Sizes count facets of the projection, vertical face rows included; \"exact\" is PPL's canonical facet set, "
       "and the oracles column says which cddlib routes gave the same set (docs/ponce.md §Projection). Missing / "
       "spurious facets against the exact set; unsafe / conservative points of a 1000-point sample near the exact "
       "region. \"fcv exact\" is `ponce-projection-gauss-corrected-exact` (= when its facet set equals PPL's); "
       "\"Gauss exact: missing\" is the faithful elimination evaluated over Q (algorithmic).\n\n"
       "| m | planes | exact | oracles | fcv exact | Gauss: combos | output | final | missing / spurious | unsafe / "
       "cons. | Gauss exact: missing | Gauss-corrected: final | missing / spurious | unsafe / cons. | contour: combos | "
       "vertices | edges | output | final | missing / spurious | contour-corrected: final | missing / spurious | "
       "unsafe / cons. | contour exact: missing | contour-corrected exact: missing |\n"
       "|---:|---:|---:|---|---|---|---|---|---|---|---:|---:|---|---|---|---|---|---|---|---|---|---|---|---:|---:|\n";
  for (const auto& rr : r.ponce.regions) {
    if (is_tetrahedron(rr) != tetrahedron) continue;
    const PatternResult& p = rr.patterns.at(0);
    const int m = rr.spec.m;
    const PaperRow* pr = tetrahedron ? paper_row(m) : nullptr;
    const ProjectionRow* g = row_of(p, "ponce-projection-gauss");
    const ProjectionRow* gc = row_of(p, "ponce-projection-gauss-corrected");
    const ProjectionRow* ct = row_of(p, "ponce-projection-contour");
    const ProjectionRow* ge = row_of(p, "ponce-projection-gauss-exact");
    const ProjectionRow* fx = row_of(p, "ponce-projection-gauss-corrected-exact");
    std::string oracles = "PPL";
    for (const auto& c : p.compared) oracles += c == "cdd-vertex-projection" ? ", cdd DD" : ", cdd block";
    if (p.compared.empty()) oracles += " alone";
    oracles += p.compared.empty() ? "" : p.oracles_agree ? " agree" : " DISAGREE";
    s += "| " + std::to_string(m) + " | " + u(p.rows) + paper(pr, &PaperRow::planes) + " | " + u(p.reference_facets) +
         " | " + oracles + " | " + u(fx->final_size) + (fx->equals_reference ? " =" : " DIFFERS") +
         " | " + u(g->combinations) + paper(pr, &PaperRow::combos_ge) + " | " + u(g->output) +
         paper(pr, &PaperRow::output_ge) + " | " + u(g->final_size) + paper(pr, &PaperRow::final_ge) + " | " +
         u(g->missing) + " / " + u(g->spurious) + " | " + u(g->unsafe) + " / " + u(g->conservative) + " | " +
         u(ge->missing) + " |";
    if (gc)
      s += " " + u(gc->final_size) + " | " + u(gc->missing) + " / " + u(gc->spurious) + " | " + u(gc->unsafe) + " / " +
           u(gc->conservative) + " |";
    else
      s += " not run (the dense simplex over all candidates: 842 s at m = 6 on the tetrahedron) | | |";
    if (ct)
      s += " " + u(ct->combinations) + paper(pr, &PaperRow::combos_ct) + " | " + u(ct->vertices) +
           paper(pr, &PaperRow::vertices_ct) + " | " + u(ct->edges) + paper(pr, &PaperRow::edges_ct) + " | " +
           u(ct->output) + paper(pr, &PaperRow::output_ct) + " | " + u(ct->final_size) + paper(pr, &PaperRow::final_ct) +
           " | " + u(ct->missing) + " / " + u(ct->spurious) + " |";
    else
      s += " not run (m > 4: C(p, 10) subsets at degenerate vertices) | | | | | |";
    const ProjectionRow* cc = row_of(p, "ponce-projection-contour-corrected");
    if (cc)
      s += " " + u(cc->final_size) + " | " + u(cc->missing) + " / " + u(cc->spurious) + " | " + u(cc->unsafe) + " / " +
           u(cc->conservative) + " |";
    else
      s += " not run | | |";
    for (const char* x : {"ponce-projection-contour-exact", "ponce-projection-contour-corrected-exact"}) {
      const ProjectionRow* e = row_of(p, x);
      s += " " + (e ? u(e->missing) : std::string("-")) + " |";
    }
    s += "\n";
  }
  return s + fig10_times(r, tetrahedron) + fig10_perturbed(r, tetrahedron);
}

std::string fig10(const ReportResult& r) { return fig10_table(r, true) + fig10_table(r, false); }

std::string table1(const ReportResult& r) {
  std::string s;
  char b[512];
  s += "\n### Table 1: the grasp-region polytope\n\nThe 18-variable LP of §3.3 (weights ½, ½): (2') written at the "
       "256 box vertices, one row per choice of ends of the parameters a facet involves. `ponce-regions` runs the "
       "paper's Dantzig simplex on the faithful projection (`ponce-projection-gauss`); `ponce-regions-exact` solves "
       "the same LP exactly on the exact projection (QSopt_ex on its dual, the optimum certified over Q, CGAL's "
       "solver when the certificate fails: the solver column says which answered; docs/ponce.md §Independent contact "
       "regions). Every box vertex is checked exactly "
       "against the unprojected (2). Paper's numbers (the tetrahedron's) in brackets.\n\n| object | m | planes | silhouette (exact) | float: box "
       "rows | value | box vertices not grasps | exact: box rows | value | solver | box vertices not grasps |\n"
       "|---|---:|---|---:|---|---:|---:|---:|---:|---|---:|\n";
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
    if (!is_tetrahedron(rr)) t = nullptr;  // the paper's Table 1 is the tetrahedron's
    auto br = [&](int v) { return t ? " [" + std::to_string(v) + "]" : std::string(); };
    std::snprintf(b, sizeof b, "%.9g", f->value);
    const std::string line = "| " + mesh_name(rr) + " | " + std::to_string(rr.spec.m) + " | " + u(p.rows) +
                             br(t ? t->planes : 0) + " | " + u(p.reference_facets) + br(t ? t->silhouette : 0) + " | " +
                             u(f->box_rows) + br(t ? t->final_convex : 0) + " | " + b + " | " + u(f->vertices_infeasible) +
                             " / 256 | " + (e ? u(e->box_rows) : "-") + " | " + ev + " | " + (e ? e->solver : "-") +
                             " | " + (e ? u(e->vertices_infeasible) + " / 256" : "-") + " |\n";
    s += line;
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
                             {"lemma1_normals", &r.ponce.lemma1_normals}, {"concurrent", &r.ponce.concurrent},
                             {"theta_span", &r.ponce.theta}}) {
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
