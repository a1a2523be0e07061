// float/ponce_lemma1.cpp — methods `ponce-lemma1-cofactors`, `ponce-lemma1-combination`, `ponce-lemma1-trihedron`:
// seed 004 §2.5 Lemma 1 in its three statements (algo/ponce_lemma1.hpp, docs/ponce.md §Lemma 1), faithful in IEEE
// double, applied to the four planar wrenches of a frictionless planar quadruple (four vectors of R³; they
// positively span R³ exactly when the grasp is force closure). Contract: decides FC. And
// `ponce-lemma1-{cofactors,combination,trihedron}-normals`: the same readings on the four contact normals of a solid.
// Contract: decides the property "the normals positively span R³". Scalar: double, -ffp-contract=off. Their exact
// evaluation is exact/ponce_lemma1_exactly.cpp.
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

// A contact's normal as a vector of R³ (3D contacts: Lemma 1 on the four normals, docs/ponce.md §Lemma 1).
L1Vec<double> normal_of(const fcv::Contact& c) { return L1Vec<double>{{c.n[0], c.n[1], c.n[2]}}; }

std::string sentence_of(const std::string& reading) {
  return reading == "cofactors"     ? "statement (2), cofactor signs"
         : reading == "combination" ? "Prop. 2's proof, -u1 as a positive combination"
                                    : "statement (3), -u_i inside the trihedron";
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
  const std::string sentence = sentence_of(reading);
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

// The same three readings on the four contact normals of a solid (3D): "the forces positively span R³". That is
// Lemma 1 applied where §2.5 applies it to a frictionless spatial grasp's forces; it is a property of its own
// (not force closure), judged by the oracle `lp-normals`.
Method make_ponce_lemma1_normals(const std::string& reading) {
  const L1Reading r = reading_of(reading);
  Method m;
  m.info = {"ponce-lemma1-" + reading + "-normals", Tier::Float, Contract::DecidesFC, Domain::SpatialFrictional,
            "seed 004 §2.5 Lemma 1, " + sentence_of(reading) + ", on the four contact normals, double",
            {"ponce", "lemma1"}};
  m.info.property = "positive-span:normals";
  m.decide = batch_of_verdicts([r](const ContactSet& cs, const Quad& q) {
    const L1Vec<double> u[4] = {normal_of(cs.contacts[q[0]]), normal_of(cs.contacts[q[1]]),
                                normal_of(cs.contacts[q[2]]), normal_of(cs.contacts[q[3]])};
    return lemma1(r, u) ? Verdict::FC : Verdict::NotFC;
  });
  return m;
}

}  // namespace fcv::flt
