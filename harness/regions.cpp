// harness/regions.cpp — see regions.hpp.
#include "harness/regions.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "algo/ponce_regions.hpp"
#include "algo/ponce_theta_span.hpp"
#include "exact/ponce.hpp"
#include "float/ponce.hpp"
#include "harness/progress.hpp"
#include "model/exact_number.hpp"
#include "model/sample.hpp"
#include "oracle/projection_oracles.hpp"

namespace fcv {

using Q = mpq_class;

const std::vector<RegionAlgorithm>& region_algorithms() {
  static const std::vector<RegionAlgorithm> v = {
      {"ponce-projection-gauss", "float", "seed 004 §3.2.1 + §4.1.1, Gaussian elimination (sign rule), steps 1, 2, final; Dantzig simplex, double"},
      {"ponce-projection-gauss-corrected", "float", "the same with the cofactor combination for step 1 (fcv's correction), double"},
      {"ponce-projection-contour", "float", "seed 004 §3.2.2 + §4.1.2, contour tracking, double"},
      {"ponce-projection-gauss-exact", "exact", "Gaussian elimination over Q, CGAL's exact LP"},
      {"ponce-projection-gauss-corrected-exact", "exact", "the corrected Gaussian elimination over Q"},
      {"ponce-projection-contour-exact", "exact", "contour tracking over Q"},
      {"ponce-projection-contour-corrected", "float", "contour tracking with the cofactor combination for its support planes (fcv's correction), double"},
      {"ponce-projection-contour-corrected-exact", "exact", "the corrected contour tracking over Q"},
      {"ponce-projection-contour-perturbed", "float", "contour tracking by bases of the symbolically perturbed polytope, cofactor support planes (fcv's reading of §4.1's refinement), double"},
      {"ponce-projection-contour-perturbed-exact", "exact", "the perturbed contour tracking over Q"},
      {"cdd-block-elimination", "oracle", "cddlib dd_BlockElimination, then ray-shooting redundancy removal, over GMP rationals"},
      {"cdd-vertex-projection", "oracle", "cddlib double description over GMP rationals: P's vertices, projected, their hull"},
      {"ppl-projection", "oracle", "PPL C_Polyhedron: remove_space_dimensions, or the projection cone's rays; minimized constraints"},
      {"ponce-regions", "float", "seed 004 §3.3 LP (18 variables, (2') at the 256 box vertices, (5), (6)) on ponce-projection-gauss, Dantzig simplex"},
      {"ponce-regions-exact", "exact", "the same LP over Q on the oracles' exact projection, QSopt_ex on its dual, certified over Q"},
  };
  return v;
}

std::string pattern_text(int pattern) {
  std::string s;
  for (int i = 0; i < 4; ++i) s += (pattern >> i) & 1 ? '-' : '+';
  return s;
}

std::vector<int> parse_patterns(const std::string& s) {
  if (s == "all") {
    std::vector<int> v;
    for (int p = 0; p < 16; ++p) v.push_back(p);
    return v;
  }
  std::vector<int> v;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t e = std::min(s.find(',', pos), s.size());
    const std::string t = s.substr(pos, e - pos);
    if (t.size() != 4 || t.find_first_not_of("+-") != std::string::npos)
      throw std::invalid_argument("--pattern: '" + t + "' is not four signs (+ internal, - external) or 'all'");
    int p = 0;
    for (int i = 0; i < 4; ++i) p |= (t[static_cast<std::size_t>(i)] == '-' ? 1 : 0) << i;
    v.push_back(p);
    pos = e + 1;
  }
  return v;
}

