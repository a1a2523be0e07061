// tests/test_ponce_regions.cpp — seed 004 §3.2–§3.3 (docs/ponce.md §Projection, §Independent contact regions) on the
// tetrahedron with 3-sided pyramids: the PPL projection checked both ways by exact LPs of fcv's own (every vertex of
// the polytope projects inside it; every vertex of it lifts to a feasible x₀), the faithful Gaussian elimination's
// missing facets exactly (algorithmic) and in double, and the regions' boxes against
// the unprojected constraints (2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <string>

#include "exact/ponce.hpp"
#include "float/ponce.hpp"
#include "harness/regions.hpp"
#include "model/contacts_io.hpp"
#include "model/off_mesh.hpp"
#include "model/sample.hpp"
#include "oracle/projection_oracles.hpp"

namespace fcv {
namespace {

using Q = mpq_class;

OffMesh tetrahedron() { return read_off_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/meshes/tetrahedron.off"); }

// rationals k/1000, k in −1000…1000, from a fixed 64-bit LCG: objectives for the LP tests
struct RationalStream {
  std::uint64_t state;
  Q next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    Q q(static_cast<long>((state >> 33) % 2001) - 1000, 1000);
    q.canonicalize();
    return q;
  }
};

// the facets of the PPL reference projection as half-spaces
std::vector<ponce::Halfspace<Q>> ppl_facets(const ponce::GraspPolytope<Q>& P) {
  const auto ppl = orc::project_ppl(P);
  EXPECT_TRUE(ppl.ok);
  std::vector<ponce::Halfspace<Q>> facets;
  for (const auto& f : ppl.facets) facets.push_back({std::vector<Q>(f.begin(), f.end() - 1), f.back()});
  return facets;
}

std::array<ponce::FaceVertices, 4> faces(const OffMesh& m) {
  std::array<ponce::FaceVertices, 4> f;
  for (int i = 0; i < 4; ++i)
    for (int v : m.faces[static_cast<std::size_t>(i)]) f[static_cast<std::size_t>(i)].push_back(m.vertices[static_cast<std::size_t>(v)]);
  return f;
}

TEST(PonceProjection, LinkingPplLeavesTheRoundingModeToNearest) {
  // PPL's automatic initialisation would set the process's rounding mode at start-up (oracle/projection_ppl.cpp)
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  const auto P = ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.2, ponce::PyramidSpec{3, false, false}, 0);
  EXPECT_TRUE(orc::project_ppl(P).ok);
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  volatile double third = 1.0 / 3.0;  // round-to-nearest: 0x1.5555555555555p-2
  EXPECT_EQ(third, 0x1.5555555555555p-2);
}

TEST(PonceProjection, PplProjectionIsTheProjectionByExactLps) {
  const ponce::PyramidSpec spec{3, false, false};
  const auto P = ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.17632698070846498, spec, 0);
  const orc::ProjectionOracle ppl = orc::project_ppl(P);
  ASSERT_TRUE(ppl.ok) << ppl.error;
  ASSERT_GT(ppl.facets.size(), 8u);
  ASSERT_EQ(ppl.equalities, 0u);
  // every vertex of P (an exact LP with a pseudo-random objective) projects into PPL's region
  SplitMix64 g(4);
  for (int t = 0; t < 40; ++t) {
    std::vector<Q> c;
    for (int j = 0; j < 11; ++j) c.push_back(Q(static_cast<long>(g.below(2001)) - 1000));
    const auto a = ex::ponce_lp_exact(P.rows, c);
    ASSERT_EQ(a.status, ponce::LpAnswer<Q>::Optimal);
    for (const auto& f : ppl.facets) {
      Q s = f.back();
      for (int j = 0; j < 8; ++j) s += f[static_cast<std::size_t>(j)] * a.x[static_cast<std::size_t>(3 + j)];
      EXPECT_LE(sgn(s), 0) << "vertex " << t;
    }
  }
  // every vertex of PPL's region lifts: some x₀ satisfies (2) with the face parameters fixed
  ASSERT_GT(ppl.points.size(), 8u);
  for (const auto& y : ppl.points) {
    std::vector<ponce::Halfspace<Q>> rows;
    for (const auto& h : P.rows) {
      ponce::Halfspace<Q> r{{h.a[0], h.a[1], h.a[2]}, h.b};
      for (int j = 0; j < 8; ++j) r.b += h.a[static_cast<std::size_t>(3 + j)] * y[static_cast<std::size_t>(j)];
      rows.push_back(r);
    }
    EXPECT_EQ(ex::ponce_lp_exact(rows, {Q(0), Q(0), Q(0)}).status, ponce::LpAnswer<Q>::Optimal);
  }
}

