// harness/spatial.hpp — the 3D (spatial frictional) methods of the registry: the certified oracle `complete`, the
// linearized peers `linearized-4/8/16` (inscribed pyramids decided exactly with the exact LP), `qhull6-8` (the
// 8-edge wrenches through float qhull, GraspIt!'s rule) and `socp-float` (Han et al.'s test as a float conic program
// in Python). Each exports a batch status (0 not FC, 1 FC, 2 undecided / solver or hull failure) and, for the
// float peers, the same discretisation evaluated (nearly) exactly — attribution: linearization or rounding.
#pragma once
#include <vector>

#include "harness/registry.hpp"

namespace fcv {

void append_spatial_methods(std::vector<Method>& r);

// Exposed for tests and benchmarks: the m-edge linearized verdict with edges in double (the peer) or in MPFR at
// 256 bits (the linearization itself, rounding all but removed), decided exactly.
bool linearized_fc(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool high_precision);

}  // namespace fcv
