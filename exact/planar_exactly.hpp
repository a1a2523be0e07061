// exact/planar_exactly.hpp — the planar float methods evaluated exactly: the same algorithm text (algo/) on exact
// numbers, for the attribution of their faults (docs/faults.md §Attribution). One quadruple at a time; the
// enumerators' whole-set runs are exact/findints_exact.hpp.
#pragma once
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::ex {

bool naive_exactly(const ContactSet& cs, const Quad& q);            // naive, naive-ld, naive-fma
bool naive_corrected_exactly(const ContactSet& cs, const Quad& q);  // naive-corrected
bool qd_exactly(const ContactSet& cs, const Quad& q);               // qd

}  // namespace fcv::ex
