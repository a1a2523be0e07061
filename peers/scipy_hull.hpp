// peers/scipy_hull.hpp — the driver of the Python peer `scipy-hull` (scripts/peer_scipy_hull.py): writes the
// contacts and a batch of quadruples to temporary files, runs the script with the project's Python
// (FCV_PYTHON, default .venv/bin/python of the source tree) and reads one status per quadruple.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv {

bool scipy_available();
const char* scipy_why_unavailable();
// FC, not FC, or Failed (QhullError). Throws std::runtime_error when the script cannot run.
void scipy_hull_status(const ContactSet& cs, const std::vector<Quad>& quads, std::vector<Verdict>& status);
Method make_scipy_hull();  // the method `scipy-hull`

}  // namespace fcv
