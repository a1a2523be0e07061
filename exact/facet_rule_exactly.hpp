// exact/facet_rule_exactly.hpp — the hull peers' facet rules (peers/qhull_*.cpp) evaluated exactly on the exact
// wrenches of the quadruple, with no qhull: its merging and joggling are what "rounding" means for a peer. For each
// facet of the tetrahedron with outward normal a and plane a·x = b, the origin's signed distance is −b/‖a‖, compared
// without square roots (GMP rationals). A flat tetrahedron is a qhull error: not FC. Contract: decides FC (the peer's
// rule, evaluated exactly; attribution of the peers' faults).
#pragma once
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::ex {

enum class FacetRule {
  Closed,           // every distance ≤ 0                      (GraspIt!: offset 0 counts as inside)
  StrictAtLeast,    // every distance < 0 and |distance| ≥ tol (OpenRAVE; scipy with tol 0)
  WithinTolerance,  // every distance ≤ tol                     (Simox)
};
bool facet_rule_exactly(const ContactSet& cs, const Quad& q, FacetRule rule, double tol);

}  // namespace fcv::ex
