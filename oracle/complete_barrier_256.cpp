// oracle/complete_barrier_256.cpp — `complete`'s barrier and marginal stages at label 256
// (MPFR, 256 decimal digits: 852 bits); see oracle/complete_stages.hpp.
#include "oracle/complete_barrier.hpp"

namespace fcv::orc::cq {

bool barrier_stages_256(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                       bool* degenerate) {
  return barrier_stages<Mp256>(o, idx, G, out, degenerate, Mp256(1e-30), "barrier/256");
}

}  // namespace fcv::orc::cq
