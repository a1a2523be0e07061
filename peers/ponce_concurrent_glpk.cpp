// peers/ponce_concurrent_glpk.cpp — methods `ponce-concurrent-closed-glpk` and `ponce-concurrent-open-glpk`: seed
// 004 Prop. 3 with constraints (2) (algo/ponce_concurrent.hpp) in double, each of the 16 linear programs solved by
// GLPK's primal simplex in double (glp_simplex, default tolerances, presolver off) — what a user would pick instead
// of the paper's Numerical-Recipes routine. Contract: sufficient for force closure. Exact evaluation: the same
// algorithm over Q (exact/ponce_concurrent_exactly.cpp).
#include <glpk.h>

#include <mutex>

#include "algo/ponce_concurrent.hpp"
#include "peers/ponce.hpp"

namespace fcv {

namespace {
// Closed: feasibility of g·x₀ ≥ r (x₀ free). Open: max t s.t. g·x₀ − t ≥ r, t ≤ 1, strict when t* > 0.
// GLPK keeps its environment in process-wide state: one problem at a time.
std::mutex glpk_mutex;
bool solve_glpk(const std::vector<ponce::FocusRow<double>>& rows, bool open, ponce::V3<double>*) {
  std::lock_guard<std::mutex> lock(glpk_mutex);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  const int nc = open ? 4 : 3;
  glp_add_cols(lp, nc);
  for (int j = 1; j <= 3; ++j) glp_set_col_bnds(lp, j, GLP_FR, 0.0, 0.0);
  if (open) {
    glp_set_col_bnds(lp, 4, GLP_UP, 0.0, 1.0);
    glp_set_obj_coef(lp, 4, 1.0);
  }
  glp_add_rows(lp, static_cast<int>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int ri = static_cast<int>(r) + 1;
    glp_set_row_bnds(lp, ri, GLP_LO, rows[r].r, 0.0);
    int ind[5] = {0, 1, 2, 3, 4};
    double val[5] = {0.0, rows[r].g[0], rows[r].g[1], rows[r].g[2], -1.0};
    glp_set_mat_row(lp, ri, nc, ind, val);
  }
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  const int rc = glp_simplex(lp, &parm);
  bool ok = false;
  if (rc == 0) {
    const int st = glp_get_status(lp);
    if (!open) ok = st == GLP_OPT || st == GLP_FEAS || st == GLP_UNBND;
    else ok = st == GLP_OPT && glp_get_obj_val(lp) > 0.0;
  }
  glp_delete_prob(lp);
  return ok;
}
}  // namespace

Method make_ponce_concurrent_glpk(bool open) {
  const std::string reading = open ? "open" : "closed";
  const ponce::PyramidSpec spec;
  Method m;
  m.info = {"ponce-concurrent-" + reading + "-glpk", Tier::Float, Contract::Sufficient, Domain::SpatialFrictional,
            "seed 004 Prop. 3 + constraints (2), " + reading + ", inscribed-4 pyramids, GLPK glp_simplex in double",
            {"spatial-float", "ponce", "concurrent", "peer-lp"}};
  m.decide = batch_of_verdicts([spec, open](const ContactSet& cs, const Quad& q) {
    return ponce::concurrent_test<double>(cs, q, spec, open, solve_glpk).fc ? Verdict::FC : Verdict::NotFC;
  });
  return m;
}

}  // namespace fcv