TEST(PonceProjection, FaithfulGaussianEliminationMissesFacetsInDoubleAndExactly) {
  RegionsOptions o;
  o.spec = {3, false, false};
  o.methods = {"ponce-projection-gauss", "ponce-projection-gauss-exact", "ponce-projection-gauss-corrected",
               "ppl-projection", "cdd-vertex-projection"};
  o.sample = 400;
  const RegionsResult r = run_regions(tetrahedron(), o);
  ASSERT_EQ(r.patterns.size(), 1u);
  const auto& p = r.patterns[0];
  EXPECT_TRUE(p.theta_span);
  const ProjectionRow *fl = nullptr, *ex = nullptr, *co = nullptr, *ppl = nullptr;
  for (const auto& x : p.projections) {
    if (x.name == "ponce-projection-gauss") fl = &x;
    if (x.name == "ponce-projection-gauss-exact") ex = &x;
    if (x.name == "ponce-projection-gauss-corrected") co = &x;
    if (x.name == "ppl-projection") ppl = &x;
  }
  ASSERT_TRUE(fl && ex && co && ppl);
  EXPECT_TRUE(ppl->equals_reference);
  EXPECT_EQ(p.reference_oracle, "ppl-projection");
  EXPECT_EQ(p.compared, std::vector<std::string>{"cdd-vertex-projection"});  // the tetrahedron's P: 12 vertices
  EXPECT_TRUE(p.not_run.empty());
  EXPECT_TRUE(p.oracles_agree);
  // the sign rule of step 1 drops candidates (two rows of each sign): facets missing in the exact evaluation too
  // (algorithmic); double loses more: step 2's maxima of touching candidates come out slightly negative (rounding)
  EXPECT_GT(ex->missing, 0u);
  EXPECT_GE(fl->missing, ex->missing);
  EXPECT_LE(fl->output, ex->output);
  // the cofactor combination finds more of them
  EXPECT_LT(co->missing, fl->missing);
  EXPECT_GT(p.sample_inside, 0u);
}

// The faithful contour tracking inherits the sign rule for its support planes and misses facets; the corrected one
// (cofactor combinations) misses none and has no unsafe point, in double, on the tetrahedron and on polyhedron-18.
TEST(PonceProjection, CorrectedContourTrackingMissesNoFacet) {
  const OffMesh poly = read_off_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/meshes/polyhedron-18.off");
  for (const bool tet : {true, false}) {
    RegionsOptions o;
    o.spec = {3, false, false};
    if (!tet) o.faces = {6, 9, 13, 16};
    o.methods = {"ponce-projection-contour", "ponce-projection-contour-corrected", "ppl-projection"};
    o.sample = 200;
    const RegionsResult r = run_regions(tet ? tetrahedron() : poly, o);
    const auto& p = r.patterns.at(0);
    const ProjectionRow *faithful = nullptr, *corrected = nullptr;
    for (const auto& x : p.projections) {
      if (x.name == "ponce-projection-contour") faithful = &x;
      if (x.name == "ponce-projection-contour-corrected") corrected = &x;
    }
    ASSERT_TRUE(faithful && corrected) << tet;
    EXPECT_EQ(p.reference_facets, 93u) << tet;
    EXPECT_GT(faithful->missing, 40u) << tet;
    EXPECT_GT(faithful->unsafe, 0u) << tet;
    EXPECT_EQ(corrected->missing, 0u) << tet;
    EXPECT_EQ(corrected->unsafe, 0u) << tet;
    EXPECT_LE(corrected->spurious, 2u) << tet;  // near-duplicate planes in double
  }
}

