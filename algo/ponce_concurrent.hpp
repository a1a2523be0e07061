// algo/ponce_concurrent.hpp — seed 004 §2.6 Proposition 3 with §3.1's constraints (2), on fixed contacts (fcv's
// quadruples; docs/ponce.md §Concurrent grasps), and §2.3 Proposition 1 on the pyramids; written once for every
// scalar, with the linear-programming solver as a parameter (the paper's Dantzig simplex in double, GLPK in double,
// CGAL's exact solver over Q).
//
// Concurrent test: (P3) the four pyramids θ-positively span R³ (algo/ponce_theta_span.hpp, literal reading), and
// (P1, concurrent case) for one of the 16 internal/external patterns σ ∈ {+1, −1}⁴ (σ_i = +1: the focus point x₀ in
// the internal cone at contact i; −1: in the external one) there is x₀ with
//   closed (as printed, constraints (2) with ≥):  σ_i (x₀ − p_i)·n_ij ≥ 0  for every face j of every pyramid i;
//   open   (Prop. 1's non-marginal reading):      σ_i (x₀ − p_i)·n_ij > 0, decided as  max t  s.t.
//          σ_i (x₀ − p_i)·n_ij ≥ t, t ≤ 1, and t* > 0.
// Patterns are tried in the order ++++, +++−, …, −−−− (bit i of the pattern number set: contact i external).
// Contract: sufficient for force closure (the paper: equilibrium with four non-zero forces, "and thus force closure"
// by Prop. 1 for the open reading). The closed reading also accepts x₀ on a contact (a zero force) and forces on the
// pyramid's boundary; the exact evaluation measures what that costs.
//
// Proposition 1 on the pyramids: non-marginal equilibrium, a strictly positive combination of all 4m edge wrenches
// (e, p_i × e) that is zero:  max t  s.t.  Σ λ w = 0, Σ λ = 1, λ ≥ t ≥ 0, and t* > 0. Contract: sufficient.
#pragma once
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <optional>
#include <vector>

#include "model/friction_pyramid.hpp"
#include "algo/ponce_theta_span.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::ponce {

// One constraint of the concurrent system: g·x₀ − [t] ≥ r.
template <class T>
struct FocusRow {
  V3<T> g;
  T r;
};

struct ConcurrentOutcome {
  bool fc = false;
  bool theta_span = false;
  int pattern = -1;  // the first pattern that succeeded
};

// A double of the pyramid in T; exact scalars cannot take a non-finite double (finite_pyramid()).
template <class T>
V3<T> to_t(const P3& a) {
  if constexpr (!std::is_same_v<T, double>)
    for (double x : a)
      if (!std::isfinite(x)) throw std::domain_error("a friction pyramid edge is not finite");
  return {T(a[0]), T(a[1]), T(a[2])};
}

// The rows of pattern σ: face normals n_ij = e_j × e_{j+1} evaluated in T from the (double) edges.
template <class T>
std::vector<FocusRow<T>> focus_rows(const std::array<std::vector<V3<T>>, 4>& edges, const std::array<V3<T>, 4>& p,
                                    int pattern) {
  std::vector<FocusRow<T>> rows;
  for (int i = 0; i < 4; ++i) {
    const T s = (pattern >> i) & 1 ? T(-1) : T(1);
    const auto& e = edges[i];
    for (std::size_t j = 0; j < e.size(); ++j) {
      const V3<T> nij = cross_of(e[j], e[(j + 1) % e.size()]);
      FocusRow<T> r;
      for (int d = 0; d < 3; ++d) r.g[d] = s * nij[d];
      r.r = r.g[0] * p[i][0] + r.g[1] * p[i][1] + r.g[2] * p[i][2];
      rows.push_back(r);
    }
  }
  return rows;
}

// Solver concept: bool solve(const std::vector<FocusRow<T>>& rows, bool open, V3<T>* x0) — closed: feasible; open:
// the optimum t* of max t is > 0. x0 (may be null) receives the focus point found.
template <class T, class Solver>
ConcurrentOutcome concurrent_test(const ContactSet& cs, const Quad& q, const PyramidSpec& spec, bool open,
                                  Solver&& solve, V3<T>* x0 = nullptr) {
  std::array<std::vector<V3<T>>, 4> edges;
  std::array<V3<T>, 4> p;
  for (int i = 0; i < 4; ++i) {
    const Contact& c = cs.contacts[q[i]];
    for (const auto& e : pyramid_of(c, cs.mu, spec).edges) edges[i].push_back(to_t<T>(e));
    p[i] = {T(c.p[0]), T(c.p[1]), T(c.p[2])};
  }
  ConcurrentOutcome out;
  out.theta_span = theta_span_pyramid(edges);
  if (!out.theta_span) return out;
  for (int pattern = 0; pattern < 16; ++pattern) {
    if (solve(focus_rows(edges, p, pattern), open, x0)) {
      out.fc = true;
      out.pattern = pattern;
      return out;
    }
  }
  return out;
}

// The 4m edge wrenches of a quadruple in T (edges from the double pyramid; torques p × e evaluated in T).
template <class T>
std::vector<std::array<T, 6>> edge_wrenches(const ContactSet& cs, const Quad& q, const PyramidSpec& spec) {
  std::vector<std::array<T, 6>> w;
  for (int i = 0; i < 4; ++i) {
    const Contact& c = cs.contacts[q[i]];
    const V3<T> p = {T(c.p[0]), T(c.p[1]), T(c.p[2])};
    for (const auto& ed : pyramid_of(c, cs.mu, spec).edges) {
      const V3<T> e = to_t<T>(ed);
      const V3<T> m = cross_of(p, e);
      w.push_back({e[0], e[1], e[2], m[0], m[1], m[2]});
    }
  }
  return w;
}

}  // namespace fcv::ponce
