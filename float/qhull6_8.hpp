// float/qhull6_8.hpp — see qhull6_8.cpp.
#pragma once
#include <cstdint>
#include <vector>

#include "float/linearized_cone.hpp"
#include "model/contacts.hpp"

namespace fcv::flt {

// The 8-edge wrenches of the grasp, in double, in contact order (8 per contact).
std::vector<Wrench6<double>> qhull6_8_wrenches(const ContactSet& cs, const std::vector<std::uint32_t>& idx);
// 0 not FC, 1 FC, 2 qhull failed.
std::uint8_t qhull6_8_status(const ContactSet& cs, const std::vector<std::uint32_t>& idx);

}  // namespace fcv::flt
