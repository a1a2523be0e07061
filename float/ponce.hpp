// float/ponce.hpp — seed 004's faithful float methods (docs/ponce.md), one make_…() per method file. Their exact
// evaluations live in exact/ (exact/ponce.hpp) and are joined to them in harness/registry.cpp.
#pragma once
#include <string>

#include "model/friction_pyramid.hpp"
#include "model/method.hpp"

namespace fcv::flt {

// float/ponce_lemma1.cpp: §2.5 Lemma 1 on the planar wrenches; reading "cofactors", "combination" or "trihedron".
Method make_ponce_lemma1(const std::string& reading);
Method make_ponce_lemma1_normals(const std::string& reading);  // on the four contact normals of a solid
// float/ponce_theta_span.cpp: §2.6 Def. 6 on the normals, pyramids (literal reading) or round cones (fcv's procedure).
Method make_ponce_theta_span_pyramid(const ponce::PyramidSpec& spec);
Method make_ponce_theta_span_round();
// float/ponce_concurrent.cpp: Prop. 3 with constraints (2), closed or open, the paper's Dantzig simplex (EPS 1e-6).
Method make_ponce_concurrent(const ponce::PyramidSpec& spec, bool open);
// float/ponce_prop1.cpp: Prop. 1 (non-marginal equilibrium) on the pyramids, the paper's Dantzig simplex.
Method make_ponce_prop1(const ponce::PyramidSpec& spec);

}  // namespace fcv::flt

#include "algo/ponce_projection.hpp"

namespace fcv::flt {
// float/ponce_projection.cpp: §3.2's projections in double (the paper's Dantzig simplex for every LP).
ponce::ProjectionResult<double> ponce_projection(const ponce::GraspPolytope<double>& P, ponce::ProjectionAlgorithm a);
// The same routine on max c·x over A x + b ≤ 0 (x free), for the regions' LP (§3.3).
ponce::LpAnswer<double> ponce_lp(const std::vector<ponce::Halfspace<double>>& rows, const std::vector<double>& c);
}  // namespace fcv::flt
