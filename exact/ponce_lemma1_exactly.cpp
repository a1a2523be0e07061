// exact/ponce_lemma1_exactly.cpp — methods `ponce-lemma1-{cofactors,combination,trihedron}-exact`: seed 004 §2.5
// Lemma 1's three readings (algo/ponce_lemma1.hpp) evaluated over GMP rationals on the exact planar wrenches (the
// torque p_x n_y − p_y n_x of the doubles, unrounded). Contract: decides FC (planar frictionless); also each float
// reading's exact evaluation (attribution). `ponce-lemma1-*-normals-exact`: the same on the four contact normals of a
// solid (the doubles as rationals); contract: decides "the normals positively span R³".
#include <gmpxx.h>

#include <algorithm>
#include <stdexcept>

#include "exact/ponce.hpp"

namespace {
#include "algo/ponce_lemma1.hpp"

using Q = mpq_class;

L1Reading reading_of(const std::string& r) {
  if (r == "cofactors") return L1Reading::Cofactors;
  if (r == "combination") return L1Reading::Combination;
  if (r == "trihedron") return L1Reading::Trihedron;
  throw std::invalid_argument("ponce-lemma1: unknown reading '" + r + "'");
}
}  // namespace

namespace fcv::ex {

bool ponce_lemma1_exactly(const std::string& reading, const ContactSet& cs, const Quad& q) {
  const L1Reading r = reading_of(reading);
  const L1Vec<Q> u[4] = {l1_planar_wrench<Q>(cs.contacts[q[0]]), l1_planar_wrench<Q>(cs.contacts[q[1]]),
                         l1_planar_wrench<Q>(cs.contacts[q[2]]), l1_planar_wrench<Q>(cs.contacts[q[3]])};
  return lemma1(r, u);
}

Method make_ponce_lemma1_exact(const std::string& reading) {
  reading_of(reading);
  auto one = [reading](const ContactSet& cs, const Quad& q) { return ponce_lemma1_exactly(reading, cs, q); };
  return planar_method({"ponce-lemma1-" + reading + "-exact", Tier::Exact, Contract::DecidesFC,
                        Domain::PlanarFrictionless,
                        "seed 004 §2.5 Lemma 1 (" + reading + " reading) over GMP rationals, exact planar wrenches",
                        {"ponce", "lemma1"}},
                       one, [one](const ContactSet& cs, BitVec& out, const Progress& progress) {
                         for_each_quad_colex(static_cast<std::uint32_t>(cs.size()), out, progress,
                                             [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                                               return one(cs, Quad{i, j, k, l});
                                             });
                       });
}

bool ponce_lemma1_normals_exactly(const std::string& reading, const ContactSet& cs, const Quad& q) {
  const L1Reading r = reading_of(reading);
  auto normal = [&](std::uint32_t i) {
    const auto& n = cs.contacts[i].n;
    return L1Vec<Q>{{Q(n[0]), Q(n[1]), Q(n[2])}};
  };
  const L1Vec<Q> u[4] = {normal(q[0]), normal(q[1]), normal(q[2]), normal(q[3])};
  return lemma1(r, u);
}

Method make_ponce_lemma1_normals_exact(const std::string& reading) {
  reading_of(reading);
  Method m;
  m.info = {"ponce-lemma1-" + reading + "-normals-exact", Tier::Exact, Contract::DecidesFC, Domain::SpatialFrictional,
            "seed 004 §2.5 Lemma 1 (" + reading + " reading) over GMP rationals, on the four contact normals",
            {"ponce", "lemma1"}};
  m.info.property = "positive-span:normals";
  m.decide = batch_of_verdicts([reading](const ContactSet& cs, const Quad& q) {
    return ponce_lemma1_normals_exactly(reading, cs, q) ? Verdict::FC : Verdict::NotFC;
  });
  return m;
}

}  // namespace fcv::ex
