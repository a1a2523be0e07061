// oracle/complete.hpp — `complete`: exact force closure of any number (≥ 1) of hard contacts with true quadratic
// (Coulomb) friction cones, every verdict backed by a certificate that is checked in exact rational arithmetic.
// Source: seed 000 §2 and §7.1 (Han, Trinkle & Li: FC ⇔ non-marginal equilibrium on the null space of G, rank 6),
// seed 004 §2 Proposition 1 (non-marginal equilibrium ⇒ force closure), docs/numbers.md and docs/background.md.
// Contract: decides FC (with a third answer, `undecided`, for marginal grasps where no rational certificate was
// found within the refinement budget; counted apart, never folded into FC or not FC).
//
// Cones. Contact i at p_i with inward normal n_i (any length), μ ≥ 0 a double taken as a rational:
//   K_i = { f : μ (f·n_i) ≥ |f × n_i| }, interior: f·n_i > 0 and (1+μ²)(f·n_i)² − |n_i|²|f|² > 0;
//   μ = 0: K_i = { λ n_i : λ ≥ 0 }, relative interior λ > 0.
//   The wrench of a force f at p is (f, p × f); G is the 6 × 3k grasp map (6 × k columns (n_i, p_i × n_i) at μ = 0).
// Certificates (every number rational, every condition polynomial in the data and μ):
//   fc      forces f_i strictly inside (relative interior of) K_i with Σ f_i = 0, Σ p_i × f_i = 0 exactly, and
//           rank G = 6. Then a neighbourhood of 0 is generated (perturb the f_i inside their cones), so the cones
//           positively span R⁶ (seed 004 Prop. 1).
//   not-fc  a direction v = (a, b) ≠ 0 with v·w ≤ 0 for every wrench w of every cone. For w = (f, p_i × f),
//           v·w = f·u_i with u_i = a + b × p_i, so the condition is −u_i ∈ K_i* = { g : μ|g × n_i| ≤ g·n_i },
//           i.e. u_i·n_i ≤ 0 and μ²(|u_i|²|n_i|² − (u_i·n_i)²) ≤ (u_i·n_i)². The wrench cone then lies in a
//           closed half space, so it is not R⁶.
// How candidates are found (the verdict comes only from the exact check):
//   1. exact rank: with μ > 0, rank G = 6 ⇔ the contact points are not collinear; collinear points (or coincident)
//      give v = (−b × p_1, b), b along the line, with u_i = 0 exactly. At μ = 0, an exact left null vector of the
//      wrenches, or for six independent wrenches v = −W⁻ᵀ1.
//   2. a primal–dual barrier method on  max t  s.t.  G f = 0, Σ n_i·f_i = 1, f_i − t n_i ∈ K_i  (its dual:
//      min σ s.t. G_iᵀ v + σ n_i ∈ K_i*), run in double, then MPFR labelled 113 and 256 (Boost's mpfr_float_backend<N> counts N in decimal
//      digits: 377 and 852 bits; at exactly 114 and 257 bits the fuzz class exponents gives its second undecided
//      grasp in its 3rd set instead of its 69th). A primal point with t > 0
//      is projected exactly onto G f = 0 (f − Gᵀ(GGᵀ)⁻¹G f over Q) and checked; a dual point with σ < 0 gives the
//      direction −ν_G, checked as it is (its coordinates, rounded, are rationals).
//   3. marginal grasps (no strict certificate exists; common on polyhedra: two contacts that cannot resist a moment
//      about the line through them): after each precision, the last dual direction is projected exactly onto
//      { u_i = 0 } for the contacts where u_i vanishes numerically (at μ = 0 onto the hyperplanes v·w_i = 0 of the
//      active contacts), and checked.
// No code is shared with float/ or exact/ (docs/architecture.md): only model/, GMP, MPFR, Eigen, Boost.Multiprecision.
#pragma once
#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv::orc {

// Verdicts are fcv::Verdict (model/method.hpp): NotFC, FC, or Undecided (no certificate either way).

struct Certificate {
  Verdict verdict = Verdict::Undecided;
  std::vector<std::array<mpq_class, 3>> forces;  // fc: one force per contact, in the order of the indices
  std::array<mpq_class, 6> direction;            // not-fc: (a1, a2, a3, b1, b2, b3)
  std::string stage;  // what produced it: collinear, rank, barrier/53, barrier/113, barrier/256, marginal, none
};

// Exact data of one dim-3 contact set, built once; decide() is then called per grasp.
class CompleteOracle {
 public:
  explicit CompleteOracle(const ContactSet& cs);  // throws std::invalid_argument unless dim 3 and mu ≥ 0 finite
  // max_bits: the last barrier precision tried, by its label (53, 113 or 256; each with its marginal projection). A lower cap only
  // leaves more grasps undecided (the fuzz target caps at 53: the MPFR stages cost seconds under the sanitizers).
  Certificate decide(const std::vector<std::uint32_t>& idx, int max_bits = 256) const;
  Verdict verdict(const Quad& q) const { return decide({q[0], q[1], q[2], q[3]}).verdict; }
  // The exact check of a certificate (what scripts/check_certificates.py re-does independently, with sympy).
  bool valid(const std::vector<std::uint32_t>& idx, const Certificate& c) const;
  const ContactSet& contacts() const { return cs_; }
  const mpq_class& mu() const { return mu_; }

  struct QContact {
    std::array<mpq_class, 3> p, n;
    mpq_class nn;  // |n|²
  };

 private:
  bool valid_fc(const std::vector<std::uint32_t>& idx, const std::vector<std::array<mpq_class, 3>>& f) const;
  bool valid_not_fc(const std::vector<std::uint32_t>& idx, const std::array<mpq_class, 6>& v) const;
  bool rank6(const std::vector<std::uint32_t>& idx) const;
  ContactSet cs_;
  mpq_class mu_, mu2_;
  std::vector<QContact> q_;
};

// A verdict per quadruple, one oracle for the batch (in parallel: support/parallel.hpp); with certs, the
// certificates too (same order); max_bits as for decide().
void complete_batch(const ContactSet& cs, const std::vector<Quad>& quads, std::vector<Verdict>& verdicts,
                    std::vector<Certificate>* certs = nullptr, int max_bits = 256);
// One certificate as a JSON object of the certificates file (docs/formats.md §Certificates).
std::string certificate_json(const Quad& q, const Certificate& c);
// The method `complete`: decides, and certifies (verdicts with their certificates' stages).
Method make_complete();

}  // namespace fcv::orc
