// harness/report.cpp — see report.hpp.
#include "harness/report.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include "fuzz/campaign.hpp"
#include "harness/compare.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/json.hpp"
#include "harness/report3d.hpp"
#include "harness/report_text.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"

namespace fcv {

namespace {

// Thesis ch. IV, Tables 4.1–4.3, as published (their object letters; "-" in the tables is printed as 0 faults,
// an empty cell as null). The thesis' own samples are not available: ours differ.
struct Thesis {
  const char* letter;
  long grasps;
  const char* nscal;  // fault ratio %, as printed
  const char* naive;
  const char* qd;
  const char* nscal_seconds;
  const char* naive_ratio;  // running-time ratio naive / NSC-AL, %
  const char* qd_ratio;
};
const std::map<std::string, Thesis>& thesis() {
  static const std::map<std::string, Thesis> t = {
      {"circle", {"(a)", 8199395, "0.330", "-", "0.099", "19.65", "1,139", "10,146"}},
      {"donut", {"(c)", 8247103, "0.309", "-", "0.00024", "19.53", "1,147", "10,268"}},
      {"hexagon", {"(h)", 5402545, "0.980", "1.009", "0.140", "16.57", "1,317", "8,753"}},
      {"rectangle", {"(i)", 3036240, "0.121", "", "0.00006", "11.65", "1,799", "11,773"}},
      {"rectangle-tilted", {"(j)", 974340, "2.50", "3.03", "0.33", "", "", ""}},
  };
  return t;
}

const std::vector<std::string> kMethods = {"exact",     "findints",        "findints-corrected", "findints-exact",
                                           "naive",     "naive-fma",       "naive-corrected",    "qd"};
// The hull-based peers cost 15–50 µs per quadruple (qhull set-up; Python for scipy): they run on a fixed sample.
const std::vector<std::string> kPeers = {"naive",          "qd",          "qhull-graspit",
                                         "qhull-openrave", "qhull-simox", "scipy-hull"};

using report_text::fmt;
using report_text::num;
std::string pct(std::uint64_t a, std::uint64_t q) { return report_text::pct(a, q, "%.5f"); }
std::string cell(const char* s) { return *s ? s : " "; }

// The class-by-method fault table of a fuzz campaign, for both dims: 2D rows carry the class's description and
// divide by its quadruples; 3D rows carry the grasps `complete` left undecided and divide by the decided ones.
std::string fuzz_class_table(const fuzz::FuzzResult& fz, bool spatial) {
  std::string md = spatial ? "| class | grasps | FC | undecided |" : "| class | what | quadruples | FC |";
  std::string rule = spatial ? "|---|---:|---:|---:|" : "|---|---|---:|---:|";
  for (const auto& m : fz.classes[0].methods) md += " `" + m.name + "` |", rule += "---:|";
  md += "\n" + rule + "\n";
  for (const auto& c : fz.classes) {
    md += "| " + c.name + (spatial ? "" : " | " + c.what) + " | " + num(c.queries) + " | " + num(c.fc) + " |";
    if (spatial) md += " " + num(c.undecided) + " |";
    for (const auto& m : c.methods) md += " " + pct(m.faults(), c.queries - (spatial ? c.undecided : 0)) + " |";
    md += "\n";
  }
  return md;
}

struct ObjectRun {
  CompareResult cmp;
  CompareResult peers;
  std::uint64_t sample = 0, qh_agree = 0, gmp_agree = 0, lp_agree = 0, batch_agree = 0;
  const MethodResult* m(const std::string& name) const {
    for (const auto& r : cmp.methods)
      if (r.method->name == name) return &r;
    return nullptr;
  }
};

}  // namespace

namespace {

// The third reference (docs/exact-geometry.md): one exact-geometry object, judged on itself and on its unit-normal
// twin; `rounded` is the corpus/2d run of the same object, when there is one.
struct ExactRun {
  std::string name;  // the corpus/2d object's name
  CompareResult exact, unit;
  const ObjectRun* rounded = nullptr;
};

std::string base_name(const std::string& object) {  // circle-exact -> circle
  const std::string suffix = "-exact";
  return object.size() > suffix.size() && object.compare(object.size() - suffix.size(), suffix.size(), suffix) == 0
             ? object.substr(0, object.size() - suffix.size())
             : object;
}

const std::vector<std::string> kFloatMethods = {"findints", "findints-corrected", "naive", "naive-fma",
                                                "naive-corrected", "qd"};

std::string exact_geometry_section(const std::vector<ExactRun>& xs) {
  auto m = [](const CompareResult& r, const std::string& name) -> const MethodResult& {
    for (const auto& x : r.methods)
      if (x.method->name == name) return x;
    throw std::logic_error("report: no method " + name);
  };
  std::string head;
  for (const auto& f : kFloatMethods) head += " `" + f + "` |";
  std::string rule;
  for (std::size_t i = 0; i < kFloatMethods.size(); ++i) rule += "---:|";
  std::string md = "\n## The third reference: the object's exact geometry\n\n";
  md += "Each object below is the exact-geometry variant of the corpus object of the same name "
        "(`corpus/2d-exact/`, docs/exact-geometry.md): every contact point lies exactly on the stored boundary and "
        "every normal is exactly the inward normal direction there (not unit length), checked in rational arithmetic. "
        "On such a file the judge's verdict is the physical truth. The same points with their normals divided by "
        "their length and rounded to nearest (`corpus/2d-exact/unit/`, what a planner storing unit normals holds) "
        "are the *twin*: the judge on the twin differs from the truth only through the rounding of the normals, "
        "counted as **input faults**. Fault ratio (%) = faults / queries (C(" + num(xs.at(0).exact.n) + ",4) = " +
        num(xs.at(0).exact.queries) + " per object), against the truth. The superellipse has no exact variant: |x/a|⁴ + |y/b|⁴ = 1 has no rational point but its four vertices "
        "(Fermat, n = 4).\n\n";
  md += "### On the exact geometry\n\n| object | FC (the truth) | boundary grasps |" + head +
        "\n|---|---:|---:|" + rule + "\n";
  for (const auto& x : xs) {
    md += "| " + x.name + " | " + num(x.exact.oracle_fc) + " | " + num(x.exact.geometry.boundary) + " |";
    for (const auto& f : kFloatMethods) md += " " + pct(m(x.exact, f).geo_faults(), x.exact.queries) + " |";
    md += "\n";
  }
  md += "\n### On the unit-normal twin, against the truth\n\n| object | FC, rounded corpus (corpus/2d) | FC, twin "
        "(judge) | input faults (%) |" + head + "\n|---|---:|---:|---:|" + rule + "\n";
  for (const auto& x : xs) {
    const GeometryReference& g = x.unit.geometry;
    md += "| " + x.name + " | " + (x.rounded ? num(x.rounded->cmp.oracle_fc) : std::string("—")) + " | " +
          num(x.unit.oracle_fc) + " | " + pct(g.input_false_positive + g.input_false_negative, x.unit.queries) + " |";
    for (const auto& f : kFloatMethods) md += " " + pct(m(x.unit, f).geo_faults(), x.unit.queries) + " |";
    md += "\n";
  }
  md += "\n### Boundary grasps: FC said where the truth is equilibrium without closure (exact geometry)\n\n"
        "A boundary grasp has the origin on the boundary of the hull of its four wrenches (exactly: "
        "`exact/planar_boundary.hpp`): its wrenches balance but do not close — parallel sides, lines of action "
        "through one point. Counts of the FC answers each method gives on them, on the exact file.\n\n"
        "| object | boundary grasps |" + head + "\n|---|---:|" + rule + "\n";
  for (const auto& x : xs) {
    md += "| " + x.name + " | " + num(x.exact.geometry.boundary) + " |";
    for (const auto& f : kFloatMethods) md += " " + num(m(x.exact, f).geo_boundary_fc) + " |";
    md += "\n";
  }
  // what the numbers show, from the numbers
  md += "\n";
  for (const auto& x : xs) {
    if (x.name != "circle" && x.name != "donut") continue;
    md += "**" + x.name + "**: the exact geometry has " + num(x.exact.oracle_fc) + " FC grasps and " +
          num(x.exact.geometry.boundary) + " boundary grasps of " + num(x.exact.queries) +
          "; with unit normals rounded, the judge finds " + num(x.unit.oracle_fc) + " FC grasps" +
          (x.rounded ? " (the rounded corpus object, other points: " + num(x.rounded->cmp.oracle_fc) + ")" : "") +
          ". ";
  }
  md += "A frictionless disk (or annulus) cannot be immobilised: every line of action passes through the centre, "
        "so the wrenches of any four contacts lie in one plane and nothing resists a rotation about the centre. "
        "Every FC grasp the judge finds on a rounded circle or donut is rounding residue of the unit normals, and "
        "the thesis' rows (a) and (c) (8.2 M grasps each) count such residue: their fault ratios measure how well "
        "a float test reproduces the rounding of its input, not the object. Against the physical truth every FC "
        "answer on these objects is a false positive, and those on boundary grasps are the equilibria a tolerant "
        "test accepts.";
  std::string touched;
  for (const auto& x : xs) {
    if (x.name == "circle" || x.name == "donut") continue;
    const GeometryReference& g = x.unit.geometry;
    if (g.input_false_positive + g.input_false_negative == 0) continue;
    touched += (touched.empty() ? "" : ", ") + x.name + " " + num(g.input_false_positive + g.input_false_negative);
  }
  md += " On the other objects rounding the unit normals changes " +
        (touched.empty() ? std::string("no verdict") : "the verdicts of " + touched + " quadruples") +
        ", so there the faults against the truth are the methods' own; the exact variants keep the shapes' exact "
        "coincidences (parallel opposite sides, contacts sharing one normal), and their boundary grasps are real.\n";
  return md;
}

}  // namespace

std::string run_report(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d,
                       const ReportOptions& opt, const std::vector<ExactVariant>& exact2d,
                       const std::vector<ExactVariant>& exact3d) {
  std::vector<ObjectRun> runs;
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    const ContactSet& cs = objects[oi];
    if (opt.progress) std::fprintf(stderr, "fcv report: %s (%zu contacts)\n", cs.object.c_str(), cs.size());
    CompareOptions co;
    co.progress = opt.progress;
    // the kernel checker on the report's own run: the judge's bits (the sign table that fills the tables) against
    // findints-exact's pencils on every quadruple, and against exact-gmp, per-quadruple
    // exact, findints-exact, quickhull and lp on `oracle_sample` distinct quadruples spread over the colex order
    co.check_oracles = opt.oracle_sample > 0;
    co.check.reference_budget = opt.oracle_sample;
    co.check.per_quad_budget = opt.oracle_sample;
    ObjectRun run{compare(cs, kMethods, co), {}};
    if (run.cmp.checked && !run.cmp.check.ok())
      throw std::runtime_error("BUG: exact paths disagree on " + cs.object + ": " + run.cmp.check.bugs.at(0));
    if (opt.peer_sample) {
      CompareOptions po = co;
      po.sample = opt.peer_sample;
      po.seed = 0xfcULL + oi;
      std::vector<std::string> peers;
      for (const auto& name : kPeers)
        if (find_method(name)->is_available()) peers.push_back(name);
        else std::fprintf(stderr, "fcv report: %s is unavailable here (%s): left out of the peer table\n",
                          name.c_str(), find_method(name)->why_unavailable.c_str());
      run.peers = compare(cs, peers, po);
    }
    if (run.cmp.checked) {
      const OracleCheck& c = run.cmp.check;
      run.sample = c.reference_decided;
      for (const auto& p : c.paths) {
        if (p.name == "quickhull") run.qh_agree = p.decided - p.disagreements;
        if (p.name.rfind("exact-gmp", 0) == 0) run.gmp_agree = p.decided - p.disagreements;
        if (p.name == "lp") run.lp_agree = p.decided - p.disagreements;
        if (p.name == "findints-exact (pencils)") run.batch_agree = p.decided - p.disagreements;
      }
    }
    runs.push_back(std::move(run));
  }
  runs.shrink_to_fit();  // ExactRun points into it
  std::vector<ExactRun> xruns;
  for (const auto& v : exact2d) {
    ExactRun x;
    x.name = base_name(v.exact.object);
    if (opt.progress) std::fprintf(stderr, "fcv report: %s (exact geometry and its unit-normal twin)\n",
                                   v.exact.object.c_str());
    CompareOptions co;
    co.progress = opt.progress;
    co.geometry = &v.exact;
    co.check_oracles = opt.oracle_sample > 0;  // the exact paths on exactly degenerate data
    co.check.reference_budget = opt.oracle_sample;
    co.check.per_quad_budget = opt.oracle_sample;
    x.exact = compare(v.exact, kMethods, co);
    if (x.exact.checked && !x.exact.check.ok())
      throw std::runtime_error("BUG: exact paths disagree on " + v.exact.object + ": " + x.exact.check.bugs.at(0));
    co.check_oracles = false;
    x.unit = compare(v.unit, kMethods, co);
    for (const auto& r : runs)
      if (r.cmp.object == x.name && r.cmp.n == x.exact.n) x.rounded = &r;  // other points, same count
    xruns.push_back(std::move(x));
  }

