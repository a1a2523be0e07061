// peers/qhull_peer.cpp — see qhull_peer.hpp.
#include "peers/qhull_peer.hpp"

#include <cstdio>
#include <cstring>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace fcv::flt {

bool qhull_facets_nd(const std::vector<double>& points, int dim, const char* options, std::vector<HullFacetN>& facets) {
  static thread_local FILE* sink = std::fopen("/dev/null", "w");  // qhull's messages: not ours to print
  facets.clear();
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, sink);
  std::vector<coordT> pts(points.begin(), points.end());
  char cmd[128];
  std::snprintf(cmd, sizeof cmd, "qhull %s", options);
  const int count = static_cast<int>(points.size()) / dim;
  const int exitcode = qh_new_qhull(qh, dim, count, pts.data(), False, cmd, nullptr, sink);
  if (exitcode == 0) {
    facetT* facet;
    FORALLfacets {
      HullFacetN f;
      f.normal.assign(facet->normal, facet->normal + dim);
      f.offset = facet->offset;
      facets.push_back(std::move(f));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  return exitcode == 0;
}

bool qhull_facets(const double (&pts)[4][3], const char* options, std::vector<HullFacet>& facets) {
  std::vector<double> p;
  for (const auto& x : pts) p.insert(p.end(), x, x + 3);
  std::vector<HullFacetN> f;
  facets.clear();
  if (!qhull_facets_nd(p, 3, options, f)) return false;
  for (const auto& x : f) facets.push_back({{x.normal[0], x.normal[1], x.normal[2]}, x.offset});
  return true;
}

void peer_wrench(const Contact& c, double (&w)[3]) {
  w[0] = c.n[0];
  w[1] = c.n[1];
  w[2] = c.p[0] * c.n[1] - c.p[1] * c.n[0];
}

bool peer_hull(const ContactSet& cs, const Quad& q, const char* options, bool float_wrenches,
               const std::vector<HullFacet>*& facets, double (*points)[4][3]) {
  static thread_local std::vector<HullFacet> out;
  double pts[4][3];
  for (int i = 0; i < 4; ++i) {
    peer_wrench(cs.contacts[q[static_cast<std::size_t>(i)]], pts[i]);
    if (float_wrenches)
      for (double& x : pts[i]) x = static_cast<double>(static_cast<float>(x));
  }
  if (points)
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) (*points)[i][k] = pts[i][k];
  facets = &out;
  return qhull_facets(pts, options, out);
}

std::vector<FloatWrench> peer_wrenches(const ContactSet& cs) {
  std::vector<FloatWrench> out;
  for (const auto& c : cs.contacts) {
    double w[3];
    peer_wrench(c, w);
    out.push_back({w[0], w[1], w[2]});
  }
  return out;
}

void peer_run_all(const ContactSet& cs, BitVec& out, const Progress& p, Verdict (*status)(const ContactSet&, const Quad&)) {
  for_each_quad_colex(static_cast<std::uint32_t>(cs.size()), out, p,
                      [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                        return status(cs, Quad{i, j, k, l}) == Verdict::FC;
                      });
}

Method make_qhull_peer(const char* name, const char* source, Verdict (*status)(const ContactSet&, const Quad&)) {
  Method m;
  m.info = {name, Tier::Float, Contract::DecidesFC, Domain::PlanarFrictionless, source, {"planar-float", "peer", "hull-peer"}};
  m.decide = batch_of_verdicts(status);
  m.decide_all = [status](const ContactSet& cs, BitVec& out, const Progress& p) { peer_run_all(cs, out, p, status); };
  m.rounded_wrenches = peer_wrenches;
  m.can_fail = true;
  m.failure = Failure::HullFailed;
  return m;
}

}  // namespace fcv::flt
