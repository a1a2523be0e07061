// float/qhull_simox.cpp — method `qhull-simox`: force closure as Simox's GraspStudio decides it.
// Source: Simox GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.cpp — isOriginInGWSHull rejects the grasp
// if any face has distPlaneZero > 1e-4 ("ignore rounding errors"), so facets up to 1e-4 outside are accepted (read
// in Simox's source). The hull comes from its ConvexHullGenerator; its qhull options "QJ FA" (joggled input) are
// the ones the fcv issue gives — that file was not re-read here. Simox's wrenches are
// Eigen::Vector3f: the wrench is computed in double and rounded to float, as its single-precision types store it.
// The joggle draws from qhull's own generator; with no 'QR' option qhull seeds it with 1 (qh_RANDOMseed), so runs
// repeat exactly (a test checks). Contract: decides FC (four planar frictionless contacts). Status 2 = qhull
// failed. Exact evaluation of the rule: every facet at most 1e-4 outside the origin (no joggle modelled).
#include <cmath>

#include "float/qhull_peer.hpp"

namespace {
using namespace fcv;

std::uint8_t status(const ContactSet& cs, const Quad& q) {
  const std::vector<flt::HullFacet>* facets;  // wrenches rounded to float: Simox's Eigen::Vector3f
  if (!flt::peer_hull(cs, q, "QJ FA", true, facets)) return flt::kHullFailed;
  if (facets->empty()) return flt::kNotFC;
  for (const auto& f : *facets)
    if (f.offset > 1e-4) return flt::kNotFC;
  return flt::kFC;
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

bool decide(const ContactSet& cs, const Quad& q) { return status(cs, q) == flt::kFC; }
bool decide_exactly(const ContactSet& cs, const Quad& q) { return flt::exact_rule(cs, q, flt::ExactRule::kWithinTolerance, 1e-4); }
void run_all(const ContactSet& cs, BitVec& out, const Progress& p) { flt::peer_run_all(cs, out, p, status); }
bool available() { return true; }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod qhull_simox{run_all, decide, simox_wrenches, decide_exactly, available, ""};
std::uint8_t qhull_simox_status(const ContactSet& cs, const Quad& q) { return status(cs, q); }
}  // namespace fcv::flt
