// float/ponce_concurrent.cpp — methods `ponce-concurrent-closed` and `ponce-concurrent-open`: seed 004 §2.6
// Proposition 3 with §3.1's constraints (2) on the four fixed contacts (algo/ponce_concurrent.hpp), inscribed
// 4-sided pyramids aligned with the face axes (§4), the 16 internal/external patterns, each linear program solved by
// the paper's routine (algo/dantzig_simplex.hpp: Dantzig's rule, EPS = 1e-6), all in IEEE double. Contract:
// sufficient for force closure. Compiled with -ffp-contract=off. Exact evaluation: exact/ponce_concurrent_exactly.cpp.
#include "algo/dantzig_simplex.hpp"
#include "algo/ponce_concurrent.hpp"
#include "float/ponce.hpp"

namespace fcv::flt {

namespace {
// x₀ = x⁺ − x⁻ (the routine takes x ≥ 0), t the margin of the open reading.
bool solve_nr(const std::vector<ponce::FocusRow<double>>& rows, bool open, ponce::V3<double>* x0) {
  using namespace ponce;
  std::vector<LpRow> lp;
  for (const auto& r : rows) {
    LpRow row;
    row.a = {r.g[0], r.g[1], r.g[2], -r.g[0], -r.g[1], -r.g[2], open ? -1.0 : 0.0};
    row.kind = RowKind::GE;
    row.b = r.r;
    lp.push_back(row);
  }
  if (open) lp.push_back(LpRow{{0, 0, 0, 0, 0, 0, 1.0}, RowKind::LE, 1.0});
  const std::vector<double> c = {0, 0, 0, 0, 0, 0, open ? 1.0 : 0.0};
  const LpResult res = dantzig_simplex(c, lp);
  if (res.status == LpStatus::Infeasible) return false;
  if (open && !(res.status == LpStatus::Optimal && res.value > 0.0)) return false;
  if (x0 && res.status == LpStatus::Optimal)
    for (int d = 0; d < 3; ++d) (*x0)[d] = res.x[d] - res.x[3 + d];
  return true;
}
}  // namespace

Method make_ponce_concurrent(const ponce::PyramidSpec& spec, bool open) {
  const std::string reading = open ? "open" : "closed";
  const bool dflt = spec.m == 4 && !spec.circumscribed && !spec.half_step;
  Method m;
  m.info = {"ponce-concurrent-" + reading + (dflt ? "" : "-" + ponce::pyramid_label(spec)), Tier::Float,
            Contract::Sufficient, Domain::SpatialFrictional,
            "seed 004 §2.6 Prop. 3 + §3.1 constraints (2), " + reading + ", " + ponce::pyramid_label(spec) +
                " pyramids, 16 patterns, Dantzig simplex EPS 1e-6, double",
            {"spatial-float", "ponce", "concurrent"}};
  m.decide = batch_of_verdicts([spec, open](const ContactSet& cs, const Quad& q) {
    return ponce::concurrent_test<double>(cs, q, spec, open, solve_nr).fc ? Verdict::FC : Verdict::NotFC;
  });
  m.concurrent = true;
  m.persists_label = "algorithmic";
  return m;
}

}  // namespace fcv::flt
