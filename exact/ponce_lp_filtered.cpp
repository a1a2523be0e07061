// exact/ponce_lp_filtered.cpp — the exact linear programs of seed 004's projections (docs/ponce.md §Projection,
// "Exact tier"): max c·x over { A x + b ≤ 0 }, x free, decided exactly, as a filtered predicate (CGAL's idea, a float
// stage whose answer is certified exactly or discarded). GLPK's simplex in double only proposes an optimal basis;
// the answer is then computed over Q from the integer rows and accepted only when it is certified:
//   primal — the basic columns solve the active rows exactly (the nonbasic free columns at 0), and every row holds;
//   dual   — the active rows' multipliers, solved exactly, are ≥ 0, and the reduced cost of each nonbasic free
//            column is exactly 0.
// Both together prove optimality (weak duality). Any other outcome (GLPK not optimal, a singular basis, a failed
// check) goes to CGAL's exact solver (ponce_lp_exact), so the answer never depends on the float stage.
#include <glpk.h>

#include <mutex>

#include "exact/glpk_row.hpp"
#include "exact/integer_rows.hpp"
#include "exact/ponce.hpp"

namespace fcv::ex {

namespace {

std::mutex glpk_mutex;  // GLPK's environment is per thread at best; fcv serialises every use

}  // namespace

ponce::LpAnswer<mpq_class> ponce_lp_filtered(const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                             const std::vector<mpq_class>& c, LpFilterStats* stats) {
  const int n = static_cast<int>(c.size());
  std::vector<IRow> R;
  for (const auto& h : rows) R.push_back(primitive_row(h));
  std::vector<int> rs, cs;  // GLPK's basis: row and column statuses
  bool optimal = false;
  {
    std::lock_guard<std::mutex> lock(glpk_mutex);
    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MAX);
    glp_add_cols(lp, n);
    double cm = 0;
    for (const auto& x : c) cm = std::max(cm, std::fabs(x.get_d()));
    for (int j = 1; j <= n; ++j) {
      glp_set_col_bnds(lp, j, GLP_FR, 0.0, 0.0);
      glp_set_obj_coef(lp, j, cm > 0 ? c[static_cast<std::size_t>(j - 1)].get_d() / cm : 0.0);
    }
    glp_add_rows(lp, static_cast<int>(R.size()));
    std::vector<int> ind(static_cast<std::size_t>(n) + 1);
    std::vector<double> val(static_cast<std::size_t>(n) + 1);
    for (std::size_t r = 0; r < R.size(); ++r) {
      std::vector<double> a;
      double b = 0;
      const int ri = static_cast<int>(r) + 1;
      if (!scaled_double_row(R[r], a, b)) {  // 0·x + b ≤ 0: a constant row
        glp_set_row_bnds(lp, ri, GLP_FR, 0.0, 0.0);
        continue;
      }
      set_glpk_row(lp, ri, a, -b);
    }
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;
    if (glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT) {
      optimal = true;
      for (std::size_t r = 0; r < R.size(); ++r) rs.push_back(glp_get_row_stat(lp, static_cast<int>(r) + 1));
      for (int j = 1; j <= n; ++j) cs.push_back(glp_get_col_stat(lp, j));
    }
    glp_delete_prob(lp);
  }
  auto fallback = [&] {
    if (stats) ++stats->fallbacks;
    return ponce_lp_exact(rows, c, true);
  };
  for (const auto& r : R) {  // a constant row decides feasibility alone
    bool zero = true;
    for (const auto& x : r.a) zero = zero && sgn(x) == 0;
    if (zero && sgn(r.b) > 0) return ponce::LpAnswer<mpq_class>{};  // infeasible
  }
  if (!optimal) return fallback();
  std::vector<std::size_t> act, basic, free_nonbasic;
  for (std::size_t r = 0; r < R.size(); ++r)
    if (rs[r] != GLP_BS) act.push_back(r);
  for (int j = 0; j < n; ++j) (cs[static_cast<std::size_t>(j)] == GLP_BS ? basic : free_nonbasic).push_back(static_cast<std::size_t>(j));
  if (act.size() != basic.size()) return fallback();
  const std::size_t k = act.size();
  // primal: A[act][basic] x_basic = −b[act], the nonbasic free columns at 0
  std::vector<std::vector<mpq_class>> M(k, std::vector<mpq_class>(k));
  std::vector<mpq_class> rhs(k), xb;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) M[i][j] = R[act[i]].a[basic[j]];
    rhs[i] = -R[act[i]].b;
  }
  if (!solve_square_q(M, rhs, xb)) return fallback();
  std::vector<mpq_class> x(static_cast<std::size_t>(n), mpq_class(0));
  for (std::size_t j = 0; j < k; ++j) x[basic[j]] = xb[j];
  for (const auto& r : R) {
    mpq_class s = r.b;
    for (int j = 0; j < n; ++j)
      if (sgn(x[static_cast<std::size_t>(j)]) != 0) s += r.a[static_cast<std::size_t>(j)] * x[static_cast<std::size_t>(j)];
    if (sgn(s) > 0) return fallback();
  }
  // dual: A[act][basic]ᵀ y = c[basic], y ≥ 0, and c_j = A[act][j]ᵀ y on the nonbasic free columns
  std::vector<std::vector<mpq_class>> Mt(k, std::vector<mpq_class>(k));
  std::vector<mpq_class> cb(k), y;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) Mt[i][j] = M[j][i];
    cb[i] = c[basic[i]];
  }
  if (!solve_square_q(Mt, cb, y)) return fallback();
  for (const auto& v : y)
    if (sgn(v) < 0) return fallback();
  for (const std::size_t j : free_nonbasic) {
    mpq_class s = c[j];
    for (std::size_t i = 0; i < k; ++i) s -= R[act[i]].a[j] * y[i];
    if (sgn(s) != 0) return fallback();
  }
  ponce::LpAnswer<mpq_class> a;
  a.status = ponce::LpAnswer<mpq_class>::Optimal;
  a.value = 0;
  for (int j = 0; j < n; ++j) a.value += c[static_cast<std::size_t>(j)] * x[static_cast<std::size_t>(j)];
  a.x = x;
  if (stats) ++stats->certified;
  return a;
}

}  // namespace fcv::ex