std::vector<std::vector<Q>> canonical_of(const std::vector<ponce::Halfspace<Q>>& hs) {
  std::vector<std::vector<Q>> c;
  for (const auto& h : hs) c.push_back(orc::canonical_row(h.a, h.b));
  std::sort(c.begin(), c.end());
  return c;
}

// fcv's exact projection (the cofactor elimination over Q, its final step by Clarkson's method) gives the canonical
// facet sets of both oracles — PPL and cddlib's double description — over pyramid sizes, readings and patterns of
// the tetrahedron (a symmetric object: its centre lies on planes of symmetry, where rays tie).
TEST(PonceProjection, ExactProjectionEqualsBothOracles) {
  struct Case {
    OffMesh mesh;
    std::array<int, 4> f;
    ponce::PyramidSpec spec;
    int pattern;
  };
  const OffMesh tet = tetrahedron();
  const std::vector<Case> cases = {{tet, {0, 1, 2, 3}, {3, false, false}, 0},  {tet, {0, 1, 2, 3}, {4, false, false}, 0},
                                   {tet, {0, 1, 2, 3}, {5, false, false}, 0},  {tet, {0, 1, 2, 3}, {4, true, false}, 0},
                                   {tet, {0, 1, 2, 3}, {4, false, true}, 0},   {tet, {0, 1, 2, 3}, {3, false, false}, 5},
                                   {tet, {0, 1, 2, 3}, {3, false, false}, 15}, {tet, {0, 1, 2, 3}, {6, false, false}, 0}};
  int full = 0;
  for (const auto& c : cases) {
    std::array<ponce::FaceVertices, 4> fv;
    for (int i = 0; i < 4; ++i)
      for (int v : c.mesh.faces[static_cast<std::size_t>(c.f[static_cast<std::size_t>(i)])])
        fv[static_cast<std::size_t>(i)].push_back(c.mesh.vertices[static_cast<std::size_t>(v)]);
    const auto P = ponce::grasp_polytope<Q>(fv, 0.17632698070846498, c.spec, c.pattern);
    const auto ppl = orc::project_ppl(P);
    const auto dd = orc::project_cdd_vertices(P);
    if (!ppl.ok) {  // an empty projection (no concurrent grasp with this pattern): both oracles say so
      EXPECT_EQ(ppl.error, "the projection is empty");
      EXPECT_EQ(dd.error, ppl.error);
      continue;
    }
    ASSERT_TRUE(dd.ok) << dd.error;
    EXPECT_EQ(ppl.facets, dd.facets) << "m = " << c.spec.m;
    EXPECT_EQ(ppl.equalities, dd.equalities);
    if (ppl.equalities != 0 || ppl.facets.empty()) continue;  // a flat or empty projection: no facet set to match
    ++full;
    const auto ours = ex::ponce_projection_exactly(P, ponce::ProjectionAlgorithm::GaussCorrected);
    EXPECT_EQ(canonical_of(ours.facets), ppl.facets) << "m = " << c.spec.m << " pattern " << c.pattern;
  }
  EXPECT_GE(full, 6);
}

// PPL's two routes (its own projection through P's generators; the extreme rays of the projection cone) give the
// same canonical facet set, and the same empty projection.
TEST(PonceProjection, PplRoutesGiveTheSameProjection) {
  int compared = 0;
  for (const auto& [m, pattern] : std::vector<std::pair<int, int>>{{3, 0}, {4, 0}, {3, 5}, {3, 15}}) {
    const auto P = ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.17632698070846498, ponce::PyramidSpec{m, false, false}, pattern);
    const auto v = orc::project_ppl(P, orc::PplRoute::Vertices);
    const auto c = orc::project_ppl(P, orc::PplRoute::ProjectionCone);
    EXPECT_EQ(v.route, "vertices");
    EXPECT_EQ(c.route, "projection cone");
    EXPECT_EQ(v.ok, c.ok) << "m = " << m << " pattern " << pattern;
    EXPECT_EQ(v.error, c.error);
    EXPECT_EQ(v.facets, c.facets) << "m = " << m << " pattern " << pattern;
    EXPECT_EQ(v.equalities, c.equalities);
    compared += v.ok && !v.facets.empty() ? 1 : 0;
  }
  EXPECT_GE(compared, 2);
}

