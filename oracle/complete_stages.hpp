// oracle/complete_stages.hpp — `complete`'s numerical stages (oracle/complete.hpp, steps 2 and 3): the barrier path
// at one precision, then the exact marginal projection of its last direction. One translation unit per precision
// (complete_barrier_53/113/256.cpp), so the three Eigen instantiations compile in parallel.
#pragma once
#include <cstdint>
#include <vector>

#include "oracle/complete.hpp"
#include "oracle/complete_linalg.hpp"

namespace fcv::orc::cq {

// True with `out` set when a candidate passed the oracle's exact check (stage "barrier/B" or "marginal"); sets
// *degenerate when the constraint matrix is numerically rank deficient (no start point).
bool barrier_stages_53(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                       bool* degenerate);
bool barrier_stages_113(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                        bool* degenerate);
bool barrier_stages_256(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                        bool* degenerate);

}  // namespace fcv::orc::cq
