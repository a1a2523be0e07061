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
ProjectionOracle project_ppl(const ponce::GraspPolytope<mpq_class>&, PplRoute) {
  ProjectionOracle out;
  out.error = "PPL is not built in (a clang build: PPL's headers need GCC)";
  return out;
}
#else
namespace PPL = Parma_Polyhedra_Library;

namespace {
constexpr std::size_t kVertexRouteMax = 400;  // generators of P up to which PPL projects them itself

void ensure_ppl() {
  static std::once_flag once;
  std::call_once(once, [] {
    const int mode = std::fegetround();
    PPL::initialize();
    PPL::restore_pre_PPL_rounding();
    std::fesetround(mode);
  });
}

// A row a·x + b ≤ 0 as the integer expression −(a·x + b)·L ≥ 0, L the lcm of its denominators.
std::vector<mpz_class> integer_row(const ponce::Halfspace<mpq_class>& h) {
  mpz_class L = 1;
  for (const auto& x : h.a) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
  mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), h.b.get_den_mpz_t());
  std::vector<mpz_class> z;
  for (const auto& x : h.a) z.push_back(mpq_class(-x * L).get_num());
  z.push_back(mpq_class(-h.b * L).get_num());
  return z;
}


// Route 1: PPL's own projection, remove_space_dimensions, which goes through the generators of P.
// Route 2: the extreme rays of the projection cone C = {λ ∈ R^r : λ ≥ 0, Σ λ_i z_ij = 0 for the eliminated columns
// j < k}, computed by PPL (minimized_generators of a pointed cone). Every ray λ gives the valid inequality
// Σ λ_i z_i over the kept columns and the constant, and together they are the projection exactly (Fourier–Motzkin
// through the projection cone; docs/ponce.md §Projection). PPL then minimises their system.
PPL::C_Polyhedron projection_by_cone(const std::vector<std::vector<mpz_class>>& Z, int d, int k) {
  const auto r = static_cast<PPL::dimension_type>(Z.size());
  PPL::C_Polyhedron cone(r, PPL::UNIVERSE);
  for (PPL::dimension_type i = 0; i < r; ++i) cone.add_constraint(PPL::Variable(i) >= 0);
  for (int j = 0; j < k; ++j) {
    PPL::Linear_Expression e;
    for (PPL::dimension_type i = 0; i < r; ++i)
      if (sgn(Z[i][static_cast<std::size_t>(j)]) != 0) e += PPL::Coefficient(Z[i][static_cast<std::size_t>(j)].get_mpz_t()) * PPL::Variable(i);
    cone.add_constraint(e == 0);
  }
  const auto n = static_cast<PPL::dimension_type>(d - k);
  PPL::C_Polyhedron ph(n, PPL::UNIVERSE);
  for (const auto& g : cone.minimized_generators()) {
    if (!g.is_ray()) continue;  // the origin, the cone's one point
    std::vector<mpz_class> c(static_cast<std::size_t>(d + 1 - k), 0);
    for (PPL::dimension_type i = 0; i < r; ++i) {
      const mpz_class l(g.coefficient(PPL::Variable(i)));
      if (sgn(l) == 0) continue;
      for (int j = k; j <= d; ++j) c[static_cast<std::size_t>(j - k)] += l * Z[i][static_cast<std::size_t>(j)];
    }
    PPL::Linear_Expression e;
    for (PPL::dimension_type j = 0; j < n; ++j)
      if (sgn(c[j]) != 0) e += PPL::Coefficient(c[j].get_mpz_t()) * PPL::Variable(j);
    e += PPL::Coefficient(c[n].get_mpz_t());
    ph.add_constraint(e >= 0);
  }
  return ph;
}

}  // namespace

ProjectionOracle project_ppl(const ponce::GraspPolytope<mpq_class>& P, PplRoute route) {
  ensure_ppl();
  const auto t0 = std::chrono::steady_clock::now();
  ProjectionOracle out;
  const int d = P.d, k = P.k;
  std::vector<std::vector<mpz_class>> Z;
  for (const auto& h : P.rows) Z.push_back(integer_row(h));
  PPL::C_Polyhedron ph(static_cast<PPL::dimension_type>(d), PPL::UNIVERSE);
  for (const auto& z : Z) {
    PPL::Linear_Expression e;
    for (int j = 0; j < d; ++j)
      if (sgn(z[static_cast<std::size_t>(j)]) != 0) e += PPL::Coefficient(z[static_cast<std::size_t>(j)].get_mpz_t()) * PPL::Variable(static_cast<PPL::dimension_type>(j));
    e += PPL::Coefficient(z[static_cast<std::size_t>(d)].get_mpz_t());
    ph.add_constraint(e >= 0);
  }
  // The generators of P decide the route: the hull of few projected vertices is fast (the tetrahedron: 12), the
  // hull of thousands in R^8 is not (polyhedron-18: 2642 at m = 3, more than 25 minutes), and there the
  // projection cone takes seconds (its cost grows with the candidates instead: 190 s at m = 6 on the tetrahedron).
  if (route == PplRoute::Automatic) {
    std::size_t gens = 0;
    for (const auto& g : ph.minimized_generators()) gens += g.is_line() ? 0 : 1;
    route = gens <= kVertexRouteMax ? PplRoute::Vertices : PplRoute::ProjectionCone;
  }
  if (route == PplRoute::Vertices) {
    PPL::Variables_Set vs;
    for (int j = 0; j < k; ++j) vs.insert(PPL::Variable(static_cast<PPL::dimension_type>(j)));
    ph.remove_space_dimensions(vs);
    out.route = "vertices";
  } else {
    ph = projection_by_cone(Z, d, k);
    out.route = "projection cone";
  }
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
