// harness/registry.cpp — every method fcv knows, in one table.
#include "harness/registry.hpp"

#include "exact/planar_fc_gmp.hpp"
#include "exact/findints_exact.hpp"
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
  r.push_back(float_method("findints-corrected",
                           "thesis ch. IV FINDINTS, zero dual points along -(v_x, v_y) (fcv's correction), double",
                           flt::findints_corrected, ex::findints_exact_all));
  r.push_back(Method{"findints-exact", Tier::Exact, "thesis ch. IV FINDINTS, every comparison an exact predicate",
                     Contract::DecidesFC, in, ex::findints_exact_all, ex::findints_exact_decide, nullptr, nullptr, "",
                     ex::findints_exact_stream});
  r.push_back(Method{"exact", Tier::Exact, "DESIGN.md §6, seed 004 Lemma 1: memoised filtered exact signs",
                     Contract::DecidesFC, in, exact_all, ex::planar_fc_exact, nullptr, nullptr, ""});
  r.push_back(Method{"exact-gmp", Tier::Exact, "DESIGN.md §6, seed 004 Lemma 1: plain GMP cofactors",
                     Contract::DecidesFC, in, ex::planar_fc_gmp_all, ex::planar_fc_gmp, nullptr, nullptr, ""});
  r.push_back(Method{"quickhull", Tier::Oracle, "thesis ch. IV §4.4 reference: CGAL quickhull, exact kernel",
                     Contract::DecidesFC, in, orc::quickhull_fc_all, orc::quickhull_fc, nullptr, nullptr, ""});
  r.push_back(Method{"lp", Tier::Oracle, "exact LP positive span (CGAL QP solver over Gmpq)", Contract::DecidesFC,
                     in, orc::lp_planar_fc_all, orc::lp_planar_fc, nullptr, nullptr, ""});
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
