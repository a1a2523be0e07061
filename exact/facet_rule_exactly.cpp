// exact/facet_rule_exactly.cpp — see facet_rule_exactly.hpp.
#include "exact/facet_rule_exactly.hpp"

#include <gmpxx.h>

namespace fcv::ex {

bool facet_rule_exactly(const ContactSet& cs, const Quad& q, FacetRule rule, double tol) {
  mpq_class w[4][3];
  for (int i = 0; i < 4; ++i) {
    const Contact& c = cs.contacts[q[static_cast<std::size_t>(i)]];
    const mpq_class px(c.p[0]), py(c.p[1]), nx(c.n[0]), ny(c.n[1]);
    w[i][0] = nx;
    w[i][1] = ny;
    w[i][2] = px * ny - py * nx;
  }
  static const int facet[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};
  const mpq_class t(tol), t2 = t * t;
  for (const auto& f : facet) {
    mpq_class e1[3], e2[3], a[3];
    for (int k = 0; k < 3; ++k) e1[k] = w[f[1]][k] - w[f[0]][k], e2[k] = w[f[2]][k] - w[f[0]][k];
    a[0] = e1[1] * e2[2] - e1[2] * e2[1];
    a[1] = e1[2] * e2[0] - e1[0] * e2[2];
    a[2] = e1[0] * e2[1] - e1[1] * e2[0];
    mpq_class b = a[0] * w[f[0]][0] + a[1] * w[f[0]][1] + a[2] * w[f[0]][2];
    const mpq_class side = a[0] * w[f[3]][0] + a[1] * w[f[3]][1] + a[2] * w[f[3]][2] - b;
    if (sgn(side) == 0) return false;  // flat: qhull fails, the peers answer "not FC"
    if (sgn(side) > 0) {
      for (auto& x : a) x = -x;
      b = -b;
    }
    // the origin's signed distance is d = −b/‖a‖ (< 0 inside); compare without square roots
    const mpq_class na2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    switch (rule) {
      case FacetRule::Closed:
        if (sgn(b) < 0) return false;  // d > 0
        break;
      case FacetRule::StrictAtLeast:
        if (sgn(b) <= 0 || b * b < t2 * na2) return false;  // d ≥ 0, or |d| < tol
        break;
      case FacetRule::WithinTolerance:
        if (sgn(b) < 0 && b * b > t2 * na2) return false;  // d > tol
        break;
    }
  }
  return true;
}

}  // namespace fcv::ex
