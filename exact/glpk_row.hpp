// exact/glpk_row.hpp — one row a·x ≤ ub of a GLPK problem from a dense double vector (the float stage of the
// filtered exact LPs, exact/ponce_lp_filtered.cpp and exact/ponce_irredundant.cpp).
#pragma once
#include <glpk.h>

#include <vector>

namespace fcv::ex {

inline void set_glpk_row(glp_prob* lp, int ri, const std::vector<double>& a, double ub) {
  std::vector<int> ind(a.size() + 1);
  std::vector<double> val(a.size() + 1);
  int nz = 0;
  for (std::size_t j = 0; j < a.size(); ++j)
    if (a[j] != 0) {
      ++nz;
      ind[static_cast<std::size_t>(nz)] = static_cast<int>(j) + 1;
      val[static_cast<std::size_t>(nz)] = a[j];
    }
  glp_set_mat_row(lp, ri, nz, ind.data(), val.data());
  glp_set_row_bnds(lp, ri, GLP_UP, 0.0, ub);
}

}  // namespace fcv::ex
