// peers/qhull6_8.hpp — see qhull6_8.cpp.
#pragma once
#include <cstdint>
#include <vector>

#include "algo/linearized_cone.hpp"
#include "model/contacts.hpp"
#include "model/method.hpp"

namespace fcv::flt {

// The 8-edge wrenches of the grasp, in double, in contact order (8 per contact).
std::vector<Wrench6<double>> qhull6_8_wrenches(const ContactSet& cs, const std::vector<std::uint32_t>& idx);
// FC, not FC, or Failed (qhull error).
Verdict qhull6_8_status(const ContactSet& cs, const std::vector<std::uint32_t>& idx);

}  // namespace fcv::flt