namespace {

std::array<ponce::FaceVertices, 4> faces_of(const OffMesh& mesh, const std::array<int, 4>& f) {
  std::array<ponce::FaceVertices, 4> out;
  for (int i = 0; i < 4; ++i) {
    const int k = f[static_cast<std::size_t>(i)];
    if (k < 0 || k >= static_cast<int>(mesh.faces.size()))
      throw std::invalid_argument("--faces: face " + std::to_string(k) + " is not in " + mesh.file + " (" +
                                  std::to_string(mesh.faces.size()) + " faces, numbered from 0)");
    for (int v : mesh.faces[static_cast<std::size_t>(k)]) out[static_cast<std::size_t>(i)].push_back(mesh.vertices[static_cast<std::size_t>(v)]);
    // convex and planar, counter-clockwise seen from outside: every turn has the sign of the face normal, exactly
    const auto& fv = out[static_cast<std::size_t>(i)];
    const auto N = ponce::crs3(ponce::sub3(ponce::t3<Q>(fv[1]), ponce::t3<Q>(fv[0])),
                               ponce::sub3(ponce::t3<Q>(fv[2]), ponce::t3<Q>(fv[0])));
    for (std::size_t j = 0; j < fv.size(); ++j) {
      const auto a = ponce::t3<Q>(fv[j]), b = ponce::t3<Q>(fv[(j + 1) % fv.size()]), c = ponce::t3<Q>(fv[(j + 2) % fv.size()]);
      const auto turn = ponce::crs3(ponce::sub3(b, a), ponce::sub3(c, b));
      const auto off = ponce::sub3(a, ponce::t3<Q>(fv[0]));
      if (sgn(ponce::dot3(turn, N)) <= 0 || sgn(ponce::dot3(off, N)) != 0)
        throw std::invalid_argument("--faces: face " + std::to_string(k) + " of " + mesh.file +
                                    " is not a planar convex polygon listed counter-clockwise");
    }
  }
  return out;
}

// The centre of mass of the solid, exactly (signed tetrahedra from the origin), for (6).
std::array<Q, 3> centre_of_mass(const OffMesh& mesh) {
  Q vol = 0;
  std::array<Q, 3> c{0, 0, 0};
  for (const auto& f : mesh.faces) {
    const auto a = ponce::t3<Q>(mesh.vertices[static_cast<std::size_t>(f[0])]);
    for (std::size_t j = 1; j + 1 < f.size(); ++j) {
      const auto b = ponce::t3<Q>(mesh.vertices[static_cast<std::size_t>(f[j])]);
      const auto d = ponce::t3<Q>(mesh.vertices[static_cast<std::size_t>(f[j + 1])]);
      const Q v = ponce::dot3(a, ponce::crs3(b, d));
      vol += v;
      for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] += v * (a[static_cast<std::size_t>(k)] + b[static_cast<std::size_t>(k)] + d[static_cast<std::size_t>(k)]) / 4;
    }
  }
  for (auto& x : c) x = vol == 0 ? Q(0) : Q(x / vol);
  return c;
}

orc::Canonical canonical_set(const std::vector<ponce::Halfspace<Q>>& hs) {
  orc::Canonical c;
  for (const auto& h : hs) c.push_back(orc::canonical_row(h.a, h.b));
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  return c;
}

std::vector<double> to_double(const std::vector<Q>& v) {
  std::vector<double> d;
  for (const auto& x : v) d.push_back(x.get_d());
  return d;
}

// Missing / spurious facets of a float projection: its canonical rows (divided by the largest |a_j| in double)
// matched to the reference's within 1e-9 in every coordinate.
void float_facet_faults(const std::vector<ponce::Halfspace<double>>& f, const orc::Canonical& ref, ProjectionRow& row) {
  std::vector<std::vector<double>> mine, theirs;
  for (const auto& h : f) mine.push_back(ponce::canonical(h));
  for (const auto& r : ref) theirs.push_back(to_double(r));
  auto close = [](const std::vector<double>& a, const std::vector<double>& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(std::fabs(a[i] - b[i]) <= 1e-9)) return false;
    return true;
  };
  for (const auto& t : theirs)
    if (std::none_of(mine.begin(), mine.end(), [&](const auto& m) { return close(m, t); })) ++row.missing;
  for (const auto& m : mine)
    if (std::none_of(theirs.begin(), theirs.end(), [&](const auto& t) { return close(m, t); })) ++row.spurious;
  row.equals_reference = row.missing == 0 && row.spurious == 0;
}

