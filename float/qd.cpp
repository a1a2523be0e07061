// float/qd.cpp — method `qd`: the Q-distance test (Zhu, Ding & Wang, IEEE T-RA 19(6), 2003; Zhu & Wang, T-RA 19(4),
// 2003), the thesis' QD columns of Tables 4.1–4.3 (docs/background.md §Q-distance). Contract: decides FC, four planar frictionless
// contacts, IEEE double, -ffp-contract=off.
//
// The Q-distance of the origin to the convex hull W of the wrenches, with respect to a convex set Q that holds the
// origin in its interior, is negative exactly when the origin is interior to W (FC). Here:
//  * Q = the cube [−1, 1]³ in wrench coordinates (f_x, f_y, τ); its support function is h_Q(a) = |a_x|+|a_y|+|a_z|.
//  * W = conv{w1..w4}, a tetrahedron, in H-representation: for each facet (the three wrenches other than w_m),
//    a = (w_j − w_i) × (w_k − w_i), b = a·w_i, oriented so that w_m satisfies a·w_m < b (a·x ≤ b inside).
//  * When the origin is interior, the Q-penetration depth is max{t : tQ ⊆ W} = min_f b_f / h_Q(a_f), and
//    QD = −min_f b_f / h_Q(a_f) < 0. Otherwise QD = max_f (−b_f / h_Q(a_f)) ≥ 0, the largest facet violation (a lower
//    bound of the Q-distance; the test uses only its sign).
//  * A flat tetrahedron (a·w_m = b for some facet) has no interior: QD = 0, not FC.
// FC ⇔ QD < 0. For the attribution of its faults the same steps run exactly (CGAL::Mpzf, exact/qd_exactly.cpp): there the verdict is
// taken as sign(b_f / h_Q(a_f)) = sign(b_f), since h_Q(a_f) > 0 whenever the facet is not flat.
#include <vector>

#include "float/planar_methods.hpp"

namespace {
#include "algo/qd_algorithm.hpp"

void run_all(const fcv::ContactSet& cs, fcv::BitVec& out, const fcv::Progress& progress) {
  std::vector<W3<double>> w;
  for (const auto& c : cs.contacts) w.push_back(wrench<double>(c));
  fcv::for_each_quad_colex(static_cast<std::uint32_t>(w.size()), out, progress,
                           [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                             const W3<double> four[4] = {w[i], w[j], w[k], w[l]};
                             return q_distance(four) < 0;
                           });
}

bool decide(const fcv::ContactSet& cs, const fcv::Quad& q) { return qd_fc<double>(cs, q); }

std::vector<fcv::FloatWrench> float_wrenches(const fcv::ContactSet& cs) {
  std::vector<fcv::FloatWrench> out;
  for (const auto& c : cs.contacts) {
    const W3<double> v = wrench<double>(c);
    out.push_back({v.x, v.y, v.z});
  }
  return out;
}

}  // namespace

namespace fcv::flt {
Method make_qd() {
  Method m = planar_method({"qd", Tier::Float, Contract::DecidesFC, Domain::PlanarFrictionless,
                            "Q-distance test, Zhu, Ding & Wang 2003 (thesis' QD), double",
                            {"planar-float", "report", "family:qd", "thesis"}},
                           decide, run_all);
  m.rounded_wrenches = float_wrenches;
  return m;
}
}  // namespace fcv::flt
