// exact/qd_exactly.cpp — method `qd` (float/qd.cpp) evaluated exactly: the same steps (algo/qd_algorithm.hpp) on
// CGAL::Mpzf, exact multiprecision dyadic floats (every double is one); +, −, × and comparisons only, so nothing is
// rounded, and the verdict is taken as sign(b_f / h_Q(a_f)) = sign(b_f). Contract: decides FC (the algorithm's
// answer, evaluated exactly; attribution of qd's faults).
#include <CGAL/Mpzf.h>

#include "exact/planar_exactly.hpp"

namespace {
#include "algo/qd_algorithm.hpp"
}  // namespace

namespace fcv::ex {
bool qd_exactly(const ContactSet& cs, const Quad& q) { return qd_fc<CGAL::Mpzf, true>(cs, q); }
}  // namespace fcv::ex