void exact_facet_faults(const orc::Canonical& mine, const orc::Canonical& ref, ProjectionRow& row) {
  for (const auto& t : ref)
    if (!std::binary_search(mine.begin(), mine.end(), t)) ++row.missing;
  for (const auto& m : mine)
    if (!std::binary_search(ref.begin(), ref.end(), m)) ++row.spurious;
  row.equals_reference = row.missing == 0 && row.spurious == 0;
}

// The sample: points near the exact region (convex combinations of its vertices, scaled about their centroid by a
// factor in [0.8, 1.2]), as doubles; each taken as an exact rational.
std::vector<std::vector<double>> sample_points(const std::vector<std::vector<Q>>& verts, std::size_t k, std::uint64_t seed) {
  std::vector<std::vector<double>> out;
  if (verts.empty()) return out;
  const std::size_t dim = verts[0].size();
  std::vector<double> cen(dim, 0.0);
  for (const auto& v : verts)
    for (std::size_t j = 0; j < dim; ++j) cen[j] += v[j].get_d() / static_cast<double>(verts.size());
  SplitMix64 g(seed);
  for (std::size_t s = 0; s < k; ++s) {
    std::vector<double> p(dim, 0.0);
    double wsum = 0;
    for (int t = 0; t < 4; ++t) {
      const auto& v = verts[g.below(static_cast<std::uint32_t>(verts.size()))];
      const double w = g.unit() + 1e-3;
      wsum += w;
      for (std::size_t j = 0; j < dim; ++j) p[j] += w * v[j].get_d();
    }
    const double f = 0.8 + 0.4 * g.unit();
    for (std::size_t j = 0; j < dim; ++j) p[j] = cen[j] + f * (p[j] / wsum - cen[j]);
    out.push_back(p);
  }
  return out;
}

bool inside_exact(const orc::Canonical& facets, const std::vector<double>& p) {
  for (const auto& f : facets) {
    Q s = f.back();
    for (std::size_t j = 0; j + 1 < f.size(); ++j) s += f[j] * exact_q(p[j]);
    if (sgn(s) > 0) return false;
  }
  return true;
}

template <class T>
bool inside_own(const std::vector<ponce::Halfspace<T>>& facets, const std::vector<double>& p) {
  for (const auto& h : facets) {
    T s = h.b;
    for (std::size_t j = 0; j < h.a.size(); ++j) s = s + h.a[j] * T(p[j]);
    if (s > T(0)) return false;
  }
  return true;
}

template <class T>
void sample_faults(const std::vector<ponce::Halfspace<T>>& facets, const std::vector<std::vector<double>>& pts,
                   const std::vector<char>& truth, ProjectionRow& row) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool mine = inside_own(facets, pts[i]);
    if (mine && !truth[i]) ++row.unsafe;
    if (!mine && truth[i]) ++row.conservative;
  }
}

bool named(const RegionsOptions& opt, const std::string& name) {
  return std::find(opt.methods.begin(), opt.methods.end(), name) != opt.methods.end();
}
bool wanted(const RegionsOptions& opt, const std::string& name) { return opt.methods.empty() || named(opt, name); }

template <class T>
void copy_stats(const ponce::ProjectionResult<T>& p, ProjectionRow& row) {
  row.combinations = p.combinations;
  row.vertices = p.vertices;
  row.edges = p.edges;
  row.output = p.output.size();
  row.final_size = p.facets.size();
  row.skipped_vertices = p.skipped_vertices;
  row.edge_candidates = p.edge_candidates;
  row.max_incident = p.max_incident;
  row.projection_seconds = p.projection_seconds;
  row.total_seconds = p.total_seconds;
}

}  // namespace

