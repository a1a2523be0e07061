// oracle/projection_ppl.cpp — `ppl-projection` (see projection_oracles.hpp): the Parma Polyhedra Library.
// PPL's automatic initialisation (a static object in every translation unit that includes ppl.hh) sets the FPU
// rounding mode for the whole process at start-up, which would silently take every float method of fcv off
// round-to-nearest. So it is initialised here, on first use, and the rounding mode restored at once; this file
// uses only PPL's exact integer polyhedra, which do not depend on the rounding mode (tests/test_ponce_regions.cpp
// checks the rounding mode before and after).
// FCV_NO_PPL: PPL 1.2's headers do not compile with clang (missing `typename`s), so the clang builds (fuzz/build.sh:
// the libFuzzer targets, which never project) compile this oracle as unavailable.
#ifndef FCV_NO_PPL
#define PPL_NO_AUTOMATIC_INITIALIZATION
#include <ppl.hh>
#endif

#include <algorithm>
#include <cfenv>
#include <chrono>
#include <mutex>

#include "oracle/projection_oracles.hpp"

namespace fcv::orc {

#ifdef FCV_NO_PPL
ProjectionOracle project_ppl(const ponce::GraspPolytope<mpq_class>&) {
  ProjectionOracle out;
  out.error = "PPL is not built in (a clang build: PPL's headers need GCC)";
  return out;
}
#else
namespace PPL = Parma_Polyhedra_Library;

namespace {
void ensure_ppl() {
  static std::once_flag once;
  std::call_once(once, [] {
    const int mode = std::fegetround();
    PPL::initialize();
    PPL::restore_pre_PPL_rounding();
    std::fesetround(mode);
  });
}
}  // namespace

ProjectionOracle project_ppl(const ponce::GraspPolytope<mpq_class>& P) {
  ensure_ppl();
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionOracle out;
  const int d = P.d;
  PPL::C_Polyhedron ph(static_cast<PPL::dimension_type>(d), PPL::UNIVERSE);
  for (const auto& h : P.rows) {  // −(A x + b)·L ≥ 0, L the lcm of the denominators
    mpz_class L = 1;
    for (const auto& x : h.a) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
    mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), h.b.get_den_mpz_t());
    PPL::Linear_Expression e;
    for (int j = 0; j < d; ++j) {
      const mpq_class c = -h.a[static_cast<std::size_t>(j)] * L;
      if (sgn(c) != 0) e += PPL::Coefficient(c.get_num()) * PPL::Variable(static_cast<PPL::dimension_type>(j));
    }
    const mpq_class c0 = -h.b * L;
    e += PPL::Coefficient(c0.get_num());
    ph.add_constraint(e >= 0);
  }
  PPL::Variables_Set vs;
  for (int j = 0; j < P.k; ++j) vs.insert(PPL::Variable(static_cast<PPL::dimension_type>(j)));
  ph.remove_space_dimensions(vs);
  const PPL::dimension_type n = ph.space_dimension();
  if (ph.is_empty()) {
    out.error = "the projection is empty";
    return out;
  }
  for (const auto& c : ph.minimized_constraints()) {
    std::vector<mpq_class> a;
    for (PPL::dimension_type j = 0; j < n; ++j) a.push_back(-mpq_class(mpz_class(c.coefficient(PPL::Variable(j)))));
    const mpq_class b = -mpq_class(mpz_class(c.inhomogeneous_term()));
    if (c.is_equality()) {
      ++out.equalities;
      continue;
    }
    bool zero = true;
    for (const auto& x : a) zero = zero && sgn(x) == 0;
    if (zero) continue;  // the positivity constraint 1 ≥ 0
    out.facets.push_back(canonical_row(a, b));
  }
  std::sort(out.facets.begin(), out.facets.end());
  for (const auto& g : ph.minimized_generators()) {
    if (!g.is_point()) continue;
    const mpz_class div(g.divisor());
    std::vector<mpq_class> p;
    for (PPL::dimension_type j = 0; j < n; ++j) p.push_back(mpq_class(mpz_class(g.coefficient(PPL::Variable(j))), div));
    for (auto& x : p) x.canonicalize();
    out.points.push_back(p);
  }
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

#endif

}  // namespace fcv::orc