std::array<ponce::FaceVertices, 4> polyhedron18_faces() {
  const OffMesh poly = read_off_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/meshes/polyhedron-18.off");
  std::array<ponce::FaceVertices, 4> fv;
  const std::array<int, 4> f = {6, 9, 13, 16};
  for (int i = 0; i < 4; ++i)
    for (int v : poly.faces[static_cast<std::size_t>(f[static_cast<std::size_t>(i)])])
      fv[static_cast<std::size_t>(i)].push_back(poly.vertices[static_cast<std::size_t>(v)]);
  return fv;
}

// polyhedron-18 (faces 6, 9, 13, 16; its P has thousands of vertices): PPL takes the projection-cone route,
// cddlib's double description declines, and cddlib's block elimination and fcv's exact projection give PPL's set
// (m = 3); at m = 4 (24 s for PPL, 44 s for the block elimination) the block elimination checks fcv's set.
TEST(PonceProjection, Polyhedron18ExactProjectionEqualsBothOracles) {
  const auto fv = polyhedron18_faces();
  const auto P = ponce::grasp_polytope<Q>(fv, 0.17632698070846498, ponce::PyramidSpec{3, false, false}, 0);
  const auto ppl = orc::project_ppl(P);
  ASSERT_TRUE(ppl.ok) << ppl.error;
  EXPECT_EQ(ppl.route, "projection cone");
  EXPECT_EQ(ppl.equalities, 0u);
  const auto dd = orc::project_cdd_vertices(P);
  EXPECT_TRUE(dd.not_run);
  EXPECT_FALSE(dd.ok);
  const auto block = orc::project_cdd(P);
  ASSERT_TRUE(block.ok) << block.error;
  EXPECT_EQ(block.facets, ppl.facets);
  const auto ours = ex::ponce_projection_exactly(P, ponce::ProjectionAlgorithm::GaussCorrected);
  EXPECT_EQ(canonical_of(ours.facets), ppl.facets);
  EXPECT_FALSE(ppl.facets.empty());

  const auto P4 = ponce::grasp_polytope<Q>(fv, 0.17632698070846498, ponce::PyramidSpec{4, false, false}, 0);
  const auto block4 = orc::project_cdd(P4);
  ASSERT_TRUE(block4.ok) << block4.error;
  EXPECT_EQ(block4.facets.size(), 152u);
  EXPECT_EQ(canonical_of(ex::ponce_projection_exactly(P4, ponce::ProjectionAlgorithm::GaussCorrected).facets), block4.facets);
}

// Clarkson's final step decides the same predicate as §4.1.1's (each candidate against all the others, CGAL's exact
// LP): the same facets, in the same order, on the faithful elimination's candidates and on the corrected ones.
TEST(PonceProjection, ClarksonFinalStepEqualsTheOneLpPerCandidateStep) {
  const auto P = ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.17632698070846498, ponce::PyramidSpec{3, false, false}, 0);
  for (const bool corrected : {false, true}) {
    std::vector<ponce::Halfspace<Q>> cand;
    const ponce::LpSolve<Q> lp = [](const std::vector<ponce::Halfspace<Q>>& r, const std::vector<Q>& c) {
      return ex::ponce_lp_filtered(r, c);
    };
    const ponce::FinalStep<Q> keep = [&](const std::vector<ponce::Halfspace<Q>>& c) {
      cand = c;
      return c;
    };
    (void)ponce::project_gaussian<Q>(P, corrected, lp, lp, keep);
    ASSERT_GT(cand.size(), 20u);
    ex::IrredundantStats st;
    const auto fast = ex::irredundant_exactly(cand, &st);
    const auto slow = ponce::irredundant<Q>(cand, [](const std::vector<ponce::Halfspace<Q>>& r, const std::vector<Q>& c) {
      return ex::ponce_lp_exact(r, c, true);
    });
    ASSERT_EQ(fast.size(), slow.size()) << corrected;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].a, slow[i].a);
      EXPECT_EQ(fast[i].b, slow[i].b);
    }
    EXPECT_EQ(st.facets, fast.size());
    EXPECT_GT(st.rays, 0u);
  }
}

