// harness/regions.hpp — `fcv regions` (docs/ponce.md §Projection, §Independent contact regions; docs/cli.md §regions):
// for four faces of a mesh and each requested internal/external pattern, the concurrent-grasp polytope projected by
// seed 004's two algorithms in double and exactly, against the two exact oracles (cddlib, PPL), with the region
// faults of each projection (facets missing / spurious against the oracles' canonical set; on a fixed-seed sample
// of points near the exact region: unsafe — inside the method's region, outside the exact one — and conservative),
// then §3.3's independent-contact-region linear program in double and exactly, the box checked against the
// unprojected constraints (2).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "harness/json.hpp"
#include "model/friction_pyramid.hpp"
#include "model/off_mesh.hpp"

namespace fcv {

// The region algorithms, as `fcv methods` lists them after the per-grasp methods.
struct RegionAlgorithm {
  std::string name, tier, source;
};
const std::vector<RegionAlgorithm>& region_algorithms();

struct RegionsOptions {
  std::array<int, 4> faces{0, 1, 2, 3};
  std::vector<int> patterns = {0};  // bit i: face i external
  double mu = 0.17632698070846498;
  ponce::PyramidSpec spec;
  std::vector<std::string> methods;  // default: every region algorithm
  std::size_t sample = 1000;
  std::uint64_t seed = 1;
  double wu = 0.5, wv = 0.5;
  bool progress = false;
};

struct ProjectionRow {
  std::string name, tier;
  std::string error;  // "" when it ran
  std::uint64_t combinations = 0, vertices = 0, edges = 0, output = 0, final_size = 0, skipped_vertices = 0;
  std::uint64_t edge_candidates = 0, max_incident = 0;
  std::uint64_t missing = 0, spurious = 0, unsafe = 0, conservative = 0;
  bool equals_reference = false;
  double projection_seconds = 0, total_seconds = 0;
};

struct RegionRow {
  std::string name, tier;
  std::string status;            // "optimal", "infeasible", "unbounded", "not run: …"
  double value = 0;              // the optimum (the rank), as a double
  std::string value_exact;       // the exact optimum ("" for float)
  std::string solver;            // whose answer this is: "dantzig" (float), "qsopt-certified" or "cgal" (exact: QSopt_ex's
                                 // certificate failed, or it found no optimum, and CGAL's solver answered)
  std::array<double, 16> box{};  // a1−, a1+, b1−, b1+, …
  std::uint64_t box_rows = 0;    // Table 1 "Final Convex Size"
  std::uint64_t vertices_checked = 0, vertices_infeasible = 0;  // the 256 box vertices against (2), exactly
  double seconds = 0;
};

struct PatternResult {
  int pattern = 0;
  std::string pattern_text;  // "++++"
  bool theta_span = false;   // the faces' pyramids θ-positively span (exact)
  std::uint64_t rows = 0, cone_rows = 0;
  std::uint64_t reference_facets = 0, reference_equalities = 0;
  std::string reference_oracle;        // the first oracle of the method set that answered: ppl-projection,
                                       // cdd-vertex-projection, cdd-block-elimination (harness/regions.cpp)
  std::vector<std::string> compared;   // the other oracles that ran and were compared with the reference
  std::vector<std::string> not_run;    // the oracles that declined this system (their rows say why)
  bool oracles_agree = false;          // at least one oracle was compared, and each gave the reference's facet set
  std::string reference_error;
  std::uint64_t sample_points = 0;  // points of the region sample: 0 when the reference has no vertices (block elimination)
  std::uint64_t sample_inside = 0;  // sample points inside the exact region
  std::vector<ProjectionRow> projections;
  std::vector<RegionRow> regions;
};

struct RegionsResult {
  std::string mesh;
  std::array<int, 4> faces{};
  double mu = 0;
  ponce::PyramidSpec spec;
  std::size_t sample = 0;
  std::uint64_t seed = 0;
  std::vector<PatternResult> patterns;
};

// Throws std::invalid_argument for a face index out of range, a face that is not a convex polygon, or an unknown
// method name.
RegionsResult run_regions(const OffMesh& mesh, const RegionsOptions& opt);
void regions_json(Json& j, const RegionsResult& r, bool with_timing);
std::string regions_text(const RegionsResult& r);

std::string pattern_text(int pattern);
// "++++", "all" or a comma list of patterns; throws std::invalid_argument.
std::vector<int> parse_patterns(const std::string& s);

}  // namespace fcv