namespace {

// The 256 vertices of a box (a1−, a1+, b1−, b1+, …) against the unprojected constraints (2), exactly: each vertex
// is a feasible grasp when some x₀ satisfies every row with the face parameters fixed (an exact LP in 3 variables).
void check_box(const ponce::GraspPolytope<Q>& P, const std::vector<Q>& box, RegionRow& row) {
  for (std::uint32_t v = 0; v < 256; ++v) {
    std::vector<Q> y(8);
    for (int j = 0; j < 8; ++j) y[static_cast<std::size_t>(j)] = box[static_cast<std::size_t>(2 * j + ((v >> j) & 1))];
    std::vector<ponce::Halfspace<Q>> rows;
    for (const auto& h : P.rows) {
      ponce::Halfspace<Q> r{{h.a[0], h.a[1], h.a[2]}, h.b};
      for (int j = 0; j < 8; ++j) r.b += h.a[static_cast<std::size_t>(3 + j)] * y[static_cast<std::size_t>(j)];
      rows.push_back(r);
    }
    const auto a = ex::ponce_lp_exact(rows, {Q(0), Q(0), Q(0)});
    ++row.vertices_checked;
    bool ok = a.status == ponce::LpAnswer<Q>::Optimal;
    for (const auto& r : rows) {  // the focus point is the certificate: checked row by row
      if (!ok) break;
      Q s = r.b;
      for (int d = 0; d < 3; ++d) s += r.a[static_cast<std::size_t>(d)] * a.x[static_cast<std::size_t>(d)];
      ok = sgn(s) <= 0;
    }
    if (!ok) ++row.vertices_infeasible;
  }
}

const char* lp_status(int s) { return s == 0 ? "optimal" : s == 1 ? "unbounded" : "infeasible"; }

RegionRow float_region(const std::vector<ponce::Halfspace<double>>& facets, const std::array<ponce::FaceVertices, 4>& faces,
                       const std::array<Q, 3>& gp, const ponce::GraspPolytope<Q>& Pq, const RegionsOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  RegionRow row;
  row.name = "ponce-regions";
  row.tier = "float";
  const auto lp = ponce::region_lp<double>(facets, ponce::face_frames<double>(faces), {gp[0].get_d(), gp[1].get_d(), gp[2].get_d()});
  row.box_rows = lp.box_rows;
  const auto a = flt::ponce_lp(lp.rows, ponce::region_objective<double>(opt.wu, opt.wv));
  row.solver = "dantzig";
  row.status = lp_status(static_cast<int>(a.status));
  if (a.status == ponce::LpAnswer<double>::Optimal) {
    row.value = a.value;
    std::vector<Q> box;
    for (int j = 0; j < 16; ++j) row.box[static_cast<std::size_t>(j)] = a.x[static_cast<std::size_t>(j)], box.push_back(exact_q(a.x[static_cast<std::size_t>(j)]));
    check_box(Pq, box, row);
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

RegionRow exact_region(const orc::Canonical& facets, const std::array<ponce::FaceVertices, 4>& faces,
                       const std::array<Q, 3>& gp, const ponce::GraspPolytope<Q>& Pq, const RegionsOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  RegionRow row;
  row.name = "ponce-regions-exact";
  row.tier = "exact";
  std::vector<ponce::Halfspace<Q>> hs;
  for (const auto& f : facets) hs.push_back({std::vector<Q>(f.begin(), f.end() - 1), f.back()});
  const auto lp = ponce::region_lp<Q>(hs, ponce::face_frames<Q>(faces), gp);
  row.box_rows = lp.box_rows;
  // QSopt_ex's exact simplex, its optimum certified over Q (CGAL's solver otherwise): docs/ponce.md §Independent
  // contact regions
  ex::LpFilterStats stats;
  const auto a = ex::ponce_lp_qsopt(lp.rows, ponce::region_objective<Q>(exact_q(opt.wu), exact_q(opt.wv)), &stats);
  row.solver = stats.certified ? "qsopt-certified" : "cgal";
  row.status = lp_status(static_cast<int>(a.status));
  if (a.status == ponce::LpAnswer<Q>::Optimal) {
    row.value = a.value.get_d();
    row.value_exact = rational_string(a.value);
    std::vector<Q> box(a.x.begin(), a.x.begin() + 16);
    for (int j = 0; j < 16; ++j) row.box[static_cast<std::size_t>(j)] = box[static_cast<std::size_t>(j)].get_d();
    check_box(Pq, box, row);
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

struct PatternInputs {
  std::array<ponce::FaceVertices, 4> faces;
  std::array<Q, 3> gp;
};

// The oracles that run are those in the method set (all three by default; PPL and cddlib's double description when it
// names none). The reference is the first of them that answered, in the order PPL's projection (it also gives the
// vertices of the sample), cddlib's double description (vertices too; it declines a large P), cddlib's block
// elimination (no vertices: no sample). So a run that names only the block elimination (polyhedron-18 at m = 7, 8,
// where PPL takes hours) is judged by it alone.
void run_oracles(const ponce::GraspPolytope<Q>& Pq, const RegionsOptions& opt, PatternResult& pr,
                 orc::Canonical& reference, std::vector<std::vector<Q>>& points) {
  orc::ProjectionOracle ppl, cddv, block;
  // a method set that names no oracle is judged by PPL and cddlib's double description, as the default set is
  const bool none = !named(opt, "ppl-projection") && !named(opt, "cdd-vertex-projection") && !named(opt, "cdd-block-elimination");
  const bool want_ppl = none || wanted(opt, "ppl-projection"), want_cddv = none || wanted(opt, "cdd-vertex-projection"),
             want_block = wanted(opt, "cdd-block-elimination");
  if (want_ppl) {
    if (opt.progress) std::fprintf(stderr, "fcv regions: pattern %s: ppl-projection\n", pr.pattern_text.c_str());
    ppl = orc::project_ppl(Pq);
  }
  if (want_cddv) {
    if (opt.progress) std::fprintf(stderr, "fcv regions: pattern %s: cdd-vertex-projection\n", pr.pattern_text.c_str());
    cddv = orc::project_cdd_vertices(Pq);
  }
  if (want_block) {
    if (opt.progress) std::fprintf(stderr, "fcv regions: pattern %s: cdd-block-elimination\n", pr.pattern_text.c_str());
    block = orc::project_cdd(Pq);
  }
  const std::array<std::pair<const char*, const orc::ProjectionOracle*>, 3> all = {
      {{"ppl-projection", want_ppl ? &ppl : nullptr},
       {"cdd-vertex-projection", want_cddv ? &cddv : nullptr},
       {"cdd-block-elimination", want_block ? &block : nullptr}}};
  const orc::ProjectionOracle* ref = nullptr;
  for (const auto& [name, o] : all) {
    if (!o || o->not_run) continue;
    if (!ref && o->ok) {
      ref = o;
      pr.reference_oracle = name;
    } else if (pr.reference_error.empty() && !o->ok) {
      pr.reference_error = std::string(name) + ": " + o->error;
    }
  }
  if (ref) {
    reference = ref->facets;
    pr.reference_facets = reference.size();
    pr.reference_equalities = ref->equalities;
    points = ref->points;
  } else if (pr.reference_error.empty()) {
    pr.reference_error = "no projection oracle in the method set ran";
  }
  pr.oracles_agree = ref != nullptr;
  for (const auto& [name, o] : all) {
    if (!o || o == ref) continue;
    if (o->not_run) {
      pr.not_run.push_back(name);
      continue;
    }
    pr.compared.push_back(name);
    pr.oracles_agree = pr.oracles_agree && o->ok && o->facets == ref->facets && o->equalities == ref->equalities;
  }
  pr.oracles_agree = pr.oracles_agree && !pr.compared.empty();
  for (const orc::ProjectionOracle* o : std::initializer_list<const orc::ProjectionOracle*>{&block, &cddv, &ppl}) {
    const char* name = o == &block ? "cdd-block-elimination" : o == &cddv ? "cdd-vertex-projection" : "ppl-projection";
    if (!wanted(opt, name)) continue;  // ran as a judge only: no row
    ProjectionRow row;
    row.name = name;
    row.tier = "oracle";
    row.error = o->ok ? "" : o->error;
    row.final_size = row.output = o->facets.size();
    if (o->ok) exact_facet_faults(o->facets, reference, row);
    row.total_seconds = row.projection_seconds = o->seconds;
    pr.projections.push_back(row);
  }
}

PatternResult run_pattern(const PatternInputs& in, const RegionsOptions& opt, int pattern) {
  PatternResult pr;
  pr.pattern = pattern;
  pr.pattern_text = pattern_text(pattern);
  const auto Pd = ponce::grasp_polytope<double>(in.faces, opt.mu, opt.spec, pattern);
  const auto Pq = ponce::grasp_polytope<Q>(in.faces, opt.mu, opt.spec, pattern);
  pr.rows = Pq.rows.size();
  pr.cone_rows = static_cast<std::uint64_t>(Pq.cone_rows);
  std::array<std::vector<ponce::V3<Q>>, 4> edges;
  for (int i = 0; i < 4; ++i) {
    const auto& fv = in.faces[static_cast<std::size_t>(i)];
    const ponce::P3 u = {fv[1][0] - fv[0][0], fv[1][1] - fv[0][1], fv[1][2] - fv[0][2]};
    const ponce::P3 N = ponce::cross3(u, {fv[2][0] - fv[0][0], fv[2][1] - fv[0][1], fv[2][2] - fv[0][2]});
    for (const auto& e : ponce::pyramid_in_frame({-N[0], -N[1], -N[2]}, u, opt.mu, opt.spec).edges)
      edges[static_cast<std::size_t>(i)].push_back(ponce::t3<Q>(e));
  }
  pr.theta_span = ponce::theta_span_pyramid(edges);
  orc::Canonical reference;
  std::vector<std::vector<Q>> verts;
  run_oracles(Pq, opt, pr, reference, verts);
  const auto pts = sample_points(verts, opt.sample, opt.seed);
  std::vector<char> truth;
  for (const auto& p : pts) truth.push_back(inside_exact(reference, p) ? 1 : 0);
  pr.sample_points = pts.size();
  pr.sample_inside = static_cast<std::uint64_t>(std::count(truth.begin(), truth.end(), 1));
  using A = ponce::ProjectionAlgorithm;
  std::vector<ponce::Halfspace<double>> gauss_float;
  for (const A a : {A::Gauss, A::GaussCorrected, A::Contour, A::ContourCorrected, A::ContourPerturbed}) {
    const std::string name = std::string("ponce-projection-") + ponce::projection_name(a);
    const bool need = a == A::Gauss && wanted(opt, "ponce-regions");
    if (!wanted(opt, name) && !need) continue;
    if (opt.progress) std::fprintf(stderr, "fcv regions: pattern %s: %s\n", pr.pattern_text.c_str(), name.c_str());
    const auto res = flt::ponce_projection(Pd, a);
    if (a == A::Gauss) gauss_float = res.facets;
    if (!wanted(opt, name)) continue;
    ProjectionRow row;
    row.name = name;
    row.tier = "float";
    copy_stats(res, row);
    float_facet_faults(res.facets, reference, row);
    sample_faults(res.facets, pts, truth, row);
    pr.projections.push_back(row);
  }
  for (const A a : {A::Gauss, A::GaussCorrected, A::Contour, A::ContourCorrected, A::ContourPerturbed}) {
    const std::string name = std::string("ponce-projection-") + ponce::projection_name(a) + "-exact";
    // the exact contour trackings solve C(p, 10) null vectors over Q at every vertex (170 s on the tetrahedron at
    // m = 3), or walk thousands of bases over Q (the perturbed one: 66 s at m = 5): run when named only
    const bool contour = a == A::Contour || a == A::ContourCorrected || a == A::ContourPerturbed;
    if (!(contour ? named(opt, name) : wanted(opt, name))) continue;
    if (opt.progress) std::fprintf(stderr, "fcv regions: pattern %s: %s\n", pr.pattern_text.c_str(), name.c_str());
    const auto res = ex::ponce_projection_exactly(Pq, a);
    ProjectionRow row;
    row.name = name;
    row.tier = "exact";
    copy_stats(res, row);
    exact_facet_faults(canonical_set(res.facets), reference, row);
    sample_faults(res.facets, pts, truth, row);
    pr.projections.push_back(row);
  }
  if (wanted(opt, "ponce-regions")) pr.regions.push_back(float_region(gauss_float, in.faces, in.gp, Pq, opt));
  if (wanted(opt, "ponce-regions-exact")) pr.regions.push_back(exact_region(reference, in.faces, in.gp, Pq, opt));
  return pr;
}

}  // namespace

RegionsResult run_regions(const OffMesh& mesh, const RegionsOptions& opt) {
  for (const auto& m : opt.methods)
    if (std::none_of(region_algorithms().begin(), region_algorithms().end(), [&](const RegionAlgorithm& a) { return a.name == m; }))
      throw std::invalid_argument("unknown region algorithm '" + m + "' (fcv methods lists them)");
  RegionsResult r;
  r.mesh = mesh.file;
  r.faces = opt.faces;
  r.mu = opt.mu;
  r.spec = opt.spec;
  r.sample = opt.sample;
  r.seed = opt.seed;
  const PatternInputs in{faces_of(mesh, opt.faces), centre_of_mass(mesh)};
  for (int p : opt.patterns) r.patterns.push_back(run_pattern(in, opt, p));
  return r;
}

namespace {
void projection_json(Json& j, const ProjectionRow& p, bool with_timing) {
  j.begin_object();
  j.field("name", p.name);
  j.field("tier", p.tier);
  if (!p.error.empty()) j.field("error", p.error);
  for (const auto& [k, v] : std::vector<std::pair<const char*, std::uint64_t>>{
           {"combinations", p.combinations}, {"vertices", p.vertices}, {"edges", p.edges}, {"output_size", p.output},
           {"final_size", p.final_size}, {"skipped_vertices", p.skipped_vertices},
           {"edge_candidates", p.edge_candidates}, {"max_incident_rows", p.max_incident}, {"facets_missing", p.missing},
           {"facets_spurious", p.spurious}, {"unsafe", p.unsafe}, {"conservative", p.conservative}})
    j.field(k, v);
  j.field("equals_reference", p.equals_reference);
  if (with_timing) j.field("projection_seconds", p.projection_seconds), j.field("total_seconds", p.total_seconds);
  j.end_object();
}
void region_json(Json& j, const RegionRow& g, bool with_timing) {
  j.begin_object();
  j.field("name", g.name);
  j.field("tier", g.tier);
  j.field("status", g.status);
  j.field("value", g.value);
  if (!g.value_exact.empty()) j.field("value_exact", g.value_exact);
  j.field("solver", g.solver);
  j.key("box");
  j.begin_array();
  for (double x : g.box) j.value(x);
  j.end_array();
  j.field("box_rows", g.box_rows);
  j.field("box_vertices_checked", g.vertices_checked);
  j.field("box_vertices_infeasible", g.vertices_infeasible);
  if (with_timing) j.field("seconds", g.seconds);
  j.end_object();
}
}  // namespace

void regions_json(Json& j, const RegionsResult& r, bool with_timing) {
  j.begin_object();
  j.field("mesh", r.mesh);
  j.key("faces");
  j.begin_array();
  for (int f : r.faces) j.value(f);
  j.end_array();
  j.field("mu", r.mu);
  j.field("pyramid", ponce::pyramid_label(r.spec));
  j.key("sample");
  j.begin_object();
  j.field("count", static_cast<std::uint64_t>(r.sample));
  j.field("seed", r.seed);
  j.end_object();
  j.key("patterns");
  j.begin_array();
  for (const auto& p : r.patterns) {
    j.begin_object();
    j.field("pattern", p.pattern_text);
    j.field("theta_span", p.theta_span);
    j.field("rows", p.rows);
    j.field("cone_rows", p.cone_rows);
    j.key("reference");
    j.begin_object();
    j.field("facets", p.reference_facets);
    j.field("equalities", p.reference_equalities);
    j.field("oracle", p.reference_oracle);
    for (const auto& [key, names] : {std::pair<const char*, const std::vector<std::string>*>{"compared", &p.compared},
                                     {"not_run", &p.not_run}}) {
      j.key(key);
      j.begin_array();
      for (const auto& c : *names) j.value(c);
      j.end_array();
    }
    j.field("oracles_agree", p.oracles_agree);
    if (!p.reference_error.empty()) j.field("error", p.reference_error);
    j.end_object();
    j.field("sample_points", p.sample_points);
    j.field("sample_inside", p.sample_inside);
    j.key("projections");
    j.begin_array();
    for (const auto& x : p.projections) projection_json(j, x, with_timing);
    j.end_array();
    j.key("regions");
    j.begin_array();
    for (const auto& g : p.regions) region_json(j, g, with_timing);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

// "PPL, cdd-vertex-projection", with the routes that declined: "PPL alone; cdd-vertex-projection not run"
std::string oracle_list(const PatternResult& p) {
  std::string s = p.reference_oracle == "ppl-projection" ? "PPL" : p.reference_oracle;
  for (const auto& c : p.compared) s += ", " + c;
  if (p.compared.empty()) s += " alone";
  for (const auto& c : p.not_run) s += "; " + c + " not run";
  return s;
}

std::string regions_text(const RegionsResult& r) {
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b, "%s: faces %d,%d,%d,%d, mu = %.17g, %s pyramids\n", r.mesh.c_str(), r.faces[0], r.faces[1],
                r.faces[2], r.faces[3], r.mu, ponce::pyramid_label(r.spec).c_str());
  s += b;
  for (const auto& p : r.patterns) {
    std::snprintf(b, sizeof b,
                  "pattern %s: %s, %llu rows (%llu cone rows); exact projection %llu facets%s, oracles (%s) %s; "
                  "sample %llu points, %llu inside\n",
                  p.pattern_text.c_str(), p.theta_span ? "normals theta-span" : "normals do NOT theta-span",
                  (unsigned long long)p.rows, (unsigned long long)p.cone_rows, (unsigned long long)p.reference_facets,
                  p.reference_equalities ? " (not full-dimensional)" : "", oracle_list(p).c_str(),
                  p.compared.empty() ? "not compared" : p.oracles_agree ? "agree" : "DISAGREE",
                  (unsigned long long)p.sample_points, (unsigned long long)p.sample_inside);
    s += b;
    std::snprintf(b, sizeof b, "  %-38s %-6s %8s %8s %8s %7s %6s %7s %8s %7s %7s %9s\n", "projection", "tier", "combos",
                  "vertices", "edges", "output", "final", "missing", "spurious", "unsafe", "conserv", "seconds");
    s += b;
    for (const auto& x : p.projections) {
      std::snprintf(b, sizeof b, "  %-38s %-6s %8llu %8llu %8llu %7llu %6llu %7llu %8llu %7llu %7llu %9.3f%s\n",
                    x.name.c_str(), x.tier.c_str(), (unsigned long long)x.combinations, (unsigned long long)x.vertices,
                    (unsigned long long)x.edges, (unsigned long long)x.output, (unsigned long long)x.final_size,
                    (unsigned long long)x.missing, (unsigned long long)x.spurious, (unsigned long long)x.unsafe,
                    (unsigned long long)x.conservative, x.total_seconds, x.error.empty() ? "" : ("  " + x.error).c_str());
      s += b;
    }
    for (const auto& g : p.regions) {
      std::snprintf(b, sizeof b, "  %-38s %-6s %s (%s), value %.9g, %llu box rows, box vertices infeasible %llu / %llu\n",
                    g.name.c_str(), g.tier.c_str(), g.status.c_str(), g.solver.c_str(), g.value,
                    (unsigned long long)g.box_rows, (unsigned long long)g.vertices_infeasible,
                    (unsigned long long)g.vertices_checked);
      s += b;
    }
  }
  return s;
}

}  // namespace fcv
