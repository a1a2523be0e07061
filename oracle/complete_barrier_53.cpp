// oracle/complete_barrier_53.cpp — `complete`'s barrier and marginal stages at 53 bits (double);
// see oracle/complete_stages.hpp.
#include "oracle/complete_barrier.hpp"

namespace fcv::orc::cq {

bool barrier_stages_53(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                       bool* degenerate) {
  return barrier_stages<double>(o, idx, G, out, degenerate, 1e-7, "barrier/53");
}

}  // namespace fcv::orc::cq