// The filtered LP (GLPK's basis certified over Q) gives CGAL's optimum value on every objective, over P (11
// variables) and over the projection's facets (8 variables); and the stats show the certificate path was taken.
TEST(PonceProjection, FilteredLpEqualsTheExactLp) {
  const auto P = ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.17632698070846498, ponce::PyramidSpec{4, false, false}, 0);
  const auto facets = ppl_facets(P);
  ex::LpFilterStats st;
  RationalStream rs{12345};
  auto next = [&] { return rs.next(); };
  for (int t = 0; t < 60; ++t) {
    const bool over_p = t % 2 == 0;
    const auto& rows = over_p ? P.rows : facets;
    std::vector<Q> c(over_p ? 11 : 8);
    for (std::size_t j = over_p ? 3 : 0; j < c.size(); ++j) c[j] = next();  // x₀ is unbounded in P's cone
    const auto a = ex::ponce_lp_filtered(rows, c, &st);
    const auto b = ex::ponce_lp_exact(rows, c, true);  // Bland: the default pricing stalls on these degenerate programs
    ASSERT_EQ(a.status, b.status) << t;
    if (a.status == ponce::LpAnswer<Q>::Optimal) {
      EXPECT_EQ(a.value, b.value) << t;
    }
  }
  EXPECT_GT(st.certified, 30u);
}

// QSopt_ex's exact simplex (in a child process) gives CGAL's optimum on the same objectives, its answers carry the
// certificate, infeasible and unbounded programs reach CGAL, and the parent's numbers and rounding mode survive.
TEST(PonceProjection, QsoptLpEqualsTheExactLp) {
  const auto facets = ppl_facets(
      ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.17632698070846498, ponce::PyramidSpec{3, false, false}, 0));
  ASSERT_FALSE(facets.empty());
  ex::LpFilterStats st;
  RationalStream rs{777};
  for (int t = 0; t < 12; ++t) {
    std::vector<Q> c(8);
    for (auto& x : c) x = rs.next();
    const auto a = ex::ponce_lp_qsopt(facets, c, &st);
    const auto b = ex::ponce_lp_exact(facets, c, true);
    ASSERT_EQ(a.status, b.status) << t;
    ASSERT_EQ(a.status, ponce::LpAnswer<Q>::Optimal) << t;
    EXPECT_EQ(a.value, b.value) << t;
  }
  EXPECT_EQ(st.certified, 12u);
  EXPECT_EQ(st.fallbacks, 0u);
  // x ≤ 1 and −x ≤ −2: infeasible; max x over x ≥ 0: unbounded. Both are CGAL's to decide.
  const std::vector<ponce::Halfspace<Q>> empty{{{Q(1)}, Q(-1)}, {{Q(-1)}, Q(2)}}, open{{{Q(-1)}, Q(0)}};
  EXPECT_EQ(ex::ponce_lp_qsopt(empty, {Q(1)}, &st).status, ponce::LpAnswer<Q>::Infeasible);
  EXPECT_EQ(ex::ponce_lp_qsopt(open, {Q(1)}, &st).status, ponce::LpAnswer<Q>::Unbounded);
  EXPECT_EQ(st.fallbacks, 2u);
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  Q big(1);
  for (int i = 0; i < 200; ++i) big *= Q(3, 2);  // the parent's GMP allocator still works
  EXPECT_GT(big, Q(1));
}

