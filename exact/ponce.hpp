// exact/ponce.hpp — seed 004's methods evaluated exactly (docs/ponce.md): the same algorithm texts (algo/ponce_*.hpp)
// on exact numbers — GMP rationals, CGAL's exact LP solver over Q, intervals then CORE::Expr for the square roots of
// the round cones. Inputs are the doubles of the contacts file and the pyramid's double edges, taken as exact
// rationals. Never float/ code (docs/architecture.md).
#pragma once
#include <string>

#include "model/friction_pyramid.hpp"
#include "model/method.hpp"

namespace fcv::ex {

// §2.5 Lemma 1 on the planar wrenches, one reading, exactly (exact/ponce_lemma1_exactly.cpp).
bool ponce_lemma1_exactly(const std::string& reading, const ContactSet& cs, const Quad& q);
Method make_ponce_lemma1_exact(const std::string& reading);
// The same readings on the four contact normals of a solid (doubles as rationals).
bool ponce_lemma1_normals_exactly(const std::string& reading, const ContactSet& cs, const Quad& q);
Method make_ponce_lemma1_normals_exact(const std::string& reading);

// §2.6 Def. 6 (exact/ponce_theta_span_exactly.cpp): pyramids (GMP-exact dyadic determinants), round cones
// (interval filter, then CORE::Expr in an isolated child; Failed when CORE ends its process).
Verdict ponce_theta_span_pyramid_exactly(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q);
Verdict ponce_theta_span_round_exactly(const ContactSet& cs, const Quad& q);
Method make_ponce_theta_span_pyramid_exact(const ponce::PyramidSpec& spec);
Method make_ponce_theta_span_round_exact();

// Prop. 3 with constraints (2) (exact/ponce_concurrent_exactly.cpp), CGAL's solver over Q; a claim of FC comes with
// its certificate (docs/formats.md §Certificates: forces along the lines to the focus point, scaled by the cofactors).
struct ConcurrentExact {
  bool fc = false;
  bool theta_span = false;
  int pattern = -1;
  std::string certificate;  // JSON object of an fc claim ("" otherwise)
};
ConcurrentExact ponce_concurrent_exactly(const ponce::PyramidSpec& spec, bool open, const ContactSet& cs,
                                         const Quad& q);
Method make_ponce_concurrent_exact(const ponce::PyramidSpec& spec, bool open);

// Prop. 1 on the pyramids (exact/ponce_prop1_exactly.cpp), CGAL's solver over Q.
// With certificate: the JSON object of a claim of FC (docs/formats.md §Certificates), set when it returns true.
bool ponce_prop1_exactly(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q,
                         std::string* certificate = nullptr);
Method make_ponce_prop1_exact(const ponce::PyramidSpec& spec);

}  // namespace fcv::ex

#include <gmpxx.h>

#include <cstdint>

#include "algo/ponce_projection.hpp"

namespace fcv::ex {
// exact/ponce_projection_exactly.cpp: §3.2's projections over Q (CGAL's exact LP for every linear program).
ponce::ProjectionResult<mpq_class> ponce_projection_exactly(const ponce::GraspPolytope<mpq_class>& P,
                                                            ponce::ProjectionAlgorithm a);
// max c·x over A x + b ≤ 0 (x free), exactly, for the regions' LP (§3.3). `bland`: Bland's pricing rule, for the
// projections' degenerate programs, on which CGAL's default pricing stalls for minutes (it is several times slower on
// the regions' large LP, so it is not the default).
ponce::LpAnswer<mpq_class> ponce_lp_exact(const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                          const std::vector<mpq_class>& c, bool bland = false);
// exact/ponce_lp_filtered.cpp: the same answer, GLPK's double simplex proposing a basis that is certified over Q
// (primal and dual feasibility), CGAL's solver when the certificate fails.
struct LpFilterStats {
  std::uint64_t certified = 0, fallbacks = 0;
};
ponce::LpAnswer<mpq_class> ponce_lp_filtered(const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                             const std::vector<mpq_class>& c, LpFilterStats* stats = nullptr);
// exact/ponce_lp_qsopt.cpp: the same answer for the regions' LP (§3.3), QSopt_ex's exact simplex, its optimum and
// multipliers certified over Q (primal and dual feasibility, equal objectives), CGAL's solver when they are not.
ponce::LpAnswer<mpq_class> ponce_lp_qsopt(const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                          const std::vector<mpq_class>& c, LpFilterStats* stats = nullptr);
// The certificate it checks: x satisfies every row, y ≥ 0 (one multiplier per row), Σ y_i a_i = c and
// Σ y_i (−b_i) = c·x; then x is optimal (weak duality).
bool ponce_lp_certified(const std::vector<ponce::Halfspace<mpq_class>>& rows, const std::vector<mpq_class>& c,
                        const std::vector<mpq_class>& x, const std::vector<mpq_class>& y);
// exact/ponce_irredundant.cpp: §4.1.1's final step over Q (the candidates violated somewhere in the region of the
// others, first of each duplicate, in input order), by Clarkson's method with exact certificates.
struct IrredundantStats {
  std::uint64_t candidates = 0, facets = 0, rounds = 0, rays = 0, float_rays = 0, float_certificates = 0;
  std::uint64_t exact_lps = 0, full_lps = 0, vertex_tests = 0, vertex_redundant = 0, vertex_facets = 0;
};
std::vector<ponce::Halfspace<mpq_class>> irredundant_exactly(const std::vector<ponce::Halfspace<mpq_class>>& cand,
                                                             IrredundantStats* stats = nullptr);
}  // namespace fcv::ex
