// peers/linearized.hpp — the field's linearized tests of 3D frictional force closure, as methods: the friction cone
// replaced by an inscribed m-edge pyramid (GraspIt!, Dex-Net, OpenRAVE), decided on the edge wrenches
// (`linearized-4/8/16`: double edges, the exact LP of oracle/positive_span_lp.hpp; `qhull6-8`: the 8-edge wrenches
// through float qhull in R^6, GraspIt!'s rule, peers/qhull6_8.cpp), and Han et al.'s test as a float conic program
// (`socp-float`, peers/socp.hpp). Contract: decides FC (of the pyramid, not of the cone: where the two differ the
// fault is "linearization"). Their exact evaluation: the same pyramid with edges at 852 bits and exact torques,
// decided by the exact LP (rounding all but removed; what persists is the linearization itself).
#pragma once
#include <cstdint>
#include <vector>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv {

// The m-edge linearized verdict with edges in double (the peer) or in MPFR at 852 bits (the linearization itself,
// rounding all but removed), decided exactly.
bool linearized_fc(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool high_precision);
// The pyramid evaluated (nearly) exactly, on one quadruple.
bool linearized_exactly(const ContactSet& cs, const Quad& q, int m);

Method make_linearized(int edges);  // linearized-4, -8, -16
Method make_qhull6_8();             // qhull6-8
Method make_socp_float();           // socp-float (peers/socp.cpp)

}  // namespace fcv
