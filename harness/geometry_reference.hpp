// harness/geometry_reference.hpp — the third reference of docs/exact-geometry.md, shared by the planar and the
// spatial comparison: the oracle's verdicts on the object's exact geometry, and what the compared file's own oracle
// verdicts (the input faults) and every method's verdicts differ from them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "harness/json.hpp"
#include "model/contacts.hpp"

namespace fcv {

// The third reference of docs/exact-geometry.md: the oracle on an exact-geometry contact set of the same object at
// the same parameters (same n, dim and mu; contact i of one is contact i of the other).
struct GeometryReference {
  bool present = false;
  std::string file, object;
  std::uint64_t fc = 0;        // the physical truth: FC quadruples of the exact geometry
  // planar: quadruples with the origin on the boundary of the wrench hull (equilibrium, not FC), exactly;
  // spatial: grasps `complete` proves not FC only by a weak (marginal) certificate (its stage "marginal")
  std::uint64_t boundary = 0;
  std::uint64_t undecided = 0;  // spatial: grasps of the exact geometry `complete` leaves undecided (no reference)
  std::uint64_t input_false_positive = 0, input_false_negative = 0;  // the oracle on the compared file vs the truth
  double seconds = 0;
};

// A reference for comparing cs against the exact geometry g (present, file, object); throws std::invalid_argument
// unless g has the dim, mu and count of cs.
GeometryReference open_geometry_reference(const ContactSet& cs, const ContactSet& g);
// The compare table's lines for the third reference, one row per method (harness/compare_render.cpp).
struct GeometryRow {
  std::string name;
  std::uint64_t fc, fp, fn, faults, boundary_fc;
};
std::string geometry_reference_text(const GeometryReference& g, const std::string& file, std::uint64_t queries,
                                    const std::vector<GeometryRow>& rows);
// JSON: the document's "geometry" object, and one method's "geometry_reference" object (faults counted by the
// method's contract; boundary_fc: its FC answers on boundary grasps of the exact geometry).
void geometry_reference_json(Json& j, const GeometryReference& g, std::uint64_t queries, bool with_timing);
void geometry_method_json(Json& j, std::uint64_t fp, std::uint64_t fn, std::uint64_t faults, std::uint64_t queries,
                          std::uint64_t boundary_fc);

}  // namespace fcv
