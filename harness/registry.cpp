// harness/registry.cpp — the one list of methods (see registry.hpp). Adding a method: one file that exports its
// make_…(), and one line here.
#include "harness/registry.hpp"

#include <stdexcept>

#include "exact/findints_exact.hpp"
#include "exact/nsc_filter_exact.hpp"
#include "exact/planar_exactly.hpp"
#include "exact/planar_fc_gmp.hpp"
#include "exact/planar_fc_memo.hpp"
#include "exact/ponce.hpp"
#include "float/nsc_filter.hpp"
#include "float/planar_methods.hpp"
#include "float/ponce.hpp"
#include "oracle/complete.hpp"
#include "oracle/positive_span_lp.hpp"
#include "oracle/quickhull.hpp"
#include "oracle/theta_span_oracle.hpp"
#include "peers/linearized.hpp"
#include "peers/ponce.hpp"
#include "peers/qhull_peer.hpp"
#include "peers/scipy_hull.hpp"

namespace fcv {

namespace {

// A method joined to its exact evaluation: one quadruple, and (enumerators) a whole-set run and its shards.
Method exactly(Method m, OneQuad one, WholeSetRun all = nullptr, ShardRun shards = nullptr) {
  m.exactly = std::move(one);
  m.exactly_all = std::move(all);
  m.exactly_shard = std::move(shards);
  return m;
}

// FINDINTS' exact evaluation on a shard: the faithful or the corrected reading.
template <bool Faithful>
void findints_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& p) {
  ex::findints_exact_shard(cs, Faithful, shard, out, p);
}

// A naive variant and its exact evaluation: per quadruple (Mpzf), whole set and per shard (the exact sign tables).
Method naive(Method m, bool corrected = false) {
  m = exactly(std::move(m), corrected ? ex::naive_corrected_exactly : ex::naive_exactly,
              corrected ? ex::naive_corrected_exactly_all : ex::naive_exactly_all);
  m.exactly_shard = corrected ? ex::naive_corrected_exactly_shard : ex::naive_exactly_shard;
  return m;
}

// seed 000's filter, joined to its exact evaluation and that evaluation's explanation.
Method nsc(Method m, flt::NscVariant v) {
  m.exactly = [v](const ContactSet& cs, const Quad& q) { return flt::nsc_filter_exact(cs, q, v).pass; };
  m.explain_exactly = [v](const ContactSet& cs, const Quad& q) {
    return flt::nsc_outcome_text(flt::nsc_filter_exact(cs, q, v));
  };
  return m;
}

// seed 004's methods (docs/ponce.md): each float reading joined to its exact evaluation.
void add_ponce(std::deque<Method>& r) {
  using ponce::PyramidSpec;
  for (const char* rd : {"cofactors", "combination", "trihedron"}) {
    const std::string reading = rd;
    r.push_back(exactly(flt::make_ponce_lemma1(reading),
                        [reading](const ContactSet& cs, const Quad& q) { return ex::ponce_lemma1_exactly(reading, cs, q); }));
  }
  for (const char* rd : {"cofactors", "combination", "trihedron"}) r.push_back(ex::make_ponce_lemma1_exact(rd));
  for (const char* rd : {"cofactors", "combination", "trihedron"}) {  // on a solid's four normals
    const std::string reading = rd;
    r.push_back(exactly(flt::make_ponce_lemma1_normals(reading), [reading](const ContactSet& cs, const Quad& q) {
      return ex::ponce_lemma1_normals_exactly(reading, cs, q);
    }));
  }
  for (const char* rd : {"cofactors", "combination", "trihedron"}) r.push_back(ex::make_ponce_lemma1_normals_exact(rd));
  const PyramidSpec ins{4, false, false}, circ{4, true, false};
  for (const PyramidSpec& s : {ins, circ}) {
    r.push_back(exactly(flt::make_ponce_theta_span_pyramid(s), [s](const ContactSet& cs, const Quad& q) {
      return ex::ponce_theta_span_pyramid_exactly(s, cs, q) == Verdict::FC;
    }));
    r.push_back(ex::make_ponce_theta_span_pyramid_exact(s));
    r.push_back(orc::make_theta_span_pyramid_oracle(s));
  }
  r.push_back(exactly(flt::make_ponce_theta_span_round(), [](const ContactSet& cs, const Quad& q) {
    return ex::ponce_theta_span_round_exactly(cs, q) == Verdict::FC;
  }));
  r.push_back(ex::make_ponce_theta_span_round_exact());
  r.push_back(orc::make_theta_span_round_oracle());
  for (const bool open : {false, true}) {
    auto same = [ins, open](const ContactSet& cs, const Quad& q) { return ex::ponce_concurrent_exactly(ins, open, cs, q).fc; };
    r.push_back(exactly(flt::make_ponce_concurrent(ins, open), same));
    r.push_back(exactly(make_ponce_concurrent_glpk(open), same));
    r.push_back(ex::make_ponce_concurrent_exact(ins, open));
  }
  r.push_back(exactly(flt::make_ponce_prop1(ins),
                      [ins](const ContactSet& cs, const Quad& q) { return ex::ponce_prop1_exactly(ins, cs, q); }));
  r.push_back(ex::make_ponce_prop1_exact(ins));
}

std::deque<Method> build() {
  using flt::NscVariant;
  return {
      naive(flt::make_naive()),
      naive(flt::make_naive_fma()),
      naive(flt::make_naive_corrected(), true),
      naive(flt::make_naive_ld()),
      exactly(flt::make_findints(), ex::findints_faithful_exactly, ex::findints_faithful_exact_all,
              findints_shard<true>),
      exactly(flt::make_findints_corrected(), ex::findints_exact_decide, ex::findints_exact_all,
              findints_shard<false>),
      ex::make_findints_exact(),
      exactly(flt::make_qd(), ex::qd_exactly),
      flt::make_qhull_graspit(),
      flt::make_qhull_openrave(),
      flt::make_qhull_simox(),
      make_scipy_hull(),
      ex::make_exact(),
      ex::make_exact_gmp(),
      orc::make_quickhull(),
      orc::make_lp(),
      orc::make_lp_normals(),
      orc::make_complete(),
      make_linearized(4),
      make_linearized(8),
      make_linearized(16),
      make_qhull6_8(),
      nsc(flt::make_nsc_filter(NscVariant::Faithful), NscVariant::Faithful),
      nsc(flt::make_nsc_filter_mpfr(113), NscVariant::Faithful),
      nsc(flt::make_nsc_filter_mpfr(256), NscVariant::Faithful),
      flt::make_nsc_filter_exact(NscVariant::Faithful),
      nsc(flt::make_nsc_filter(NscVariant::Corrected), NscVariant::Corrected),
      flt::make_nsc_filter_exact(NscVariant::Corrected),
      make_socp_float(),
      // the precision sweep (tag "sweep": not in the default campaigns)
      naive(flt::make_naive_mpfr(64)),
      naive(flt::make_naive_mpfr(96)),
      naive(flt::make_naive_mpfr(128)),
      naive(flt::make_naive_mpfr(192)),
      naive(flt::make_naive_mpfr(256)),
      nsc(flt::make_nsc_filter_mpfr(-64), NscVariant::Faithful),
      nsc(flt::make_nsc_filter_mpfr(-113), NscVariant::Faithful),
      nsc(flt::make_nsc_filter_mpfr(-128), NscVariant::Faithful),
      nsc(flt::make_nsc_filter_mpfr(-192), NscVariant::Faithful),
      nsc(flt::make_nsc_filter_mpfr(-256), NscVariant::Faithful),
  };
}

std::deque<Method>& mutable_registry() {
  static std::deque<Method> r = [] {
    std::deque<Method> b = build();
    add_ponce(b);
    return b;
  }();
  return r;
}

}  // namespace

