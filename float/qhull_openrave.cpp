// float/qhull_openrave.cpp — method `qhull-openrave`: force closure as OpenRAVE's grasper decides it.
// Source: OpenRAVE (rdiankov/openrave) plugins/grasper/graspermodule.cpp — _ComputeConvexHull runs qhull with
// "qhull Tv FA", then flips the normal (not the offset) of every plane whose distance to the mean of the points is
// positive; _AnalyzeContacts3D rejects the grasp if any plane has offset > 0 or |offset| < 1e-15 (so: every
// offset strictly negative and at least 1e-15 away from 0); a qhull error leaves no planes: not force closure.
// Contract: decides FC (four planar frictionless contacts; wrenches in double, -ffp-contract=off).
// Status 2 = qhull failed. Exact evaluation of the rule: origin strictly inside, ≥ 1e-15 from every facet.
#include <cmath>

#include "float/qhull_peer.hpp"

namespace {
using namespace fcv;

std::uint8_t status(const ContactSet& cs, const Quad& q) {
  double pts[4][3];
  const std::vector<flt::HullFacet>* hull;
  if (!flt::peer_hull(cs, q, "Tv FA", false, hull, &pts)) return flt::kHullFailed;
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
  if (facets.empty()) return flt::kNotFC;
  for (const auto& f : facets)
    if (f.offset > 0 || std::fabs(f.offset) < 1e-15) return flt::kNotFC;
  return flt::kFC;
}

bool decide(const ContactSet& cs, const Quad& q) { return status(cs, q) == flt::kFC; }
bool decide_exactly(const ContactSet& cs, const Quad& q) { return flt::exact_rule(cs, q, flt::ExactRule::kStrictAtLeast, 1e-15); }
void run_all(const ContactSet& cs, BitVec& out, const Progress& p) { flt::peer_run_all(cs, out, p, status); }
bool available() { return true; }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod qhull_openrave{run_all, decide, peer_wrenches, decide_exactly, available, ""};
std::uint8_t qhull_openrave_status(const ContactSet& cs, const Quad& q) { return status(cs, q); }
}  // namespace fcv::flt
