// exact/planar_boundary.hpp — boundary grasps of the planar frictionless four-contact problem, decided exactly.
// Source: docs/exact-geometry.md §"Boundary grasps" (fcv's definition; the thesis and docs/background.md give FC only).
// Contract: classifies a quadruple as FC (the origin interior to the convex hull W of its four wrenches), boundary
// (the origin in W but not interior: equilibrium without force closure — parallel sides, concurrent lines of action)
// or outside; exact, on the contact doubles as given.
//
// Decision. Let D_i = det(W without row i) and c = (D_0, −D_1, D_2, −D_3), so that Σ c_i w_i = 0 (Laplace).
//   * c ≠ 0 (rank 3): the null space of W is spanned by c, and 0 ∈ W ⇔ c ≥ 0 or c ≤ 0; interior ⇔ strictly (FC).
//   * c = 0 (rank ≤ 2): the wrenches span at most a plane, W has no interior, and by Carathéodory in that plane
//     0 ∈ W ⇔ 0 lies in the hull of some three of them. For coplanar a, b, c (det = 0) that is: two are antiparallel
//     (a × b = 0, a · b < 0), or S = a×b + b×c + c×a ≠ 0 and the three barycentric areas (b×c)·S, (c×a)·S, (a×b)·S are
//     all ≥ 0.
// The signs D_i come from the judge's SignTable (exact/planar_fc_memo.hpp); the containment of each triple with
// det = 0 is decided once, in CGAL::Mpzf (exact: wrench coordinates are products of doubles), so all C(n,4)
// quadruples are O(n⁴) look-ups after O(n³) exact work. tests/python/test_exact_geometry.py checks the counts
// against Carathéodory with rationals (barycentric systems of every affinely independent subset), no shared code.
#pragma once
#include <cstdint>
#include <vector>

#include "model/contacts.hpp"
#include "model/quad.hpp"
#include "model/wrench.hpp"

namespace fcv::ex {

// 0 ∈ conv(w_q0..w_q3), closed hull, exactly (FC quadruples included).
bool planar_in_hull(const ContactSet& cs, const Quad& q);
// The same for every quadruple, colex order, one bit each.
void planar_in_hull_all(const ContactSet& cs, BitVec& out, const Progress& progress);
// The same for the quadruples of one shard (shard.count > 1), lexicographic, one bit each (the whole set's colex
// tables, read in the shard's order).
void planar_in_hull_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress);

}  // namespace fcv::ex