// The certificate rejects what is not a proof: max x + y over x ≤ 1, y ≤ 2, x + y ≤ 5/2 is 5/2, at (1, 3/2) with
// y = (0, 0, 1); a point outside a row, a negative multiplier, a combination other than c, a gap between the
// objectives, or a missing multiplier each fail.
TEST(PonceProjection, LpCertificateRejectsWhatIsNotAProof) {
  const std::vector<ponce::Halfspace<Q>> rows{{{Q(1), Q(0)}, Q(-1)}, {{Q(0), Q(1)}, Q(-2)}, {{Q(1), Q(1)}, Q(-5, 2)}};
  const std::vector<Q> c{Q(1), Q(1)};
  EXPECT_TRUE(ex::ponce_lp_certified(rows, c, {Q(1), Q(3, 2)}, {Q(0), Q(0), Q(1)}));
  EXPECT_TRUE(ex::ponce_lp_certified(rows, c, {Q(1, 2), Q(2)}, {Q(0), Q(0), Q(1)}));  // another optimum
  EXPECT_FALSE(ex::ponce_lp_certified(rows, c, {Q(1), Q(2)}, {Q(0), Q(0), Q(1)}));      // x + y = 3 > 5/2
  EXPECT_FALSE(ex::ponce_lp_certified(rows, c, {Q(1, 2), Q(3, 2)}, {Q(0), Q(0), Q(1)}));  // feasible, not optimal
  EXPECT_FALSE(ex::ponce_lp_certified(rows, c, {Q(1), Q(3, 2)}, {Q(1), Q(1), Q(0)}));  // weaker bound 3
  // max x over x ≤ 1, 2x ≤ 2: y = (3, −1) gives c and the optimum 1, and only its sign is wrong
  const std::vector<ponce::Halfspace<Q>> twice{{{Q(1)}, Q(-1)}, {{Q(2)}, Q(-2)}};
  EXPECT_TRUE(ex::ponce_lp_certified(twice, {Q(1)}, {Q(1)}, {Q(1), Q(0)}));
  EXPECT_FALSE(ex::ponce_lp_certified(twice, {Q(1)}, {Q(1)}, {Q(3), Q(-1)}));  // y < 0
  EXPECT_FALSE(ex::ponce_lp_certified(rows, c, {Q(1), Q(3, 2)}, {Q(0), Q(0), Q(2)}));   // 2(x + y) is not c
  EXPECT_FALSE(ex::ponce_lp_certified(rows, c, {Q(1), Q(3, 2)}, {Q(0), Q(1)}));         // one multiplier per row
}

TEST(PonceRegions, ExactBoxIsInsideTheUnprojectedPolytope) {
  RegionsOptions o;
  o.spec = {3, false, false};
  o.methods = {"ponce-regions-exact", "ponce-regions"};
  o.sample = 10;
  const RegionsResult r = run_regions(tetrahedron(), o);
  const auto& regs = r.patterns.at(0).regions;
  ASSERT_EQ(regs.size(), 2u);
  for (const auto& g : regs) {
    EXPECT_EQ(g.status, "optimal") << g.name;
    EXPECT_EQ(g.vertices_checked, 256u) << g.name;
    EXPECT_GT(g.value, 0.0) << g.name;
  }
  const RegionRow& fl = regs[0].name == "ponce-regions" ? regs[0] : regs[1];
  const RegionRow& exr = regs[0].name == "ponce-regions" ? regs[1] : regs[0];
  EXPECT_EQ(exr.vertices_infeasible, 0u);
  // the float LP runs on the faithful projection, which misses facets: its box leaves the polytope
  EXPECT_GT(fl.vertices_infeasible, 0u);
}

