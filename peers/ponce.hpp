// peers/ponce.hpp — seed 004's tests with the solvers users pick (GLPK), peers/ponce_concurrent_glpk.cpp.
#pragma once
#include "model/method.hpp"

namespace fcv {
Method make_ponce_concurrent_glpk(bool open);  // ponce-concurrent-closed-glpk / ponce-concurrent-open-glpk
}  // namespace fcv
