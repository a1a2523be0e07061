// report/compute.cpp — the planar part of `fcv report`, computed (see report_result.hpp): the methods chosen by tag,
// every corpus object through the one comparison with the kernel checker on, the hull peers on a sample, the
// exact-geometry variants and their twins, the fuzzing campaigns and the regressions' verdicts.
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "harness/embedded_corpus.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "report/report_result.hpp"

namespace fcv::report {

namespace {

// The thesis' tables show its methods in this order (NSC-AL, Naive, QD); each family's members follow the registry.
const char* const kFamilies[] = {"family:findints", "family:naive", "family:qd"};

bool planar(const Method& m) { return m.info.domain == Domain::PlanarFrictionless && m.is_available(); }
bool spatial(const Method& m) { return m.info.domain == Domain::SpatialFrictional; }

const Method* with_tag(bool (*domain)(const Method&), const std::string& tag) {
  for (const auto& m : registry())
    if (domain(m) && m.info.has_tag(tag)) return &m;
  throw std::logic_error("report: no method with the tag " + tag);
}

// Methods the report cannot run here are said once on stderr and left out.
bool usable(const Method& m, const char* where) {
  if (m.is_available()) return true;
  std::fprintf(stderr, "fcv report: %s is unavailable here (%s): left out%s\n", m.name().c_str(),
               m.why_unavailable.c_str(), where);
  return false;
}

// planar_only: the judge, the planar runs and Table 1's filters (a shard's part: the peers' availability is not
// asked, which starts their Python interpreter).
ReportMethods choose_methods(bool planar_only) {
  ReportMethods c;
  c.judge = with_tag(planar, "judge");
  c.planar.push_back(c.judge);
  auto family_of = [](const Method& m) {
    for (const char* f : kFamilies)
      if (m.info.has_tag(f)) return f;
    return static_cast<const char*>(nullptr);
  };
  for (const char* f : kFamilies)
    for (const auto& m : registry())
      if (planar(m) && m.info.has_tag("report") && m.info.has_tag(f)) c.planar.push_back(&m);
  for (const auto& m : registry())  // report methods of no thesis family: after the thesis' columns
    if (planar(m) && m.info.has_tag("report") && !family_of(m) && &m != c.judge) c.planar.push_back(&m);
  // seed 000's Table 1 (its compares are sharded too): the report's filters, and the paper's
  for (const auto& m : registry())
    if (spatial(m) && m.filter() && m.info.tier == Tier::Float && m.info.has_tag("report")) c.spatial_filters.push_back(&m);
  c.table1_filter = with_tag(spatial, "table1");
  if (planar_only) return c;
  for (const auto& m : registry())  // re-run on the peers' sample for scale: the thesis' per-quadruple tests
    if (planar(m) && m.info.tier == Tier::Float && m.info.has_tag("thesis") && !m.enumerate) c.peers.push_back(&m);
  for (const auto& m : registry())
    if (m.info.domain == Domain::PlanarFrictionless && m.info.has_tag("hull-peer") &&
        usable(m, " of the peer table"))
      c.peers.push_back(&m);
  c.spatial_peers.push_back(with_tag(spatial, "judge"));
  for (const auto& m : registry())
    if (spatial(m) && m.info.tier == Tier::Float && m.info.has_tag("peer") && usable(m, "")) c.spatial_peers.push_back(&m);
  return c;
}

CompareOptions checked_options(const ReportOptions& opt) {
  CompareOptions co;
  co.progress = opt.progress;
  // the kernel checker on the report's own run: the judge's bits (the sign table that fills the tables) against
  // findints-exact's pencils on every quadruple, and against exact-gmp, per-quadruple exact, findints-exact,
  // quickhull and lp on `oracle_sample` distinct quadruples spread over the colex order
  co.check_oracles = opt.oracle_sample > 0;
  co.check.reference_budget = opt.oracle_sample;
  co.check.per_quad_budget = opt.oracle_sample;
  co.per_contact = opt.pictures;  // the failure maps
  return co;
}

// The tier statistics' exact-gmp sample: the checker's, at most 2000 quadruples (a fixed cost per object).
std::uint64_t tier_sample(const ReportOptions& opt) { return std::min<std::uint64_t>(opt.oracle_sample, 2000); }

void throw_if_bug(const CompareResult& cmp, const std::string& object) {
  if (cmp.checked && !cmp.check.ok())
    throw std::runtime_error("BUG: exact paths disagree on " + object + ": " + cmp.check.bugs.at(0));
}

void planar_runs(const std::vector<ContactSet>& objects, ReportResult& r) {
  const ReportOptions& opt = r.opt;
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    const ContactSet& cs = objects[oi];
    if (opt.progress) std::fprintf(stderr, "fcv report: %s (%zu contacts)\n", cs.object.c_str(), cs.size());
    const CompareOptions co = checked_options(opt);
    const std::string key = "planar " + std::to_string(oi) + " " + cs.object;
    ObjectRun run{all_quadruples(r, key, cs, names_of(r.methods.planar), co), {}, {}, {}};
    throw_if_bug(run.cmp, cs.object);
    if (opt.sharded) {  // a shard runs the all-quadruple compares only (report/shards.cpp)
      r.runs.push_back(std::move(run));
      continue;
    }
    run.tiers = tier_rows(cs, tier_sample(opt));
    if (opt.peer_sample) {
      CompareOptions po = co;
      po.sample = opt.peer_sample;
      po.seed = 0xfcULL + oi;
      run.peers = compare(cs, names_of(r.methods.peers), po);
    }
    run.check = agreement(run.cmp);
    r.runs.push_back(std::move(run));
  }
}

std::string base_name(const std::string& object) {  // circle-exact -> circle
  const std::string suffix = "-exact";
  return object.size() > suffix.size() && object.compare(object.size() - suffix.size(), suffix.size(), suffix) == 0
             ? object.substr(0, object.size() - suffix.size())
             : object;
}

void exact_geometry_runs(const std::vector<ExactVariant>& exact2d, ReportResult& r) {
  for (std::size_t i = 0; i < exact2d.size(); ++i) {
    const ExactVariant& v = exact2d[i];
    const std::string index = " " + std::to_string(i) + " " + v.exact.object;
    ExactRun x;
    x.name = base_name(v.exact.object);
    if (r.opt.progress)
      std::fprintf(stderr, "fcv report: %s (exact geometry and its unit-normal twin)\n", v.exact.object.c_str());
    CompareOptions co = checked_options(r.opt);  // the exact paths on exactly degenerate data
    co.geometry = &v.exact;
    x.exact = all_quadruples(r, "exact geometry" + index, v.exact, names_of(r.methods.planar), co);
    throw_if_bug(x.exact, v.exact.object);
    x.check = agreement(x.exact);
    co.check_oracles = false;
    x.unit = all_quadruples(r, "unit twin" + index, v.unit, names_of(r.methods.planar), co);
    if (!r.opt.sharded) x.tiers = tier_rows(v.exact, tier_sample(r.opt));
    for (const auto& run : r.runs)
      if (run.cmp.object == x.name && run.cmp.n == x.exact.n) x.rounded = &run;  // other points, same count
    r.xruns.push_back(std::move(x));
  }
}

// Each embedded regression of one dim: the judge's verdict, and every float method of that domain that disagrees.
std::vector<RegressionRow> regression_rows(int dim) {
  std::vector<RegressionRow> rows;
  const Domain d = dim == 3 ? Domain::SpatialFrictional : Domain::PlanarFrictionless;
  const Method* judge = nullptr;
  for (const auto& m : registry())
    if (m.info.domain == d && m.info.has_tag("judge")) judge = &m;
  for (const auto& [name, text] : embedded_regressions()) {
    const ContactSet cs = parse_contacts(text, name);
    if (cs.dim != dim) continue;
    const std::vector<Quad> q{Quad{0, 1, 2, 3}};
    std::vector<Verdict> t;
    judge->decide(cs, q, t);
    RegressionRow row{name, t.at(0), ""};
    for (const auto& m : registry()) {
      if (m.info.tier != Tier::Float || m.info.domain != d || !m.is_available()) continue;
      std::vector<Verdict> st;
      m.decide(cs, q, st);
      const bool fc = st.at(0) == Verdict::FC, truth = t.at(0) == Verdict::FC;
      const bool fault = m.filter() ? truth && !fc : truth != fc;
      if (!fault || t.at(0) == Verdict::Undecided) continue;
      if (!row.wrong.empty()) row.wrong += ", ";
      row.wrong += "`" + m.name() + "`" + (dim == 3 && st.at(0) == Verdict::Failed ? " (failed)" : "");  // its header says so
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void fuzz_runs(const std::vector<ContactSet>& objects3d, ReportResult& r) {
  const ReportOptions& opt = r.opt;
  if (opt.fuzz_count) {
    fuzz::FuzzOptions fo;
    fo.count = opt.fuzz_count;
    fo.seed = 2026;
    fo.progress = false;
    if (opt.progress) std::fprintf(stderr, "fcv report: fuzzing, %u sets per degeneracy class\n", opt.fuzz_count);
    r.fz = fuzz::run_fuzz(fo);
    r.fuzz = true;
    r.regressions = regression_rows(2);
  }
  if (opt.fuzz_count_3d && !objects3d.empty()) {
    fuzz::FuzzOptions fo;
    fo.count = opt.fuzz_count_3d;
    fo.seed = 2026;
    fo.dim = 3;
    fo.progress = false;
    if (opt.progress)
      std::fprintf(stderr, "fcv report: spatial fuzzing, %u sets per degeneracy class\n", opt.fuzz_count_3d);
    r.fz3 = fuzz::run_fuzz(fo);
    r.fuzz3 = true;
    r.regressions3d = regression_rows(3);
  }
}

}  // namespace

CheckAgreement agreement(const CompareResult& cmp) {
  CheckAgreement a;
  if (!cmp.checked) return a;
  const OracleCheck& c = cmp.check;
  a.sample = c.reference_decided;
  for (const auto& p : c.paths) {
    if (p.name == "quickhull") a.qh_agree = p.decided - p.disagreements;
    if (p.name.rfind("exact-gmp", 0) == 0) a.gmp_agree = p.decided - p.disagreements;
    if (p.name == "lp") a.lp_agree = p.decided - p.disagreements;
    if (p.name == "findints-exact (pencils)") a.batch_agree = p.decided - p.disagreements;
  }
  return a;
}

const MethodResult* ObjectRun::m(const Method* method) const { return cmp.result_of(method); }

ReportResult compute_report(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d,
                            const ReportOptions& opt, const std::vector<ExactVariant>& exact2d,
                            const std::vector<ExactVariant>& exact3d) {
  ReportResult r;
  r.opt = opt;
  r.methods = choose_methods(true);
  if (!opt.merge.empty()) read_merged(r, objects, exact2d, objects3d);  // (before the peers' availability: fails fast)
  if (!opt.sharded) r.methods = choose_methods(false);
  r.objects = objects.size();
  r.objects3d = objects3d.size();
  r.runs.reserve(objects.size());  // ExactRun points into it
  planar_runs(objects, r);
  exact_geometry_runs(exact2d, r);
  if (opt.sharded) {  // a shard's part ends with seed 000's Table 1 on its quadruples (report/shards.cpp)
    table1_runs(objects3d, r);
    return r;
  }
  fuzz_runs(objects3d, r);
  if (!objects3d.empty()) compute_spatial(objects3d, exact3d, r);
  external_runs(objects, objects3d, r);
  sweep_runs(objects, objects3d, r);
  ponce_runs(objects, objects3d, r);
  return r;
}

}  // namespace fcv::report
