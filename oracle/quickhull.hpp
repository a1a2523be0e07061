// oracle/quickhull.hpp — method `quickhull`: thesis ch. IV §4.4 reference ("Quick Hull ... arbitrary precision
// arithmetic ... an accurate reference result"). Contract: decides FC, planar frictionless, four contacts.
// The wrench points (n_x, n_y, p_x n_y − p_y n_x) are built exactly in CGAL's lazy exact kernel (Epeck: interval
// filtered, Gmpq underneath); CGAL::convex_hull_3 (a quickhull) builds their hull; FC ⇔ the hull is
// three-dimensional and the origin lies strictly on the inner side of every facet.
// Independent of float/ and exact/: it includes model/ and CGAL only.
#pragma once
#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv::orc {

bool quickhull_fc(const ContactSet& cs, const Quad& q);
void quickhull_fc_all(const ContactSet& cs, BitVec& out, const Progress& progress);

Method make_quickhull();  // the method `quickhull`

}  // namespace fcv::orc
