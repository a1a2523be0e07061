// model/wrench.hpp — planar frictionless wrenches (docs/background.md).
// The wrench of a contact at p with inward normal n is w = (n_x, n_y, p_x n_y − p_y n_x) ∈ R³.
// Float code computes it in its own scalar (float/); exact code needs it exactly. PlanarWrenchExpr keeps the
// torque as the unevaluated expression a·b − c·d over doubles, so any exact tier can evaluate it without rounding,
// and the same expression also carries a wrench whose torque is an already-rounded double t (a=t, b=1, c=d=0).
#pragma once
#include <vector>

#include "model/contacts.hpp"

namespace fcv {

struct PlanarWrenchExpr {
  double fx, fy;        // force part, exact doubles
  double a, b, c, d;    // torque = a*b − c*d, exactly
};

// Exact wrench of a planar contact: torque p_x n_y − p_y n_x.
inline PlanarWrenchExpr exact_wrench_expr(const Contact& k) {
  return {k.n[0], k.n[1], k.p[0], k.n[1], k.p[1], k.n[0]};
}

// A wrench whose three coordinates are given doubles (for example a float method's rounded wrench).
inline PlanarWrenchExpr given_wrench_expr(double fx, double fy, double t) { return {fx, fy, t, 1.0, 0.0, 0.0}; }

inline std::vector<PlanarWrenchExpr> exact_wrench_exprs(const ContactSet& cs) {
  std::vector<PlanarWrenchExpr> w;
  w.reserve(cs.size());
  for (const auto& k : cs.contacts) w.push_back(exact_wrench_expr(k));
  return w;
}

// A wrench as rounded by a float method: three doubles.
struct FloatWrench {
  double fx, fy, t;
};

inline std::vector<PlanarWrenchExpr> given_wrench_exprs(const std::vector<FloatWrench>& fw) {
  std::vector<PlanarWrenchExpr> w;
  w.reserve(fw.size());
  for (const auto& f : fw) w.push_back(given_wrench_expr(f.fx, f.fy, f.t));
  return w;
}

}  // namespace fcv
