// oracle/projection_oracles.hpp — the exact projection oracles of seed 004 §3.2 (docs/ponce.md §Projection): the
// concurrent-grasp polytope (model/grasp_polytope.hpp, over Q) projected onto the eight face parameters by two
// libraries that share no code with fcv's algorithms nor with each other:
//   `cdd-block-elimination` — cddlib's dd_BlockElimination over GMP rationals (libcddgmp), then
//     dd_MatrixCanonicalize (redundant rows removed, implicit equalities found);
//   `cdd-vertex-projection` — cddlib's double description over GMP rationals: the vertices and rays of P
//     (dd_DDMatrix2Poly), x₀, y₀, z₀ dropped, then the facets of their hull (dd_DDMatrix2Poly again, whose output
//     has one row per facet); seconds where the block elimination's redundancy removal takes minutes;
//   `ppl-projection` — the Parma Polyhedra Library: the extreme rays of the projection cone {λ ≥ 0 : λᵀA_x₀ = 0}
//     (minimized_generators of a C_Polyhedron), one inequality λᵀ(A, b) per ray (the projection, by Fourier–Motzkin
//     through the projection cone), then minimized_constraints() of their C_Polyhedron and its
//     minimized_generators() (the vertices, for the region samples). PPL's own remove_space_dimensions goes
//     through the generators of P and back, which takes more than 25 minutes on polyhedron-18 (thousands of
//     vertices of P); this route takes seconds.
// Each gives the canonical facet set: every inequality a·y + b ≤ 0 divided by its largest |a_j|, sorted.
#pragma once
#include <gmpxx.h>

#include <string>
#include <vector>

#include "model/grasp_polytope.hpp"

namespace fcv::orc {

using Canonical = std::vector<std::vector<mpq_class>>;  // sorted; each (a_1..a_8, b) with max |a_j| = 1

struct ProjectionOracle {
  bool ok = false;
  std::string error;                           // why not ok
  bool not_run = false;                        // declined the system as too costly (error says why)
  Canonical facets;                            // inequalities of the projection
  std::size_t equalities = 0;                  // implicit equalities (the projection is not full-dimensional)
  std::vector<std::vector<mpq_class>> points;  // PPL, cdd-vertex-projection: the projection's vertices
  double seconds = 0;
  std::string route;                           // ppl-projection: "vertices" or "projection cone"
};

ProjectionOracle project_cdd(const ponce::GraspPolytope<mpq_class>& P);
ProjectionOracle project_cdd_vertices(const ponce::GraspPolytope<mpq_class>& P);
enum class PplRoute { Automatic, Vertices, ProjectionCone };  // Automatic: by P's generators (docs/ponce.md)
ProjectionOracle project_ppl(const ponce::GraspPolytope<mpq_class>& P, PplRoute route = PplRoute::Automatic);

// The canonical form used by both (and by the comparison of fcv's own projections).
std::vector<mpq_class> canonical_row(const std::vector<mpq_class>& a, const mpq_class& b);

}  // namespace fcv::orc
