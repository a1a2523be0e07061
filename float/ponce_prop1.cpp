// float/ponce_prop1.cpp — method `ponce-prop1-inscribed-4`: seed 004 §2.3 Proposition 1 (non-marginal equilibrium
// ⇒ force closure) as a predicate on the inscribed 4-sided pyramids (algo/ponce_concurrent.hpp): max t over
// Σ λ w = 0, Σ λ = 1, λ ≥ t ≥ 0 by the paper's Dantzig simplex (EPS = 1e-6), FC when t* > 0, in IEEE double.
// Contract: sufficient for force closure. Compiled with -ffp-contract=off.
#include "algo/dantzig_simplex.hpp"
#include "algo/ponce_concurrent.hpp"
#include "float/ponce.hpp"

namespace fcv::flt {

Method make_ponce_prop1(const ponce::PyramidSpec& spec) {
  Method m;
  m.info = {"ponce-prop1-" + ponce::pyramid_label(spec), Tier::Float, Contract::Sufficient, Domain::SpatialFrictional,
            "seed 004 §2.3 Prop. 1, non-marginal equilibrium of the " + ponce::pyramid_label(spec) +
                " pyramids' edge wrenches, Dantzig simplex EPS 1e-6, double",
            {"spatial-float", "ponce", "prop1"}};
  m.decide = batch_of_verdicts([spec](const ContactSet& cs, const Quad& q) {
    using namespace ponce;
    const auto w = edge_wrenches<double>(cs, q, spec);
    const std::size_t k = w.size();
    // variables λ_1..λ_k, t (all ≥ 0): rows Σ λ w_d = 0 (6), Σ λ = 1, λ_j − t ≥ 0
    std::vector<LpRow> rows;
    for (int d = 0; d < 6; ++d) {
      LpRow r{std::vector<double>(k + 1, 0.0), RowKind::EQ, 0.0};
      for (std::size_t j = 0; j < k; ++j) r.a[j] = w[j][d];
      rows.push_back(r);
    }
    LpRow sum{std::vector<double>(k + 1, 1.0), RowKind::EQ, 1.0};
    sum.a[k] = 0.0;
    rows.push_back(sum);
    for (std::size_t j = 0; j < k; ++j) {
      LpRow r{std::vector<double>(k + 1, 0.0), RowKind::GE, 0.0};
      r.a[j] = 1.0;
      r.a[k] = -1.0;
      rows.push_back(r);
    }
    std::vector<double> c(k + 1, 0.0);
    c[k] = 1.0;
    const LpResult res = dantzig_simplex(c, rows);
    return res.status == LpStatus::Optimal && res.value > 0.0 ? Verdict::FC : Verdict::NotFC;
  });
  m.concurrent = true;
  return m;
}

}  // namespace fcv::flt
