// harness/registry.cpp — every method fcv knows, in one table.
#include "harness/registry.hpp"

#include "exact/planar_fc_gmp.hpp"
#include "exact/findints_exact.hpp"
#include "float/qhull_peer.hpp"
#include "harness/scipy_peer.hpp"
#include "harness/spatial.hpp"
#include "exact/planar_fc_memo.hpp"
#include "oracle/positive_span_lp.hpp"
#include "oracle/quickhull.hpp"

namespace fcv {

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

namespace {

Method float_method(std::string name, std::string source, const flt::PlanarFloatMethod& m,
                    void (*exactly_all)(const ContactSet&, BitVec&, const Progress&) = nullptr) {
  return Method{std::move(name), Tier::Float, std::move(source), Contract::DecidesFC, "planar-frictionless-4",
                m.run_all, m.decide, &m, m.available, m.why_unavailable, m.enumerate, exactly_all};
}

void exact_all(const ContactSet& cs, BitVec& out, const Progress& p) { ex::planar_fc_exact_all(cs, out, p); }

Method peer(std::string name, std::string source, const flt::PlanarFloatMethod& m,
            std::uint8_t (*status)(const ContactSet&, const Quad&)) {
  Method r = float_method(std::move(name), std::move(source), m);
  r.status = status;
  return r;
}

// scipy-hull: the Python peer, driven in batches.
bool scipy_decide(const ContactSet& cs, const Quad& q) {
  std::vector<std::uint8_t> st;
  scipy_hull_status(cs, {q}, st);
  return st[0] == flt::kFC;
}
void scipy_run_all(const ContactSet& cs, BitVec& out, const Progress& p) {
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  BitWriter bits(out);
  std::vector<Quad> chunk;
  std::vector<std::uint8_t> st;
  for (std::uint32_t l = 3; l < n; ++l) {  // one batch per top index, in colex order
    chunk.clear();
    for (std::uint32_t k = 2; k < l; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i) chunk.push_back(Quad{i, j, k, l});
    scipy_hull_status(cs, chunk, st);
    for (auto x : st) bits.push(x == flt::kFC);
    p(quad_count(l + 1), quad_count(n));
  }
}
bool scipy_exactly(const ContactSet& cs, const Quad& q) {  // the rule exactly: origin strictly inside
  return flt::exact_rule(cs, q, flt::ExactRule::kStrictAtLeast, 0.0);
}
bool scipy_avail() { return scipy_available(); }

bool findints_faithful_exact_quad(const ContactSet& cs, const Quad& q) {
  ContactSet four;
  four.dim = cs.dim;
  for (auto i : q) four.contacts.push_back(cs.contacts[i]);
  BitVec b(1);
  ex::findints_faithful_exact_all(four, b, Progress{});
  return b.get(0);
}
const flt::PlanarFloatMethod kScipyOps{scipy_run_all, scipy_decide, flt::peer_wrenches, scipy_exactly, scipy_avail, ""};

std::vector<Method> build() {
  const std::string in = "planar-frictionless-4";
  std::vector<Method> r;
  r.push_back(float_method("naive", "thesis ch. IV §4.4.1 (direct test, Prop. 2.9), double", flt::naive));
  r.push_back(float_method("naive-fma", "thesis ch. IV §4.4.1, double, FMA contraction", flt::naive_fma));
  r.push_back(float_method("naive-corrected", "thesis ch. IV §4.4.1, flat cones rejected (fcv's correction)",
                           flt::naive_corrected));
  r.push_back(float_method("naive-ld", "thesis ch. IV §4.4.1, long double", flt::naive_ld));
  r.push_back(float_method("findints", "thesis ch. IV Algorithm 1 + FINDINTS §4.3 (NSC-AL), double", flt::findints,
                           ex::findints_faithful_exact_all));
  r.back().exact_eval = findints_faithful_exact_quad;
  r.push_back(float_method("findints-corrected",
                           "thesis ch. IV FINDINTS, zero dual points along -(v_x, v_y) (fcv's correction), double",
                           flt::findints_corrected, ex::findints_exact_all));
  r.back().exact_eval = ex::findints_exact_decide;
  r.push_back(Method{"findints-exact", Tier::Exact, "thesis ch. IV FINDINTS, every comparison an exact predicate",
                     Contract::DecidesFC, in, ex::findints_exact_all, ex::findints_exact_decide, nullptr, nullptr, "",
                     ex::findints_exact_stream});
  r.push_back(float_method("qd", "Q-distance test, Zhu, Ding & Wang 2003 (thesis' QD), double", flt::qd));
  r.push_back(peer("qhull-graspit", "GraspIt! src/gws.cpp: qhull 'Pp n Qx C-0.0001', offset <= 0 inside",
                   flt::qhull_graspit, flt::qhull_graspit_status));
  r.push_back(peer("qhull-openrave", "OpenRAVE grasper: qhull 'Tv FA', offsets < 0 and |offset| >= 1e-15",
                   flt::qhull_openrave, flt::qhull_openrave_status));
  r.push_back(peer("qhull-simox", "Simox GraspStudio: qhull 'QJ FA' on float wrenches, offsets <= 1e-4",
                   flt::qhull_simox, flt::qhull_simox_status));
  {
    Method m = float_method("scipy-hull", "scipy.spatial.ConvexHull defaults (Python), offsets < 0", kScipyOps);
    m.status_batch = scipy_hull_status;
    m.why_unavailable = scipy_why_unavailable();
    r.push_back(m);
  }
  r.push_back(Method{"exact", Tier::Exact, "DESIGN.md §6, seed 004 Lemma 1: memoised filtered exact signs",
                     Contract::DecidesFC, in, exact_all, ex::planar_fc_exact, nullptr, nullptr, ""});
  r.push_back(Method{"exact-gmp", Tier::Exact, "DESIGN.md §6, seed 004 Lemma 1: plain GMP cofactors",
                     Contract::DecidesFC, in, ex::planar_fc_gmp_all, ex::planar_fc_gmp, nullptr, nullptr, ""});
  r.push_back(Method{"quickhull", Tier::Oracle, "thesis ch. IV §4.4 reference: CGAL quickhull, exact kernel",
                     Contract::DecidesFC, in, orc::quickhull_fc_all, orc::quickhull_fc, nullptr, nullptr, ""});
  r.push_back(Method{"lp", Tier::Oracle, "exact LP positive span (CGAL QP solver over Gmpq)", Contract::DecidesFC,
                     in, orc::lp_planar_fc_all, orc::lp_planar_fc, nullptr, nullptr, ""});
  append_spatial_methods(r);
  return r;
}

}  // namespace

const std::vector<Method>& registry() {
  static const std::vector<Method> r = build();
  return r;
}

const Method* find_method(const std::string& name) {
  for (const auto& m : registry())
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace fcv
