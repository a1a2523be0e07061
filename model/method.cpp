// model/method.cpp — see method.hpp.
#include "model/method.hpp"

#include <algorithm>

namespace fcv {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::NotFC: return "not-fc";
    case Verdict::FC: return "fc";
    case Verdict::Failed: return "failed";
    case Verdict::Undecided: return "undecided";
  }
  return "?";
}

const char* domain_name(Domain d) {
  return d == Domain::PlanarFrictionless ? "planar-frictionless-4" : "spatial-frictional-4";
}

bool domain_accepts(Domain d, const ContactSet& cs) {
  return d == Domain::PlanarFrictionless ? cs.dim == 2 && cs.mu == 0.0 : cs.dim == 3;
}

const char* tier_name(Tier t) {
  switch (t) {
    case Tier::Float: return "float";
    case Tier::Exact: return "exact";
    case Tier::Oracle: return "oracle";
  }
  return "?";
}

const char* contract_name(Contract c) {
  switch (c) {
    case Contract::DecidesFC: return "decides-FC";
    case Contract::Necessary: return "necessary";
    case Contract::Sufficient: return "sufficient";
  }
  return "?";
}

const char* boundary_name(Boundary b) {
  switch (b) {
    case Boundary::Undeclared: return "undeclared";
    case Boundary::NotFC: return "not-fc";
    case Boundary::FC: return "fc";
    case Boundary::Either: return "either";
  }
  return "?";
}

const char* failure_name(Failure f) { return f == Failure::HullFailed ? "hull_failed" : "solver_failed"; }

bool MethodInfo::has_tag(const std::string& t) const { return std::find(tags.begin(), tags.end(), t) != tags.end(); }

Method planar_method(MethodInfo info, OneQuad one, WholeSetRun all) {
  Method m;
  m.info = std::move(info);
  m.decide = batch_of(std::move(one));
  m.decide_all = std::move(all);
  return m;
}

ShardRun shard_run_of(Enumerate e) {
  return [e = std::move(e)](const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress) {
    ShardBitSink bits(out, static_cast<std::uint32_t>(cs.size()), shard_span(static_cast<std::uint32_t>(cs.size()), shard).start);
    QuadSink sink{[](void* c, const Quad& q) { (*static_cast<ShardBitSink*>(c))(q); }, &bits};
    e(cs, sink, progress, shard);
  };
}

bool decides_fc(const Method& m, const ContactSet& cs, const Quad& q) {
  std::vector<Verdict> v;
  m.decide(cs, {q}, v);
  return v.at(0) == Verdict::FC;
}

BatchDecide batch_of(OneQuad one) {
  return [one = std::move(one)](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    out.resize(qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) out[i] = one(cs, qs[i]) ? Verdict::FC : Verdict::NotFC;
  };
}

BatchDecide batch_of_verdicts(std::function<Verdict(const ContactSet&, const Quad&)> one) {
  return [one = std::move(one)](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    out.resize(qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) out[i] = one(cs, qs[i]);
  };
}

Certify claims_certifier(ClaimOne one) {
  return [one = std::move(one)](const ContactSet& cs, const Quads& qs, int, bool with, CertifiedBatch& out) {
    out.verdicts.assign(qs.size(), Verdict::NotFC);
    out.stages.assign(qs.size(), "");
    out.certificates.clear();
    std::string cert;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      if (!one(cs, qs[i], with ? &cert : nullptr, out.stages[i])) continue;
      out.verdicts[i] = Verdict::FC;
      if (with) out.certificates.push_back(cert);
    }
  };
}

}  // namespace fcv
