// bench/bench_ponce.cpp — printed, never asserted. Seed 004's three speed ratios (issue "seed 004 in three tiers";
// docs/ponce.md §Benchmarks), each against a baseline measured in the same run, one thread:
//   1. the exact projection (`ponce-projection-gauss-corrected-exact`: fcv's cofactor elimination over Q, the final
//      step by Clarkson's method) vs cddlib's exact block elimination (dd_BlockElimination over GMP, then
//      dd_RedundantRowsViaShooting, oracle/projection_cdd.cpp) on the same system — goal ≤ 1×; cddlib's double description beside it;
//   2. the float contour tracking vs the float Gaussian elimination (faithful, double) — the paper reports 2× to 34×;
//      2b. the same with the perturbed contour tracking (fcv's reading, which passes the degenerate vertices, m = 3…M);
//   3. the exact concurrent-grasp test (`ponce-concurrent-open-exact`) per grasp vs `complete` per grasp, on the
//      same sampled grasps of the 3D corpus.
//   usage: fcv_bench_ponce [--m-max M] [--block-m-max B] [--grasps K]
//     (projections for m = 3…M, default 8; the block elimination for m ≤ B, default 4 (4 s at m = 3, 20 s at m = 4);
//      K grasps per solid, default 200)
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "exact/ponce.hpp"
#include "float/ponce.hpp"
#include "harness/compare.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/registry.hpp"
#include "model/grasp_polytope.hpp"
#include "model/off_mesh.hpp"
#include "oracle/complete.hpp"
#include "oracle/projection_oracles.hpp"
#include "support/clock.hpp"

using namespace fcv;

namespace {

std::array<ponce::FaceVertices, 4> tetrahedron_faces() {
  OffMesh tet;
  for (const auto& f : embedded_corpus())
    if (std::string(f.name) == "corpus/3d/meshes/tetrahedron.off") tet = parse_off(std::string_view(f.data, f.size), f.name);
  std::array<ponce::FaceVertices, 4> faces;
  for (int i = 0; i < 4; ++i)
    for (const int v : tet.faces.at(static_cast<std::size_t>(i))) faces[static_cast<std::size_t>(i)].push_back(tet.vertices.at(static_cast<std::size_t>(v)));
  return faces;
}

}  // namespace

