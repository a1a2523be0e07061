// peers/qhull_openrave.cpp — method `qhull-openrave`: force closure as OpenRAVE's grasper decides it.
// Source: OpenRAVE (rdiankov/openrave) plugins/grasper/graspermodule.cpp — _ComputeConvexHull runs qhull with
// "qhull Tv FA", then flips the normal (not the offset) of every plane whose distance to the mean of the points is
// positive; _AnalyzeContacts3D rejects the grasp if any plane has offset > 0 or |offset| < 1e-15 (so: every
// offset strictly negative and at least 1e-15 away from 0); a qhull error leaves no planes: not force closure.
// Contract: decides FC (four planar frictionless contacts; wrenches in double, -ffp-contract=off).
// A qhull error is Verdict::Failed. Exact evaluation of the rule: origin strictly inside, ≥ 1e-15 from every facet.
#include <cmath>

#include "exact/facet_rule_exactly.hpp"
#include "peers/qhull_peer.hpp"

namespace {
using namespace fcv;

Verdict status(const ContactSet& cs, const Quad& q) {
  double pts[4][3];
  const std::vector<flt::HullFacet>* hull;
  if (!flt::peer_hull(cs, q, "Tv FA", false, hull, &pts)) return Verdict::Failed;
  std::vector<flt::HullFacet> facets = *hull;
  double mean[3] = {0, 0, 0};
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k) mean[k] += p[k];
  for (double& m : mean) m *= 1.0 / 4.0;
  for (auto& f : facets) {
    double meandist = f.offset;
    for (int k = 0; k < 3; ++k) meandist += f.normal[k] * mean[k];
    if (meandist > 0)
      for (double& x : f.normal) x = -x;  // as OpenRAVE: the normal only
  }
  if (facets.empty()) return Verdict::NotFC;
  for (const auto& f : facets)
    if (f.offset > 0 || std::fabs(f.offset) < 1e-15) return Verdict::NotFC;
  return Verdict::FC;
}

}  // namespace

namespace fcv::flt {
Method make_qhull_openrave() {
  Method m = make_qhull_peer("qhull-openrave", "OpenRAVE grasper: qhull 'Tv FA', offsets < 0 and |offset| >= 1e-15", status);
  m.exactly = [](const ContactSet& cs, const Quad& q) { return ex::facet_rule_exactly(cs, q, ex::FacetRule::StrictAtLeast, 1e-15); };
  m.rounded_wrenches = peer_wrenches;
  return m;
}
}  // namespace fcv::flt
