// exact/planar_fc_gmp.hpp — method `exact-gmp`: the plain GMP path of the exact positive-span decision.
// Source: docs/background.md / seed 004 Lemma 1 (four wrenches positively span R³ ⇔ the four signed cofactors
// (−1)^i det(W without row i) are non-zero and of one sign). Contract: decides FC, planar frictionless, four contacts.
// Every wrench coordinate is an mpq_class computed exactly from the contact doubles (torque p_x n_y − p_y n_x);
// each quadruple evaluates its four 3×3 determinants from scratch. Slow and obviously right: the reference the
// fast path (`exact`, planar_fc_memo) is checked against. Shares no arithmetic code with the fast path.
#pragma once
#include <gmpxx.h>

#include <array>
#include <vector>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"
#include "model/wrench.hpp"

namespace fcv::ex {

class PlanarGmp {
 public:
  explicit PlanarGmp(const std::vector<PlanarWrenchExpr>& w);
  bool fc(const Quad& q) const;
  void run_all(BitVec& out, const Progress& progress) const;

 private:
  std::vector<std::array<mpq_class, 3>> w_;
};

bool planar_fc_gmp(const ContactSet& cs, const Quad& q);
void planar_fc_gmp_all(const ContactSet& cs, BitVec& out, const Progress& progress);

Method make_exact_gmp();  // the method `exact-gmp`

}  // namespace fcv::ex