  // ---------- report.md ----------
  std::string md;
  md += "# fcv report — planar frictionless four-contact force closure\n\n";
  md += "Corpus: " + opt.corpus_label + ", " + std::to_string(objects.size()) + " objects. ";
  md += "Every method is run on **every** C(n,4) quadruple of each object (n = 200: 64,684,950 queries per object), "
        "as in the thesis' §4.4. The judge is `exact` (exact positive-span signs on the contact doubles, torques "
        "computed exactly). Fault ratio = faults / queries (%). Our contact samples are not the thesis' samples "
        "(its samples are not published; ours are regenerable byte for byte): compare the columns for their "
        "character (which objects and methods fail, and how), not digit by digit.\n\n";
  md += "NSC-AL is the thesis' name for its Algorithm 1 with FINDINTS: `findints` here (faithful, double), beside "
        "`findints-corrected` (fcv's correction of the zero-dual-point reading) and `findints-exact` (the same "
        "enumeration on exact predicates, whose output equals `exact`'s).\n\n";

  md += "## Table 4.1 — running time, frictionless cases\n\n";
  md += "| Test object | thesis | NSC-AL `findints` (s) | ratio `naive`/`findints` (%) | `naive-fma`/`findints` (%) "
        "| `qd`/`findints` (%) | `findints-exact`/`findints` (%) | `exact` (s) | thesis NSC-AL (s) | thesis Naive (%) "
        "| thesis QD (%) |\n";
  md += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : runs) {
    auto it = thesis().find(r.cmp.object);
    const Thesis* t = it == thesis().end() ? nullptr : &it->second;
    const double tfi = r.m("findints")->seconds, tn = r.m("naive")->seconds, tf = r.m("naive-fma")->seconds,
                 tx = r.m("findints-exact")->seconds, te = r.m("exact")->seconds, tq = r.m("qd")->seconds;
    auto T = [&](const char* f, double x) { return opt.timing ? fmt(f, x) : std::string("—"); };
    md += "| " + r.cmp.object + " | " + (t ? t->letter : "ours") + " | " + T("%.3f", tfi) + " | " +
          T("%.0f", 100 * tn / tfi) + " | " + T("%.0f", 100 * tf / tfi) + " | " + T("%.0f", 100 * tq / tfi) + " | " +
          T("%.0f", 100 * tx / tfi) + " | " +
          T("%.3f", te) + " | " + (t ? cell(t->nscal_seconds) : " ") + " | " + (t ? cell(t->naive_ratio) : " ") +
          " | " + (t ? cell(t->qd_ratio) : " ") + " |\n";
  }
  md += "\nThesis: Pentium 4, 3.0 GHz (2008), its naive ~3.4 µs per query; ours: this machine, one run of each method "
        "in the same process (the benchmark `fcv_bench_findints` takes the best of several and adds n = 100, 400). "
        "Every time includes writing one verdict bit per FC quadruple into the harness' bit vector. `exact` includes "
        "building its O(n³) table of exact orientation signs, `findints-exact` its exact angular order of the lines "
        "through each wrench (O(n² lg n) signs).\n\n";

  auto fault_table = [&](bool tilted_only) {
    std::string s;
    s += "| Test object | thesis | Number of grasps (`exact`) | Fault ratio (%) NSC-AL `findints` | `naive` | "
         "`qd` | `naive-fma` | `findints-corrected` | `naive-corrected` | grasps on float wrenches | vs float wrenches: "
         "`findints` | `naive` | `qd` | `naive-fma` | thesis grasps | thesis NSC-AL (%) | thesis Naive (%) | thesis QD (%) |\n";
    s += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : runs) {
      if ((r.cmp.object == "rectangle-tilted") != tilted_only) continue;
      auto it = thesis().find(r.cmp.object);
      const Thesis* t = it == thesis().end() ? nullptr : &it->second;
      auto f = [&](const char* name) { return pct(r.m(name)->faults(), r.cmp.queries); };
      auto fw = [&](const char* name) {
        const MethodResult* m = r.m(name);
        return pct(m->fw_false_positive + m->fw_false_negative, r.cmp.queries);
      };
      s += "| " + r.cmp.object + " | " + (t ? t->letter : "ours") + " | " + num(r.cmp.oracle_fc) + " | " +
           f("findints") + " | " + f("naive") + " | " + f("qd") + " | " + f("naive-fma") + " | " +
           f("findints-corrected") + " | " + f("naive-corrected") + " | " + num(r.m("naive")->fw_fc) + " | " +
           fw("findints") + " | " + fw("naive") + " | " + fw("qd") + " | " + fw("naive-fma") + " | " + (t ? num(t->grasps) : " ") + " | " + (t ? cell(t->nscal) : " ") + " | " +
           (t ? cell(t->naive) : " ") + " | " + (t ? cell(t->qd) : " ") + " |\n";
    }
    return s;
  };
  md += "## Table 4.2 — faults on frictionless cases\n\n" + fault_table(false);
  md += "\nTwo references (DESIGN.md §3): \"Fault ratio\" is against `exact` on the contact doubles; \"vs float "
        "wrenches\" is against the exact verdict on the wrenches as `naive` (resp. each method) rounded them — the "
        "like-for-like comparison with the thesis, whose QuickHull most likely ran on float wrenches. \"grasps on "
        "float wrenches\" counts FC quadruples of `naive`'s rounded wrenches. Thesis cells printed \"-\" are "
        "reproduced as printed (no faults); an empty thesis cell is empty there too. The thesis does not state its "
        "fault-ratio denominator; ours is the query count.\n\n"
        "Circle and donut are near-degenerate in *every* quadruple: all lines of action pass within rounding of the "
        "centre, so any four wrenches lie within rounding of a plane and the exact verdict is decided by the rounding "
        "of the contact doubles themselves (the circle's centre is off the origin, so its torques are O(0.1) and the "
        "four cofactors are pure rounding residue). Float methods then answer at random on a large share of "
        "quadruples; the thesis' circle (probably centred at the origin, judged on float wrenches) shows far fewer "
        "faults.\n\n";
  md += "## Table 4.3 — the rectangle tilted by 45° (thesis Fig. 4.5)\n\n" + fault_table(true) + "\n";
  if (!xruns.empty()) md += exact_geometry_section(xruns) + "\n";

  md += "## Faults in detail\n\n";
  md += "FP: the method says FC, `exact` says not. FN: the reverse. Attribution of each fault (DESIGN.md §3): "
        "**algorithmic** — the same algorithm in exact rational arithmetic still disagrees with `exact`; **input** — "
        "otherwise, if the exact verdict on the method's own rounded wrenches already disagrees; **rounding** — the "
        "rest. \"vs float wrenches\" is the second reference of §3: the exact verdict on the wrenches as this method "
        "rounded them (the reference the thesis' QuickHull most likely used).\n\n";
  md += "| Test object | method | FC said | FP | FN | FP input / rounding / algorithmic | FN input / rounding / "
        "algorithmic | faults / grasps (%) | float-wrench grasps | FP, FN vs float wrenches |\n";
  md += "|---|---|---:|---:|---:|---|---|---:|---:|---|\n";
  for (const auto& r : runs)
    for (const auto& m : r.cmp.methods) {
      if (!m.attributed) continue;
      md += "| " + r.cmp.object + " | `" + m.method->name + "` | " + num(m.fc) + " | " + num(m.false_positive) +
            " | " + num(m.false_negative) + " | " + num(m.fp_attr.input) + " / " + num(m.fp_attr.rounding) + " / " +
            num(m.fp_attr.algorithmic) + " | " + num(m.fn_attr.input) + " / " + num(m.fn_attr.rounding) + " / " +
            num(m.fn_attr.algorithmic) + " | " + pct(m.faults(), r.cmp.oracle_fc) + " | " + num(m.fw_fc) + " | " +
            num(m.fw_false_positive) + ", " + num(m.fw_false_negative) + " |\n";
    }
  if (opt.peer_sample) {
    md += "\n## The field's own float tests: qhull as GraspIt!, OpenRAVE, Simox and scipy use it\n\n";
    md += "Each peer builds the convex hull of the four wrench points with the real qhull library and applies its own "
          "options and rule (method headers name the peer's source): `qhull-graspit` (Pp n Qx C-0.0001, offset ≤ 0 "
          "inside), `qhull-openrave` (Tv FA, offsets < 0 and ≥ 1e-15 away), `qhull-simox` (QJ FA on float "
          "wrenches, offsets ≤ 1e-4 accepted), `scipy-hull` (scipy.spatial.ConvexHull defaults, offsets < 0). A "
          "qhull error is answered as the peer answers it (not FC) and counted in \"hull failed\" (with, in "
          "brackets, how many of those the oracle says are FC). Their cost (15–50 µs per hull) puts them on a fixed "
          "random sample of " + num(opt.peer_sample) + " distinct quadruples per object; `naive` and `qd` are "
          "re-run on the same sample for scale. Attribution as above; for a peer, *algorithmic* means its decision "
          "rule (tolerance, closed or open hull) evaluated exactly on the exact wrench tetrahedron already "
          "disagrees, and *rounding* covers qhull's float arithmetic, facet merging and joggling.\n\n";
    md += "| Test object | method | FC said | FP | FN | fault % | hull failed (FC) | FP input / rounding / algorithmic | "
          "FN input / rounding / algorithmic |\n|---|---|---:|---:|---:|---:|---:|---|---|\n";
    for (const auto& r : runs)
      for (const auto& m : r.peers.methods)
        md += "| " + r.cmp.object + " | `" + m.method->name + "` | " + num(m.fc) + " | " + num(m.false_positive) +
              " | " + num(m.false_negative) + " | " + pct(m.faults(), r.peers.queries) + " | " +
              (m.hull_based ? num(m.hull_failed) + " (" + num(m.hull_failed_fc) + ")" : std::string("-")) + " | " +
              num(m.fp_attr.input) + " / " + num(m.fp_attr.rounding) + " / " + num(m.fp_attr.algorithmic) + " | " +
              num(m.fn_attr.input) + " / " + num(m.fn_attr.rounding) + " / " + num(m.fn_attr.algorithmic) + " |\n";
  }
  fuzz::FuzzResult fz;
  if (opt.fuzz_count) {
    fuzz::FuzzOptions fo;
    fo.count = opt.fuzz_count;
    fo.seed = 2026;
    fo.progress = false;
    if (opt.progress) std::fprintf(stderr, "fcv report: fuzzing, %u sets per degeneracy class\n", opt.fuzz_count);
    fz = fuzz::run_fuzz(fo);
    md += "\n## Fuzzing: fault ratio per degeneracy class\n\n";
    md += "A seeded `fcv fuzz` campaign (seed 2026, " + num(opt.fuzz_count) + " contact sets of 4–7 contacts per "
          "class, every quadruple of every set). Fault ratio (%) = faults / quadruples of the class, against "
          "`exact`; the exact paths (`exact-gmp`, `quickhull`, `findints-exact`) agreed with it on every one.\n\n";
    md += fuzz_class_table(fz, false);
    md += "\n### Shrunk reproducers (corpus/regressions/, checked by ctest)\n\n"
          "Each was reduced by `fcv shrink` to four contacts with the simplest numbers that still show the "
          "disagreement. The exact verdict is asserted by the tests; the float verdicts below are recorded, not "
          "asserted.\n\n| file | exact | float methods that disagree |\n|---|---|---|\n";
    for (const auto& [name, text] : embedded_regressions()) {
      const ContactSet cs = parse_contacts(text, name);
      if (cs.dim == 3) continue;  // the spatial ones: below
      const Quad q{0, 1, 2, 3};
      const bool e = find_method("exact")->decide(cs, q);
      std::string wrong;
      for (const auto& m : registry())
        if (m.tier == Tier::Float && !m.spatial() && m.is_available() && m.decide(cs, q) != e) {
          if (!wrong.empty()) wrong += ", ";
          wrong += "`";
          wrong += m.name;
          wrong += "`";
        }
      md += "| " + name + " | " + (e ? "FC" : "not FC") + " | " + (wrong.empty() ? "none" : wrong) + " |\n";
    }
  }
  fuzz::FuzzResult fz3;
  const bool fuzz3 = opt.fuzz_count_3d && !objects3d.empty();
  if (fuzz3) {
    fuzz::FuzzOptions fo;
    fo.count = opt.fuzz_count_3d;
    fo.seed = 2026;
    fo.dim = 3;
    fo.progress = false;
    if (opt.progress)
      std::fprintf(stderr, "fcv report: spatial fuzzing, %u sets per degeneracy class\n", opt.fuzz_count_3d);
    fz3 = fuzz::run_fuzz(fo);
    md += "\n## Fuzzing, spatial: fault ratio per degeneracy class\n\n";
    md += "`fcv fuzz --dim 3` (seed 2026, " + num(opt.fuzz_count_3d) + " contact sets of 4–6 contacts per class, μ "
          "from the decoders' list, every quadruple of every set). The judge is `complete` capped at double "
          "precision (its double barrier and marginal projection, certificates checked exactly); the grasps it "
          "leaves undecided there are counted and judged by no one. Fault ratio (%) = faults / decided grasps; a "
          "filter's faults are its soundness violations only. Exact against exact (a disagreement would have stopped "
          "the report): the corrected filter evaluated exactly passed every grasp certified FC that its double code "
          "rejected, and the 8-edge pyramid at 256 bits (exact LP) said FC on none of every eighth grasp certified "
          "not FC by a strict (not marginal) certificate.\n\n";
    md += fuzz_class_table(fz3, true);
    md += "\n### Shrunk spatial reproducers (corpus/regressions/, checked by ctest)\n\n"
          "`fcv shrink` with `complete` as the judge. ctest asserts the verdict of `complete` (full precision, "
          "certificate checked) and that the corrected filter evaluated exactly passes the FC ones.\n\n"
          "| file | complete | float methods that disagree (failed = answered not FC) |\n|---|---|---|\n";
    for (const auto& [name, text] : embedded_regressions()) {
      const ContactSet cs = parse_contacts(text, name);
      if (cs.dim != 3) continue;
      const Quad q{0, 1, 2, 3};
      std::vector<std::uint8_t> t;
      find_method("complete")->status_batch(cs, {q}, t);
      std::string wrong;
      for (const auto& m : registry()) {
        if (m.tier != Tier::Float || !m.spatial() || !m.is_available()) continue;
        std::vector<std::uint8_t> st;
        m.status_batch(cs, {q}, st);
        const bool fc = st.at(0) == 1;
        const bool fault = m.contract == Contract::Necessary ? t.at(0) == 1 && !fc : (t.at(0) == 1) != fc;
        if (!fault || t.at(0) == 2) continue;
        if (!wrong.empty()) wrong += ", ";
        wrong += "`" + m.name + "`" + (st.at(0) == 2 ? " (failed)" : "");
      }
      md += "| " + name + " | " + (t.at(0) == 1 ? "FC" : t.at(0) == 0 ? "not FC" : "undecided") + " | " +
            (wrong.empty() ? "none" : wrong) + " |\n";
    }
  }
  md += "\n## Oracle cross-check\n\n";
  md += "The kernel checker (`fcv compare --check-oracles`) on the run that filled the tables above: the judge's "
        "verdicts (the sign table of `exact`) against `findints-exact`'s n-contact "
        "pencils on **every** quadruple, and against the rational reference `exact-gmp` (shares no code with the "
        "others), the per-quadruple `exact`, `findints-exact` on the four contacts alone, `quickhull` and `lp` on " +
        num(opt.oracle_sample) + " distinct quadruples spread evenly over the colex order. Any disagreement stops "
        "the report (`fcv: BUG:`); the tests and `fcv fuzz` run the same checker on whole sets with subnormal, "
        "tiny, huge and mixed exponents.\n\n";
  md += "| Test object | all quadruples: judge = `findints-exact` pencils | spread quadruples | `exact-gmp` agrees | "
        "`quickhull` agrees | `lp` agrees |\n|---|---:|---:|---:|---:|---:|\n";
  for (const auto& r : runs)
    md += "| " + r.cmp.object + " | " + num(r.batch_agree) + " | " + num(r.sample) + " | " + num(r.gmp_agree) + " | " +
          num(r.qh_agree) + " | " + num(r.lp_agree) + " |\n";
  for (const auto& x : xruns) {
    if (!x.exact.checked) continue;
    std::uint64_t agree[4] = {0, 0, 0, 0};
    for (const auto& p : x.exact.check.paths) {
      const std::uint64_t a = p.decided - p.disagreements;
      if (p.name == "findints-exact (pencils)") agree[0] = a;
      if (p.name.rfind("exact-gmp", 0) == 0) agree[1] = a;
      if (p.name == "quickhull") agree[2] = a;
      if (p.name == "lp") agree[3] = a;
    }
    md += "| " + x.exact.object + " | " + num(agree[0]) + " | " + num(x.exact.check.reference_decided) + " | " +
          num(agree[1]) + " | " + num(agree[2]) + " | " + num(agree[3]) + " |\n";
  }
  md += "\n## Tier statistics\n\n";
  md += "Which stage decided each sign of the exact runs above (docs/exact-tier.md), as s2geometry's precision "
        "tallies: the interval filter, the error-free equal-force rule, Mpzf (exact dyadic multiprecision), GMP "
        "rationals; per object, for the judge `exact` (its sign table), `findints-exact` (its pencils and flags) and "
        "the checker's runs.\n\n";
  md += "| Test object | run | interval | error-free | Mpzf | GMP |\n|---|---|---:|---:|---:|---:|\n";
  auto stage_rows = [&](const CompareResult& cmp) {
    for (const auto& [name, c] : cmp.stages) {
      if (name.rfind("exact on the float wrenches", 0) == 0) continue;
      md += "| " + cmp.object + " | " + name + " | " + num(c.interval) + " | " + num(c.error_free) + " | " +
            num(c.mpzf) + " | " + num(c.gmp) + " |\n";
    }
  };
  for (const auto& r : runs) stage_rows(r.cmp);
  for (const auto& x : xruns) stage_rows(x.exact);
  std::string md3;
  Json j3;
  if (!objects3d.empty()) {
    Report3DOptions o3;
    o3.timing = opt.timing;
    o3.progress = opt.progress;
    o3.table1_n = opt.table1_n;
    o3.spatial_sample = opt.spatial_sample;
    o3.exact = exact3d;
    report_3d(objects3d, o3, md3, j3);
    md += md3;
  }
  md += "\n## How to read this report\n\n"
        "* A fault is a quadruple on which a float method's answer differs from the exact answer on the same input "
        "doubles. `findints` is the thesis' Algorithm 1 with FINDINTS (NSC-AL) in IEEE double, as the chapter reads; "
        "`findints-corrected` takes a zero dual point's ray along −(v_x, v_y) (§4.3.2 says \"in the direction of the "
        "zero dual point\", but the negative fan runs the other way); its exact evaluation is `findints-exact`. "
        "`naive` is the thesis' §4.4.1 test in IEEE double without FMA; `naive-fma` is the same code with "
        "FMA contraction; `naive-corrected` is fcv's corrected variant (a flat cone — three coplanar wrenches — has "
        "no interior and is rejected), placed beside the faithful one, which stays as written.\n"
        "* Algorithmic faults are the paper's (or our reading's) own: they survive exact arithmetic. Input and "
        "rounding faults are numerical.\n"
        "* report.json holds every number of this page, plus example faulting quadruples (0-based indices into the "
        "object's contacts file) for reproduction with `fcv compare`.\n";

  // ---------- report.json ----------
  Json j;
  j.begin_object();
  j.field("corpus", opt.corpus_label);
  j.field("oracle", "exact");
  j.key("objects");
  j.begin_array();
  for (const auto& r : runs) {
    j.begin_object();
    j.key("compare");
    compare_json(j, r.cmp, opt.timing);
    if (opt.peer_sample) {
      j.key("peers");
      compare_json(j, r.peers, opt.timing);
    }
    j.key("oracle_check");
    j.begin_object();
    j.field("sample", r.sample);
    j.field("all_quadruples_agree", r.batch_agree);
    j.field("quickhull_agrees", r.qh_agree);
    j.field("exact_gmp_agrees", r.gmp_agree);
    j.field("lp_agrees", r.lp_agree);
    j.end_object();
    auto it = thesis().find(r.cmp.object);
    j.key("thesis");
    if (it == thesis().end()) j.null();
    else {
      const Thesis& t = it->second;
      j.begin_object();
      j.field("object", t.letter);
      j.field("grasps", static_cast<std::uint64_t>(t.grasps));
      j.field("fault_ratio_percent_nscal", t.nscal);
      j.field("fault_ratio_percent_naive", t.naive);
      j.field("fault_ratio_percent_qd", t.qd);
      j.end_object();
    }
    j.end_object();
  }
  j.end_array();
  if (!xruns.empty()) {
    j.key("exact_geometry");
    j.begin_array();
    for (const auto& x : xruns) {
      j.begin_object();
      j.field("object", x.name);
      j.key("rounded_corpus_fc");
      if (x.rounded) j.value(x.rounded->cmp.oracle_fc);
      else j.null();
      j.key("exact");
      compare_json(j, x.exact, opt.timing);
      j.key("unit_normals");
      compare_json(j, x.unit, opt.timing);
      j.end_object();
    }
    j.end_array();
  }
  if (opt.fuzz_count) {
    j.key("fuzz");
    fuzz::fuzz_json(j, fz, opt.timing);
  }
  if (fuzz3) {
    j.key("fuzz_spatial");
    fuzz::fuzz_json(j, fz3, opt.timing);
  }
  if (!objects3d.empty()) {
    j.key("spatial");
    j.raw(j3.str());
  }
  j.end_object();

  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = opt.out_dir + "/" + name;
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + path);
  };
  write("report.md", md);
  write("report.json", j.str() + "\n");
  return md;
}

}  // namespace fcv
