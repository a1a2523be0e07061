// float/nsc_filter.cpp — `nsc-filter` in IEEE double (the global -ffp-contract=off applies): seed 000's necessary
// condition, faithful and corrected. The algorithm: algo/nsc_filter_algorithm.hpp.
#include "float/nsc_filter.hpp"

#include "algo/nsc_filter_algorithm.hpp"
#include "support/parallel.hpp"

namespace fcv::flt {

NscOutcome nsc_filter_double(const ContactSet& cs, const Quad& q, NscVariant v) {
  return nsc::nsc_filter<double>(cs, q, v);
}

NscFilterDouble::NscFilterDouble(const ContactSet& cs) {
  const nsc::Friction<double> f = nsc::friction<double>(cs.mu);
  friction_ = {f.mu, f.mu2, f.cos_t, f.sin_t, f.cos2t, f.sin2t, f.cos4t};
  for (const auto& k : cs.contacts) {
    const nsc::Axis<double> a = nsc::axis(nsc::from<double>(k.n));
    contacts_.push_back({k.p[0], k.p[1], k.p[2], a.raw.x, a.raw.y, a.raw.z, a.unit.x, a.unit.y, a.unit.z});
  }
}

NscOutcome NscFilterDouble::operator()(const Quad& q, NscVariant v) const {
  const auto& r = friction_;
  const nsc::Friction<double> f{r[0], r[1], r[2], r[3], r[4], r[5], r[6]};
  std::array<nsc::V3<double>, 4> P;
  std::array<nsc::Axis<double>, 4> A;
  for (int i = 0; i < 4; ++i) {
    const auto& c = contacts_[q[i]];
    P[i] = {c[0], c[1], c[2]};
    A[i] = {{c[3], c[4], c[5]}, {c[6], c[7], c[8]}};
  }
  return nsc::nsc_filter_on(f, P, A, v);
}

Method make_nsc_filter(NscVariant v) {
  const bool faithful = v == NscVariant::Faithful;
  Method m;
  m.info = {faithful ? "nsc-filter" : "nsc-filter-corrected", Tier::Float, Contract::Necessary,
            Domain::SpatialFrictional,
            faithful ? "seed 000 §3.1–§5.2 (Niparnan et al.): force and torque positive span, double"
                     : "seed 000's filter with fcv's corrections (see algo/nsc_filter_algorithm.hpp), double",
            {"spatial-float", "filter", "report", faithful ? "table1" : "corrected"}};
  m.decide = [v](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    out.assign(qs.size(), Verdict::NotFC);
    const NscFilterDouble filter(cs);  // the contact set is prepared once
    parallel_for(qs.size(), [&](std::size_t i) { out[i] = filter(qs[i], v).pass ? Verdict::FC : Verdict::NotFC; });
  };
  m.explain = [v](const ContactSet& cs, const Quad& q) { return nsc_outcome_text(nsc_filter_double(cs, q, v)); };
  return m;
}

}  // namespace fcv::flt
