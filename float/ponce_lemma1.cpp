// float/ponce_lemma1.cpp — methods `ponce-lemma1-cofactors`, `ponce-lemma1-combination`, `ponce-lemma1-trihedron`:
// seed 004 §2.5 Lemma 1 in its three statements (algo/ponce_lemma1.hpp, docs/ponce.md §Lemma 1), faithful in IEEE
// double, applied to the four planar wrenches of a frictionless planar quadruple (four vectors of R³; they
// positively span R³ exactly when the grasp is force closure). Contract: decides FC. Scalar: double,
// -ffp-contract=off. Their exact evaluation is exact/ponce_lemma1_exactly.cpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "float/ponce.hpp"
#include "model/wrench.hpp"

namespace {
#include "algo/ponce_lemma1.hpp"

L1Reading reading_of(const std::string& r) {
  if (r == "cofactors") return L1Reading::Cofactors;
  if (r == "combination") return L1Reading::Combination;
  if (r == "trihedron") return L1Reading::Trihedron;
  throw std::invalid_argument("ponce-lemma1: unknown reading '" + r + "'");
}

bool decide_one(L1Reading r, const fcv::ContactSet& cs, const fcv::Quad& q) {
  const L1Vec<double> u[4] = {l1_planar_wrench<double>(cs.contacts[q[0]]), l1_planar_wrench<double>(cs.contacts[q[1]]),
                              l1_planar_wrench<double>(cs.contacts[q[2]]), l1_planar_wrench<double>(cs.contacts[q[3]])};
  return lemma1(r, u);
}
}  // namespace

namespace fcv::flt {

Method make_ponce_lemma1(const std::string& reading) {
  const L1Reading r = reading_of(reading);
  const std::string sentence = reading == "cofactors"     ? "statement (2), cofactor signs"
                               : reading == "combination" ? "Prop. 2's proof, -u1 as a positive combination"
                                                          : "statement (3), -u_i inside the trihedron";
  Method m = planar_method(
      {"ponce-lemma1-" + reading, Tier::Float, Contract::DecidesFC, Domain::PlanarFrictionless,
       "seed 004 §2.5 Lemma 1, " + sentence + ", on the planar wrenches, double", {"planar-float", "ponce", "lemma1"}},
      [r](const ContactSet& cs, const Quad& q) { return decide_one(r, cs, q); },
      [r](const ContactSet& cs, BitVec& out, const Progress& progress) {
        std::vector<L1Vec<double>> w;
        w.reserve(cs.size());
        for (const auto& c : cs.contacts) w.push_back(l1_planar_wrench<double>(c));
        for_each_quad_colex(static_cast<std::uint32_t>(w.size()), out, progress,
                            [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                              const L1Vec<double> u[4] = {w[i], w[j], w[k], w[l]};
                              return lemma1(r, u);
                            });
      });
  m.rounded_wrenches = [](const ContactSet& cs) {
    std::vector<FloatWrench> out;
    for (const auto& c : cs.contacts) {
      const auto v = l1_planar_wrench<double>(c);
      out.push_back({v.v[0], v.v[1], v.v[2]});
    }
    return out;
  };
  return m;
}

}  // namespace fcv::flt
