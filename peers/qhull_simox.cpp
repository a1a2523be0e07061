// peers/qhull_simox.cpp — method `qhull-simox`: force closure as Simox's GraspStudio decides it.
// Source: Simox GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.cpp — isOriginInGWSHull rejects the grasp
// if any face has distPlaneZero > 1e-4 ("ignore rounding errors"), so facets up to 1e-4 outside are accepted (read
// in Simox's source). The hull comes from its ConvexHullGenerator; its qhull options "QJ FA" (joggled input) are
// the ones the fcv issue gives — that file was not re-read here. Simox's wrenches are
// Eigen::Vector3f: the wrench is computed in double and rounded to float, as its single-precision types store it.
// The joggle draws from qhull's own generator; with no 'QR' option qhull seeds it with 1 (qh_RANDOMseed), so runs
// repeat exactly (a test checks). Contract: decides FC (four planar frictionless contacts). Status 2 = qhull
// failed. Exact evaluation of the rule: every facet at most 1e-4 outside the origin (no joggle modelled).
#include <cmath>

#include "exact/facet_rule_exactly.hpp"
#include "peers/qhull_peer.hpp"

namespace {
using namespace fcv;

Verdict status(const ContactSet& cs, const Quad& q) {
  const std::vector<flt::HullFacet>* facets;  // wrenches rounded to float: Simox's Eigen::Vector3f
  if (!flt::peer_hull(cs, q, "QJ FA", true, facets)) return Verdict::Failed;
  if (facets->empty()) return Verdict::NotFC;
  for (const auto& f : *facets)
    if (f.offset > 1e-4) return Verdict::NotFC;
  return Verdict::FC;
}

std::vector<FloatWrench> simox_wrenches(const ContactSet& cs) {
  auto w = flt::peer_wrenches(cs);
  for (auto& f : w) {
    f.fx = static_cast<float>(f.fx);
    f.fy = static_cast<float>(f.fy);
    f.t = static_cast<float>(f.t);
  }
  return w;
}

}  // namespace

namespace fcv::flt {
Method make_qhull_simox() {
  Method m = make_qhull_peer("qhull-simox", "Simox GraspStudio: qhull 'QJ FA' on float wrenches, offsets <= 1e-4", status);
  m.exactly = [](const ContactSet& cs, const Quad& q) { return ex::facet_rule_exactly(cs, q, ex::FacetRule::WithinTolerance, 1e-4); };
  m.rounded_wrenches = simox_wrenches;
  return m;
}
}  // namespace fcv::flt
