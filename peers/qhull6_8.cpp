// peers/qhull6_8.cpp — method `qhull6-8`: 3D frictional force closure as GraspIt! decides it.
// Source: GraspIt! src/gws.cpp (GWS::buildHyperplanesFromWrenches / computeHyperplaneMetrics): the contact
// wrenches — 8 friction-cone edges per point contact (Contact::setUpFrictionEdges, numFrictionEdges 8) — are handed
// to qhull in dimension 6 with "qhull Pp n Qx C-0.0001"; FC iff no facet has offset > 0; a qhull error is "not FC".
// Our reading, stated: the edges are algo/linearized_cone.hpp's inscribed 8-edge pyramid in double; GraspIt!'s
// torque scaling by 1/max radius is left out (a linear map: it does not change the exact verdict).
// Contract: decides FC (spatial frictional contacts, any number; the runner gives quadruples).
// Status 2 = qhull failed (answered "not FC", counted apart).
#include "algo/linearized_cone.hpp"
#include "peers/qhull6_8.hpp"
#include "peers/qhull_peer.hpp"

namespace fcv::flt {

std::vector<Wrench6<double>> qhull6_8_wrenches(const ContactSet& cs, const std::vector<std::uint32_t>& idx) {
  std::vector<Wrench6<double>> w;
  for (auto i : idx) friction_edge_wrenches<double>(cs.contacts[i], cs.mu, 8, w);
  return w;
}

Verdict qhull6_8_status(const ContactSet& cs, const std::vector<std::uint32_t>& idx) {
  const auto w = qhull6_8_wrenches(cs, idx);
  std::vector<double> pts;
  for (const auto& x : w) pts.insert(pts.end(), x.begin(), x.end());
  std::vector<HullFacetN> facets;
  if (!qhull_facets_nd(pts, 6, "Pp n Qx C-0.0001", facets)) return Verdict::Failed;
  for (const auto& f : facets)
    if (f.offset > 0) return Verdict::NotFC;
  return Verdict::FC;
}

}  // namespace fcv::flt