int main(int argc, char** argv) {
  int m_max = 8, block_max = 4;
  std::uint64_t per = 200;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--m-max") && i + 1 < argc) m_max = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--block-m-max") && i + 1 < argc) block_max = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--grasps") && i + 1 < argc) per = std::strtoull(argv[++i], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: fcv_bench_ponce [--m-max M] [--block-m-max B] [--grasps K]\n");
      return 2;
    }
  }
  const auto faces = tetrahedron_faces();
  const double mu = 0.17632698070846498;  // tan 10°
  std::printf("1. exact projection vs cddlib, tetrahedron faces 0-3, inscribed m-pyramids, pattern ++++ (seconds)\n");
  std::printf("%3s %7s %12s %12s %12s %12s %10s %10s\n", "m", "facets", "fcv exact", "cdd block", "cdd dd", "PPL",
              "vs block", "vs dd");
  for (int m = 3; m <= m_max; ++m) {
    const auto P = ponce::grasp_polytope<mpq_class>(faces, mu, {m, false, false}, 0);
    double t0 = now_s();
    const auto ours = ex::ponce_projection_exactly(P, ponce::ProjectionAlgorithm::GaussCorrected);
    const double t_ours = now_s() - t0;
    t0 = now_s();
    const auto dd = orc::project_cdd_vertices(P);
    const double t_dd = now_s() - t0;
    t0 = now_s();
    const auto ppl = orc::project_ppl(P);
    const double t_ppl = now_s() - t0;
    double t_block = -1;
    if (m <= block_max) {
      t0 = now_s();
      const auto block = orc::project_cdd(P);
      t_block = now_s() - t0;
      if (!block.ok || block.facets != dd.facets) std::printf("   (cdd block elimination and double description DISAGREE)\n");
    }
    std::vector<std::vector<mpq_class>> mine;
    for (const auto& h : ours.facets) mine.push_back(orc::canonical_row(h.a, h.b));
    std::sort(mine.begin(), mine.end());
    const bool same = mine == dd.facets && (!ppl.ok || mine == ppl.facets);
    char blk[32] = "-", rb[32] = "-";
    if (t_block >= 0) {
      std::snprintf(blk, sizeof blk, "%.3f", t_block);
      std::snprintf(rb, sizeof rb, "%.4fx", t_ours / t_block);
    }
    std::printf("%3d %7zu %12.3f %12s %12.3f %12.3f %10s %9.2fx%s\n", m, mine.size(), t_ours, blk, t_dd, t_ppl, rb,
                t_ours / t_dd, same ? "" : "  (fcv's exact projection DIFFERS from the oracles)");
  }
  std::printf("goal: fcv's exact projection <= 1x cddlib's block elimination (the 'vs block' column)\n\n");

  // contour / Gauss in double on the same system, m = 3…last
  auto contour_vs_gauss = [&](ponce::ProjectionAlgorithm a, int last) {
    for (int m = 3; m <= last; ++m) {
      const auto P = ponce::grasp_polytope<double>(faces, mu, {m, false, false}, 0);
      double t0 = now_s();
      (void)flt::ponce_projection(P, ponce::ProjectionAlgorithm::Gauss);
      const double tg = now_s() - t0;
      t0 = now_s();
      const auto ct = flt::ponce_projection(P, a);
      const double tc = now_s() - t0;
      std::printf("%3d %12.4f %12.4f %9.2fx %10llu\n", m, tg, tc, tc / tg, (unsigned long long)ct.vertices);
    }
  };
  std::printf("2. float contour tracking vs float Gaussian elimination (faithful, double; seconds)\n");
  std::printf("%3s %12s %12s %10s %10s\n", "m", "Gauss", "contour", "ratio", "vertices");
  contour_vs_gauss(ponce::ProjectionAlgorithm::Contour, std::min(m_max, 4));
  std::printf("(m >= 5: the contour tracking stops at its first vertex, more than 20 incident rows; see docs/ponce.md)\n");
  std::printf("the paper: Gauss / contour from 2x to 34x (contour faster); here 'ratio' = contour / Gauss\n");
  std::printf("2b. the perturbed contour tracking (fcv's reading, double) vs the same Gaussian elimination\n");
  std::printf("%3s %12s %12s %10s %10s\n", "m", "Gauss", "perturbed", "ratio", "bases");
  contour_vs_gauss(ponce::ProjectionAlgorithm::ContourPerturbed, m_max);
  std::printf("\n");

  std::printf("3. exact concurrent-grasp test vs complete, per grasp (microseconds)\n");
  std::printf("%-14s %8s %16s %14s %10s\n", "solid", "grasps", "concurrent-exact", "complete", "ratio");
  const Method* conc = find_method("ponce-concurrent-open-exact");
  long sink = 0;
  double ta = 0, tb = 0;
  std::uint64_t na = 0;
  for (const auto& cs : embedded_objects_3d()) {
    const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), per, 77);
    std::vector<Verdict> v;
    double t0 = now_s();
    conc->decide(cs, qs, v);
    const double t1 = now_s() - t0;
    for (const auto x : v) sink += static_cast<int>(x);
    const orc::CompleteOracle o(cs);
    t0 = now_s();
    for (const auto& q : qs) sink += static_cast<int>(o.decide({q[0], q[1], q[2], q[3]}).verdict);
    const double t2 = now_s() - t0;
    const double k = double(qs.size());
    std::printf("%-14s %8zu %16.1f %14.1f %9.2fx\n", cs.object.c_str(), qs.size(), t1 / k * 1e6, t2 / k * 1e6, t1 / t2);
    ta += t1, tb += t2, na += qs.size();
  }
  std::printf("%-14s %8llu %16.1f %14.1f %9.2fx\n", "all", (unsigned long long)na, ta / double(na) * 1e6,
              tb / double(na) * 1e6, ta / tb);
  std::printf("(checksum %ld)\n", sink);
  return 0;
}
