// peers/qhull_graspit.cpp — method `qhull-graspit`: force closure as GraspIt! decides it.
// Source: GraspIt! (graspit-simulator/graspit) src/gws.cpp — GWS::buildHyperplanesFromWrenches calls qhull with
// "qhull Pp n Qx C-0.0001" on the wrench points; GWS::computeHyperplaneMetrics counts the facets with offset > 0
// and declares force closure iff there are none (an offset of exactly 0 counts as inside); a qhull error (its
// setjmp exit) returns FAILURE and the grasp is not force closure.
// Contract: decides FC (four planar frictionless contacts; wrenches in double, -ffp-contract=off).
// A qhull error is Verdict::Failed (answered "not FC", counted apart). Exact evaluation of the rule: origin in the closed
// tetrahedron.
#include <cmath>

#include "exact/facet_rule_exactly.hpp"
#include "peers/qhull_peer.hpp"

namespace {
using namespace fcv;

Verdict status(const ContactSet& cs, const Quad& q) {
  const std::vector<flt::HullFacet>* facets;
  if (!flt::peer_hull(cs, q, "Pp n Qx C-0.0001", false, facets)) return Verdict::Failed;
  for (const auto& f : *facets)
    if (f.offset > 0) return Verdict::NotFC;
  return Verdict::FC;
}

}  // namespace

namespace fcv::flt {
Method make_qhull_graspit() {
  Method m = make_qhull_peer("qhull-graspit", "GraspIt! src/gws.cpp: qhull 'Pp n Qx C-0.0001', offset <= 0 inside", status);
  m.exactly = [](const ContactSet& cs, const Quad& q) { return ex::facet_rule_exactly(cs, q, ex::FacetRule::Closed, 0.0); };
  m.rounded_wrenches = peer_wrenches;
  return m;
}
}  // namespace fcv::flt