// The perturbed contour tracking walks the bases of the symbolically perturbed polytope, so it passes the degenerate
// vertices where the printed tracking stops (the tetrahedron at m >= 5: more than 20 tight rows): over Q it gives
// PPL's facet set; in double it misses no facet on the tetrahedron up to m = 6 and on polyhedron-18 at m = 3.
TEST(PonceProjection, PerturbedContourTrackingPassesDegenerateVertices) {
  for (int m : {3, 4}) {
    const auto P = ponce::grasp_polytope<Q>(faces(tetrahedron()), 0.17632698070846498, ponce::PyramidSpec{m, false, false}, 0);
    const auto ppl = orc::project_ppl(P);
    ASSERT_TRUE(ppl.ok) << ppl.error;
    const auto ours = ex::ponce_projection_exactly(P, ponce::ProjectionAlgorithm::ContourPerturbed);
    EXPECT_EQ(canonical_of(ours.facets), ppl.facets) << "m = " << m;
    EXPECT_EQ(ours.skipped_vertices, 0u);
    EXPECT_GT(ours.vertices, 12u) << "m = " << m;  // bases: more than the polytope's 12 vertices
  }
  RegionsOptions o;
  o.methods = {"ponce-projection-contour", "ponce-projection-contour-perturbed", "ppl-projection"};
  o.sample = 200;
  for (int m : {5, 6}) {
    o.spec = {m, false, false};
    const PatternResult p = run_regions(tetrahedron(), o).patterns.at(0);
    const ProjectionRow *printed = nullptr, *perturbed = nullptr;
    for (const auto& x : p.projections) {
      if (x.name == "ponce-projection-contour") printed = &x;
      if (x.name == "ponce-projection-contour-perturbed") perturbed = &x;
    }
    ASSERT_TRUE(printed && perturbed);
    EXPECT_EQ(printed->vertices, 1u) << "m = " << m;  // the printed tracking stops at its first vertex
    EXPECT_EQ(printed->missing, p.reference_facets);
    EXPECT_EQ(perturbed->missing, 0u) << "m = " << m;
    EXPECT_EQ(perturbed->unsafe, 0u) << "m = " << m;
  }
  o.spec = {3, false, false};
  o.faces = {6, 9, 13, 16};
  const PatternResult p18 =
      run_regions(read_off_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/meshes/polyhedron-18.off"), o).patterns.at(0);
  for (const auto& x : p18.projections)
    if (x.name == "ponce-projection-contour-perturbed") {
      EXPECT_EQ(x.missing + x.spurious + x.unsafe, 0u);
      EXPECT_GT(x.vertices, 1000u);
    }
  EXPECT_EQ(p18.projections.size(), 3u);
}

// The oracles run by the method set: named alone, cddlib's block elimination is the reference (no vertices, so no
// sample) and judges fcv's exact projection; a set that names no oracle is judged by PPL and cddlib's double
// description; the exact regions LP says whose answer it is.
TEST(PonceRegions, TheMethodSetChoosesTheOracles) {
  RegionsOptions o;
  o.spec = {3, false, false};
  o.sample = 50;
  o.methods = {"cdd-block-elimination", "ponce-projection-gauss-corrected-exact", "ponce-projection-gauss"};
  const PatternResult block = run_regions(tetrahedron(), o).patterns.at(0);
  EXPECT_EQ(block.reference_oracle, "cdd-block-elimination");
  EXPECT_TRUE(block.compared.empty());
  EXPECT_FALSE(block.oracles_agree);  // nothing to agree with
  EXPECT_EQ(block.sample_points, 0u);
  EXPECT_EQ(block.reference_facets, 93u);
  ASSERT_EQ(block.projections.size(), 3u);
  for (const auto& x : block.projections) {
    EXPECT_EQ(x.unsafe + x.conservative, 0u) << x.name;  // nothing sampled
    if (x.name == "ponce-projection-gauss-corrected-exact") {
      EXPECT_EQ(x.missing + x.spurious, 0u);
    }
    if (x.name == "ponce-projection-gauss") {
      EXPECT_GT(x.missing, 0u);  // judged by the block elimination's set
    }
  }

  o.methods = {"ponce-projection-gauss", "ponce-regions-exact"};
  const PatternResult none = run_regions(tetrahedron(), o).patterns.at(0);
  EXPECT_EQ(none.reference_oracle, "ppl-projection");
  EXPECT_EQ(none.compared, std::vector<std::string>{"cdd-vertex-projection"});
  EXPECT_TRUE(none.oracles_agree);
  EXPECT_EQ(none.reference_facets, 93u);
  EXPECT_EQ(none.sample_points, 50u);
  ASSERT_EQ(none.projections.size(), 1u);  // the judges have no rows of their own
  ASSERT_EQ(none.regions.size(), 1u);
  EXPECT_EQ(none.regions[0].solver, "qsopt-certified");
  EXPECT_EQ(none.regions[0].vertices_infeasible, 0u);
}

TEST(OffMesh, BadInputIsOneLineWithItsLine) {
  EXPECT_THROW(parse_off("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n", "m.off"), InputError);
  try {
    parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "m.off");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(e.message().find("out of range"), std::string::npos);
  }
  const OffMesh m = parse_off("OFF\n# c\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "m.off");
  EXPECT_EQ(m.faces.size(), 1u);
}

}  // namespace
}  // namespace fcv
