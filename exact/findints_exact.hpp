// exact/findints_exact.hpp — method `findints-exact`: thesis ch. IV Algorithm 1 with FINDINTS (§4.2–§4.3), every
// comparison decided by an exact predicate on the contact doubles. Contract: decides FC (enumerates all FC
// quadruples); its output is identical to the set `exact` accepts (tests assert set equality).
//
// The chapter's rotation T (eq. 4.1) is kept, but never evaluated: every decision FINDINTS makes is the sign of
// an expression in the wrenches, decided exactly —
//  * side of the f'_y axis: T_x ∝ w_a × w_b, so sign(f'_x) of a dual point is (its flag) · sign det(w_a, w_b, w);
//  * flag (sign of v_z): T_z ∝ ŵ_a + ŵ_b, so sign v_z = sign((w_a·w)‖w_b‖ + (w_b·w)‖w_a‖); a sum x√B + y√A with
//    rational x, y, A, B is signed without square roots (compare x²B with y²A when x and y differ in sign);
//  * α and β order, and every query bound (eqs. 4.2–4.5): an angle at A (or B) compares as the orientation of
//    three dual points, which is sign det(T·W) = sign det(W) times the flags of the representatives (det T = +1;
//    a negative dual point is represented by −Tw, whose v_z is positive; a zero dual point is a point at infinity).
// Orientation signs: for each apex c the lines span(w_c, w_x) are sorted once, exactly, into their angular order
// about w_c (O(n lg n) orientation signs from exact/planar_fc_memo's Orientations: interval filter, Mpzf
// fallback); then det(w_c, w_x, w_y) = h_x h_y sign(pos_y − pos_x) for every pair, where pos is a line's rank and
// h = ±1 tells which of its two rays w_x lies on. Cut at the anchor's axis line, the same ranks make every angle
// comparison of FINDINTS a comparison of two integers, so the range searches run on integer coordinates
// (algo/box_masks.hpp leaves, fcv::RangeTree2D above 128 points). The flags use an interval filter on the Gram
// matrix and an exact fallback. No trigonometry, no normalisation, no division.
//
// Two readings share this engine: corrected (a zero dual point's ray runs along −(v_x, v_y), as SPAN⁻ does) is
// `findints-exact`; faithful (the chapter's "in the direction of the zero dual point", +(v_x, v_y)) is the exact
// evaluation of the float `findints`, used to tell its algorithmic faults from its rounding faults.
#pragma once
#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv::ex {

void findints_exact_enumerate(const ContactSet& cs, bool faithful, const QuadSink& sink, const Progress& progress,
                              Shard shard = {});
void findints_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress);            // corrected
void findints_faithful_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress);   // faithful
// One shard into its bit vector (lexicographic positions within the shard), written without a call per quadruple.
void findints_exact_shard(const ContactSet& cs, bool faithful, Shard shard, BitVec& out, const Progress& progress);
void findints_exact_stream(const ContactSet& cs, const QuadSink& sink, const Progress& progress, Shard shard);  // corrected
bool findints_exact_decide(const ContactSet& cs, const Quad& q);

// findints' exact evaluation on one quadruple (Algorithm 1 on its four contacts decides it alone), faithful reading.
bool findints_faithful_exactly(const ContactSet& cs, const Quad& q);
Method make_findints_exact();  // the method `findints-exact` (corrected reading, every comparison exact)

}  // namespace fcv::ex
