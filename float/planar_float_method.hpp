// float/planar_float_method.hpp — what a planar frictionless float method exports to the harness.
#pragma once
#include <vector>

#include "model/contacts.hpp"
#include "model/quad.hpp"
#include "model/wrench.hpp"

namespace fcv::flt {

struct PlanarFloatMethod {
  // Every C(n,4) quadruple in colex order, one verdict bit each (out is sized by the caller).
  void (*run_all)(const ContactSet&, BitVec& out, const Progress&);
  // One quadruple.
  bool (*decide)(const ContactSet&, const Quad&);
  // The wrenches as this code rounds them (the "float wrench" reference of DESIGN.md §3).
  std::vector<FloatWrench> (*wrenches)(const ContactSet&);
  // The same algorithm in exact rational arithmetic on the exact wrenches (attribution: algorithmic or not);
  // null when the exact evaluation is a whole-set run supplied by the registry (enumerators).
  bool (*decide_exactly)(const ContactSet&, const Quad&);
  // False when this build or CPU cannot run it (then `why` says so).
  bool (*available)();
  const char* why_unavailable;
  // Enumerators only (else null): stream the FC quadruples, grouped by anchor, without storing O(n⁴) anything.
  void (*enumerate)(const ContactSet&, const QuadSink&, const Progress&) = nullptr;
};

extern const PlanarFloatMethod naive;            // double, -ffp-contract=off
extern const PlanarFloatMethod naive_corrected;  // double, -ffp-contract=off, flat cones rejected
extern const PlanarFloatMethod naive_ld;         // long double, -ffp-contract=off
extern const PlanarFloatMethod naive_fma;        // double, FMA contraction on
extern const PlanarFloatMethod qd;               // Q-distance test (Zhu, Ding & Wang 2003), double
extern const PlanarFloatMethod findints;         // thesis Algorithm 1 + FINDINTS, double, as the chapter reads
extern const PlanarFloatMethod findints_corrected;  // the same, zero dual points taken along −(v_x, v_y)

}  // namespace fcv::flt
