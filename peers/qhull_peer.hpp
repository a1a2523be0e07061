// peers/qhull_peer.hpp — what the qhull-based peer methods share: one call of the real qhull library (Debian's
// libqhull_r, reentrant) on the four wrench points, and the exact evaluation of a peer's facet rule.
// The peers (qhull_graspit.cpp, qhull_openrave.cpp, qhull_simox.cpp) each take their options and decision rule from
// the peer's public source, named in their headers. A qhull error is reported as "hull failed" (Verdict::Failed), never
// folded silently into FP/FN; the peer's own rule for errors (every peer here: "not FC") decides the verdict.
#pragma once
#include <cstdint>
#include <vector>

#include "model/method.hpp"

namespace fcv::flt {

struct HullFacet {
  double normal[3];
  double offset;  // qhull: normal·x + offset is the signed distance of x to the facet, < 0 inside
};

// qhull on four 3D points with the given options (without the leading "qhull"); false on a qhull error.
bool qhull_facets(const double (&pts)[4][3], const char* options, std::vector<HullFacet>& facets);

// Any dimension: points holds count·dim coordinates.
struct HullFacetN {
  std::vector<double> normal;
  double offset;
};
bool qhull_facets_nd(const std::vector<double>& points, int dim, const char* options, std::vector<HullFacetN>& facets);

// The wrench of a contact as the peers compute it: (n_x, n_y, p_x n_y − p_y n_x) in double.
void peer_wrench(const Contact& c, double (&w)[3]);
// The hull facets of a quadruple's wrench points, as a peer computes them: the peer's wrenches (rounded to float
// when the peer stores floats), qhull with its options. False on a qhull error. `facets` points into a per-thread
// buffer, valid until the thread's next call; `points`, when given, receives the wrench points.
bool peer_hull(const ContactSet& cs, const Quad& q, const char* options, bool float_wrenches,
               const std::vector<HullFacet>*& facets, double (*points)[4][3] = nullptr);
std::vector<FloatWrench> peer_wrenches(const ContactSet& cs);
// Every quadruple in colex order through a peer's verdict function (FC or not; a failure is not FC).
void peer_run_all(const ContactSet& cs, BitVec& out, const Progress& p, Verdict (*status)(const ContactSet&, const Quad&));
// The descriptor every planar hull peer shares (each peer file's make_…() fills in its own rule and exactness).
Method make_qhull_peer(const char* name, const char* source, Verdict (*status)(const ContactSet&, const Quad&));

Method make_qhull_graspit();   // peers/qhull_graspit.cpp
Method make_qhull_openrave();  // peers/qhull_openrave.cpp
Method make_qhull_simox();     // peers/qhull_simox.cpp

}  // namespace fcv::flt
