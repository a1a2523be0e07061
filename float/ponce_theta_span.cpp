// float/ponce_theta_span.cpp — methods `ponce-thetaspan-inscribed-4`, `ponce-thetaspan-circumscribed-4` and
// `ponce-thetaspan-round`: seed 004 §2.6 Definition 6 on the four contact normals (algo/ponce_theta_span.hpp), in
// IEEE double. Pyramids: the literal reading of the definition on the edges of the pyramid (model/friction_pyramid.hpp).
// Round cones: fcv's procedure (docs/ponce.md §Definition 6), square roots in double. Contract: decides the property
// "θ-positively spans R³" (property theta-span:…; judged by the oracles ponce-thetaspan-…-oracle, not by force
// closure). Compiled with -ffp-contract=off.
#include <array>
#include <cmath>

#include "algo/ponce_theta_span.hpp"
#include "float/ponce.hpp"

namespace fcv::flt {

namespace {
Method theta_method(const std::string& reading, const std::string& source,
                    std::function<Verdict(const ContactSet&, const Quad&)> one) {
  Method m;
  m.info = {"ponce-thetaspan-" + reading, Tier::Float, Contract::DecidesFC, Domain::SpatialFrictional, source,
            {"spatial-float", "ponce", "theta-span"}};
  m.info.property = "theta-span:" + reading;
  m.decide = batch_of_verdicts(std::move(one));
  m.concurrent = true;
  return m;
}
}  // namespace

Method make_ponce_theta_span_pyramid(const ponce::PyramidSpec& spec) {
  return theta_method(ponce::pyramid_label(spec), "seed 004 §2.6 Def. 6, literal reading on the " + ponce::pyramid_label(spec) +
                                               " pyramids' edges, double",
                      [spec](const ContactSet& cs, const Quad& q) {
                        std::array<std::vector<ponce::V3<double>>, 4> e;
                        for (int i = 0; i < 4; ++i) e[i] = ponce::pyramid_of(cs.contacts[q[i]], cs.mu, spec).edges;
                        return ponce::theta_span_pyramid(e) ? Verdict::FC : Verdict::NotFC;
                      });
}

Method make_ponce_theta_span_round() {
  return theta_method("round", "seed 004 §2.6 Def. 6 on round cones, fcv's band procedure (docs/ponce.md), double",
                      [](const ContactSet& cs, const Quad& q) {
                        std::array<ponce::V3<double>, 4> n;
                        for (int i = 0; i < 4; ++i) {
                          const auto& c = cs.contacts[q[i]];
                          n[i] = {c.n[0], c.n[1], c.n[2]};
                        }
                        return ponce::theta_span_round(n, cs.mu) ? Verdict::FC : Verdict::NotFC;
                      });
}

}  // namespace fcv::flt
