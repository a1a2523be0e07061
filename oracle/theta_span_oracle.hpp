// oracle/theta_span_oracle.hpp — the oracles of seed 004's Definition 6 (θ-positive span of four friction cones,
// docs/ponce.md §Definition 6), one per reading: `ponce-thetaspan-inscribed-4-oracle`,
// `ponce-thetaspan-circumscribed-4-oracle` (the same pyramids, model/friction_pyramid.hpp) and
// `ponce-thetaspan-round-oracle`. Independent of algo/ and exact/ (model/ and GMP only), and by another route:
//   pyramids: Def. 6 holds iff every choice of one vector per cone positively spans R³ (Lemma 1), iff, for each of
//     the four triples of cones, the determinants of all edge triples have one strict sign τ, and the four signs
//     make a positive-span cofactor pattern (4m³ determinants; the literal reading tests m³(1+3m) per triple).
//     Both answers are certified: "spans" by that sign table; "does not span" by a rational choice of vectors in
//     the cones that fails to span (an edge choice, or a point between two edges where a determinant vanishes).
//   round cones: "does not span" — a rational choice of vectors in the closed cones (membership checked exactly) that
//     does not positively span, found by a search on the cones' boundaries; "spans" — a certified enclosure:
//     rational pyramids containing the cones (containment checked exactly, face by face) that θ-positively span
//     by the sign table above; refined up to 32 sides. Neither found: `undecided`.
// Contract: decides the property (with `undecided`).
#pragma once
#include <string>

#include "model/friction_pyramid.hpp"
#include "model/method.hpp"

namespace fcv::orc {

struct ThetaSpanCertificate {
  Verdict verdict = Verdict::Undecided;
  std::string how;  // "sign-table", "enclosure-M", "edge-choice", "vanishing-choice", "axes", "boundary-choice", "none"
};

ThetaSpanCertificate theta_span_pyramid_oracle(const ponce::PyramidSpec& spec, const ContactSet& cs, const Quad& q);
ThetaSpanCertificate theta_span_round_oracle(const ContactSet& cs, const Quad& q);

Method make_theta_span_pyramid_oracle(const ponce::PyramidSpec& spec);
Method make_theta_span_round_oracle();

}  // namespace fcv::orc
