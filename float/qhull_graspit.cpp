// float/qhull_graspit.cpp — method `qhull-graspit`: force closure as GraspIt! decides it.
// Source: GraspIt! (graspit-simulator/graspit) src/gws.cpp — GWS::buildHyperplanesFromWrenches calls qhull with
// "qhull Pp n Qx C-0.0001" on the wrench points; GWS::computeHyperplaneMetrics counts the facets with offset > 0
// and declares force closure iff there are none (an offset of exactly 0 counts as inside); a qhull error (its
// setjmp exit) returns FAILURE and the grasp is not force closure.
// Contract: decides FC (four planar frictionless contacts; wrenches in double, -ffp-contract=off).
// Status 2 = qhull failed (answered "not FC", counted apart). Exact evaluation of the rule: origin in the closed
// tetrahedron.
#include <cmath>

#include "float/qhull_peer.hpp"

namespace {
using namespace fcv;

std::uint8_t status(const ContactSet& cs, const Quad& q) {
  const std::vector<flt::HullFacet>* facets;
  if (!flt::peer_hull(cs, q, "Pp n Qx C-0.0001", false, facets)) return flt::kHullFailed;
  for (const auto& f : *facets)
    if (f.offset > 0) return flt::kNotFC;
  return flt::kFC;
}

bool decide(const ContactSet& cs, const Quad& q) { return status(cs, q) == flt::kFC; }
bool decide_exactly(const ContactSet& cs, const Quad& q) { return flt::exact_rule(cs, q, flt::ExactRule::kClosed, 0.0); }
void run_all(const ContactSet& cs, BitVec& out, const Progress& p) { flt::peer_run_all(cs, out, p, status); }
bool available() { return true; }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod qhull_graspit{run_all, decide, peer_wrenches, decide_exactly, available, ""};
std::uint8_t qhull_graspit_status(const ContactSet& cs, const Quad& q) { return status(cs, q); }
}  // namespace fcv::flt
