// exact/planar_fc_gmp.cpp — see planar_fc_gmp.hpp.
#include "exact/planar_fc_gmp.hpp"

#include "model/stage_tally.hpp"
#include "model/exact_number.hpp"

namespace fcv::ex {

namespace {
using Row = std::array<mpq_class, 3>;

int det3_sign(const Row& a, const Row& b, const Row& c) {
  mpq_class m0 = b[1] * c[2] - b[2] * c[1];
  mpq_class m1 = b[0] * c[2] - b[2] * c[0];
  mpq_class m2 = b[0] * c[1] - b[1] * c[0];
  mpq_class d = a[0] * m0 - a[1] * m1 + a[2] * m2;
  stage_add(&StageTally::gmp);
  return sgn(d);
}
}  // namespace

PlanarGmp::PlanarGmp(const std::vector<PlanarWrenchExpr>& w) {
  w_.reserve(w.size());
  for (const auto& e : w) {
    mpq_class t = exact_q(e.a) * exact_q(e.b) - exact_q(e.c) * exact_q(e.d);
    w_.push_back(Row{exact_q(e.fx), exact_q(e.fy), t});
  }
}

bool PlanarGmp::fc(const Quad& q) const {
  const Row& w0 = w_[q[0]];
  const Row& w1 = w_[q[1]];
  const Row& w2 = w_[q[2]];
  const Row& w3 = w_[q[3]];
  const int c0 = det3_sign(w1, w2, w3);
  if (c0 == 0) return false;
  const int c1 = -det3_sign(w0, w2, w3);
  if (c1 != c0) return false;
  const int c2 = det3_sign(w0, w1, w3);
  if (c2 != c0) return false;
  const int c3 = -det3_sign(w0, w1, w2);
  return c3 == c0;
}

void PlanarGmp::run_all(BitVec& out, const Progress& progress) const {
  for_each_quad_colex(static_cast<std::uint32_t>(w_.size()), out, progress,
                      [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                        return fc(Quad{i, j, k, l});
                      });
}

bool planar_fc_gmp(const ContactSet& cs, const Quad& q) {
  std::vector<PlanarWrenchExpr> w{exact_wrench_expr(cs.contacts[q[0]]), exact_wrench_expr(cs.contacts[q[1]]),
                                  exact_wrench_expr(cs.contacts[q[2]]), exact_wrench_expr(cs.contacts[q[3]])};
  return PlanarGmp(w).fc(Quad{0, 1, 2, 3});
}

void planar_fc_gmp_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  PlanarGmp(exact_wrench_exprs(cs)).run_all(out, progress);
}

Method make_exact_gmp() {
  return planar_method({"exact-gmp", Tier::Exact, Contract::DecidesFC, Domain::PlanarFrictionless,
                        "docs/background.md, seed 004 Lemma 1: plain GMP cofactors", {"planar-exact"}},
                       planar_fc_gmp, planar_fc_gmp_all);
}
}  // namespace fcv::ex
