// peers/socp.hpp — the driver of the Python peer `socp-float` (scripts/peer_socp.py): Han, Trinkle & Li's
// complete 3D frictional force-closure test as a float second-order cone program (cvxpy + Clarabel). Writes the
// contacts and a batch of grasps to temporary files, runs the script with the project's Python (FCV_PYTHON, default
// .venv/bin/python of the source tree; scripts from FCV_SCRIPTS, default the source tree's scripts/) and reads one
// answer per grasp.
#pragma once
#include <cstdint>
#include <vector>

#include "model/contacts.hpp"

namespace fcv {

// Python and scripts/peer_socp.py are there and `import cvxpy, clarabel` works (probed once, then cached).
bool socp_available();
const char* socp_why_unavailable();

struct SocpAnswer {
  std::uint8_t status;    // 0 not FC, 1 FC, 2 solver failure (not `optimal`/`infeasible`; the harness says not FC)
  double wall_seconds;    // Python wall time of the whole per-grasp decision (parameter update, solve, rank test)
  double solver_seconds;  // Clarabel's own solve time
};

// One answer per grasp (0-based contact indices, any size >= 2; normally 4), in order; cs must be dim 3.
// Throws std::runtime_error when the script cannot run, fails, or returns the wrong number of lines or a bad line.
void socp_float_status(const ContactSet& cs, const std::vector<std::vector<std::uint32_t>>& grasps,
                       std::vector<SocpAnswer>& out);

}  // namespace fcv
