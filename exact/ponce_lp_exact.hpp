// exact/ponce_lp_exact.hpp — the exact linear programs of seed 004's exact evaluations: CGAL's solver
// (CGAL::solve_linear_program, exact over CGAL::Gmpq) on the systems algo/ponce_concurrent.hpp builds. Shared by
// exact/ponce_concurrent_exactly.cpp and exact/ponce_prop1_exactly.cpp only.
#pragma once
#include <CGAL/Gmpq.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gmpxx.h>

namespace fcv::ex::ponce_lp {

inline CGAL::Gmpq gq(const mpq_class& q) { return CGAL::Gmpq(q.get_mpq_t()); }
inline mpq_class qg(const CGAL::Gmpq& g) { return mpq_class(g.mpq()); }
template <class Quot>
mpq_class q_of_quotient(const Quot& v) {
  return mpq_class(qg(v.numerator()) / qg(v.denominator()));
}

}  // namespace fcv::ex::ponce_lp