const std::deque<Method>& registry() { return mutable_registry(); }

const Method& register_method(Method m) {
  if (m.name().empty() || find_method(m.name())) throw std::invalid_argument("method name '" + m.name() + "' is taken");
  if (!m.decide) throw std::invalid_argument("method '" + m.name() + "' has no decide");
  mutable_registry().push_back(std::move(m));
  return mutable_registry().back();
}

const Method* find_method(const std::string& name) {
  for (const auto& m : registry())
    if (m.name() == name) return &m;
  return nullptr;
}

std::vector<std::string> names_of(const std::vector<const Method*>& ms) {
  std::vector<std::string> out;
  for (const Method* m : ms) out.push_back(m->name());
  return out;
}

const Method& judge_of(Domain d) {
  for (const auto& m : registry())
    if (m.info.domain == d && m.info.has_tag("judge")) return m;
  throw std::logic_error("registry: no judge for " + std::string(domain_name(d)));
}

std::vector<const Method*> methods_with(Domain d, const std::string& tag, Tier tier) {
  std::vector<const Method*> out;
  for (const auto& m : registry())
    if (m.info.domain == d && m.info.tier == tier && (tag.empty() || m.info.has_tag(tag)) && m.is_available())
      out.push_back(&m);
  return out;
}

}  // namespace fcv
