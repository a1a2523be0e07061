// oracle/complete_barrier_113.cpp — `complete`'s barrier and marginal stages at label 113
// (MPFR, 113 decimal digits: 377 bits); see oracle/complete_stages.hpp.
#include "oracle/complete_barrier.hpp"

namespace fcv::orc::cq {

bool barrier_stages_113(const CompleteOracle& o, const std::vector<std::uint32_t>& idx, const QMat& G, Certificate& out,
                       bool* degenerate) {
  return barrier_stages<Mp113>(o, idx, G, out, degenerate, Mp113(1e-15), "barrier/113");
}

}  // namespace fcv::orc::cq
