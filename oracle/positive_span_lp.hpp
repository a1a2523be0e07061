// oracle/positive_span_lp.hpp — exact LP oracle: does a finite set of vectors positively span R^d?
// Source: docs/background.md (positive span ⇔ FC); the characterisation used is the classical one (Davis 1954):
// V = {v_1..v_m} positively spans R^d ⇔ V spans R^d linearly and some λ > 0 has Σ λ_i v_i = 0.
// Since the condition is invariant under scaling λ, "λ > 0" is the LP feasibility problem λ_i ≥ 1, V λ = 0,
// solved exactly by CGAL's linear-programming solver over Gmpq; the rank is exact Gaussian elimination over mpq.
// Works for any count m and dimension d (the 3D issues reuse it). Contract: decides positive spanning (FC when the
// vectors are the wrenches of a grasp). Independent of float/ and exact/.
#pragma once
#include <gmpxx.h>

#include <vector>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv::orc {

// vectors[i] has d entries; d >= 1.
bool positively_spans(const std::vector<std::vector<mpq_class>>& vectors, std::size_t d);
// Exact rank over Q.
std::size_t exact_rank(std::vector<std::vector<mpq_class>> rows);

// Planar frictionless adaptor: the wrenches of the quadruple's contacts, computed exactly.
bool lp_planar_fc(const ContactSet& cs, const Quad& q);
void lp_planar_fc_all(const ContactSet& cs, BitVec& out, const Progress& progress);

Method make_lp();  // the method `lp` (planar)

// 3D: the four contact normals of a solid positively span R³ (the property of seed 004's Lemma 1 on the normals).
bool lp_normals_span(const ContactSet& cs, const Quad& q);
Method make_lp_normals();  // the method `lp-normals`

}  // namespace fcv::orc
