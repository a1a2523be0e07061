// oracle/quickhull.cpp — see quickhull.hpp.
#include "oracle/quickhull.hpp"

#include "support/parallel.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <atomic>
#include <vector>

namespace fcv::orc {

namespace {
using K = CGAL::Epeck;
using P3 = K::Point_3;
using Polyhedron = CGAL::Polyhedron_3<K>;

P3 wrench_point(const Contact& c) {
  const K::FT px(c.p[0]), py(c.p[1]), nx(c.n[0]), ny(c.n[1]);
  return P3(nx, ny, px * ny - py * nx);
}

// Origin strictly inside the convex hull of pts (any count).
bool origin_strictly_inside(const std::vector<P3>& pts) {
  CGAL::Object hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  const Polyhedron* poly = CGAL::object_cast<Polyhedron>(&hull);
  if (poly == nullptr) return false;  // a point, segment or triangle: no interior
  const P3 origin = CGAL::ORIGIN;
  for (auto f = poly->facets_begin(); f != poly->facets_end(); ++f) {
    auto h = f->facet_begin();
    const P3& a = h->vertex()->point();
    const P3& b = h->next()->vertex()->point();
    const P3& c = h->next()->next()->vertex()->point();
    // The inner side is the side of any hull vertex off this facet's plane.
    CGAL::Orientation inner = CGAL::COPLANAR;
    for (auto v = poly->vertices_begin(); v != poly->vertices_end() && inner == CGAL::COPLANAR; ++v)
      inner = CGAL::orientation(a, b, c, v->point());
    if (inner == CGAL::COPLANAR) return false;
    if (CGAL::orientation(a, b, c, origin) != inner) return false;
  }
  return true;
}
}  // namespace

bool quickhull_fc(const ContactSet& cs, const Quad& q) {
  std::vector<P3> pts;
  for (auto i : q) pts.push_back(wrench_point(cs.contacts[i]));
  return origin_strictly_inside(pts);
}

// All quadruples, colex order. A hull of four points costs ~16 µs in CGAL (the hull machinery, not the predicates),
// so the l-range is split over the parallel loop; each task builds its own lazy-exact points (no lazy object is
// shared between threads) and sets its verdict bits with atomic ORs.
void quickhull_fc_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  const std::uint64_t total = quad_count(n);
  std::fill(out.words().begin(), out.words().end(), 0);
  // one top index l per task (support/parallel.hpp); each task builds its own lazy-exact points
  parallel_for(n > 3 ? n - 3 : 0, [&](std::size_t t) {
    const std::uint32_t l = static_cast<std::uint32_t>(t) + 3;
    std::vector<P3> w;
    for (const auto& c : cs.contacts) w.push_back(wrench_point(c));
    std::vector<P3> pts(4);
    std::uint64_t rank = quad_count(l);
    for (std::uint32_t k = 2; k < l; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i, ++rank) {
          pts[0] = w[i];
          pts[1] = w[j];
          pts[2] = w[k];
          pts[3] = w[l];
          if (origin_strictly_inside(pts))
            std::atomic_ref<std::uint64_t>(out.words()[rank >> 6]).fetch_or(std::uint64_t{1} << (rank & 63));
        }
  }, 1);
  progress(total, total);
}

Method make_quickhull() {
  return planar_method({"quickhull", Tier::Oracle, Contract::DecidesFC, Domain::PlanarFrictionless,
                        "thesis ch. IV §4.4 reference: CGAL quickhull, exact kernel", {"planar-oracle"}},
                       quickhull_fc, quickhull_fc_all);
}
}  // namespace fcv::orc
