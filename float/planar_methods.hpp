// float/planar_methods.hpp — the planar frictionless float methods (thesis ch. IV and the Q-distance test), one
// make_…() per method file. Each fills the descriptor of model/method.hpp with its decisions, its whole-set run and
// the wrenches as it rounds them; its exact evaluation lives in exact/ and is joined to it in harness/registry.cpp.
#pragma once
#include "model/method.hpp"

namespace fcv::flt {

Method make_naive();            // float/naive.cpp: double, -ffp-contract=off
Method make_naive_fma();        // float/naive_fma.cpp: double, FMA contraction on
Method make_naive_corrected();  // float/naive_corrected.cpp: double, flat cones rejected
Method make_naive_ld();         // float/naive_ld.cpp: long double
Method make_findints();         // float/findints.cpp: Algorithm 1 + FINDINTS as the chapter reads, double
Method make_findints_corrected();  // float/findints_corrected.cpp: zero dual points along −(v_x, v_y)
Method make_qd();               // float/qd.cpp: Q-distance test, double
Method make_naive_mpfr(unsigned bits);  // float/naive_mpfr.cpp: MPFR at 64, 96, 128, 192 or 256 bits (the sweep)


}  // namespace fcv::flt
