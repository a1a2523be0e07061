// harness/oracle_check.cpp — see oracle_check.hpp.
#include "harness/oracle_check.hpp"

#include <cstdio>
#include <memory>

#include "exact/findints_exact.hpp"
#include "exact/planar_fc_gmp.hpp"
#include "exact/planar_fc_memo.hpp"
#include "exact/nsc_filter_exact.hpp"
#include "harness/queries.hpp"
#include "support/parallel.hpp"
#include "harness/progress.hpp"
#include "model/contacts_io.hpp"
#include "model/wrench.hpp"
#include "oracle/positive_span_lp.hpp"
#include "oracle/quickhull.hpp"

namespace fcv {

namespace {
constexpr std::uint64_t kMaxBatchQuads = 4000000000ULL;  // compare's all-quadruple limit (500 MB of bits)

struct Column {
  std::string name;
  bool batch = false;       // decided every query
  BitVec bits;              // batch: by query index; per-quad: by position in `subset`
  std::uint64_t decided = 0;
};
}  // namespace

OracleCheck check_planar_oracles(const ContactSet& cs, const std::vector<Quad>* qs, const BitVec& judge,
                                 const std::string& judge_name, const OracleCheckOptions& opt,
                                 bool judge_is_sign_table) {
  OracleCheck r;
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  const std::uint64_t total = quad_count(n);
  r.queries = qs ? qs->size() : total;
  auto quad_at = [&](std::uint64_t i) { return qs ? (*qs)[i] : quad_unrank(i); };
  auto rank_at = [&](std::uint64_t i) { return qs ? quad_rank((*qs)[i]) : i; };

  // the queries the reference decides (all, or `reference_budget` spread evenly), and every how-many-th of them the
  // slow per-quadruple paths decide
  auto spread = [](std::uint64_t count, std::uint64_t budget) {
    std::vector<std::uint64_t> v;
    if (count <= budget)
      for (std::uint64_t i = 0; i < count; ++i) v.push_back(i);
    else
      for (std::uint64_t k = 0; k < budget; ++k)
        v.push_back(static_cast<std::uint64_t>((static_cast<unsigned __int128>(k) * count) / budget));
    return v;
  };
  const std::vector<std::uint64_t> subset = spread(r.queries, opt.reference_budget);
  std::vector<bool> slow(subset.size(), false);
  for (auto k : spread(subset.size(), opt.per_quad_budget)) slow[k] = true;

  std::vector<Column> cols;
  cols.push_back({"judge (" + judge_name + ")", true, judge, 0});
  if (total <= kMaxBatchQuads) {
    // a whole-set run, its bits read at the queries (moved when every quadruple is a query: colex ranks already)
    auto batch = [&](const char* name, void (*run)(const ContactSet&, BitVec&, const Progress&)) {
      BitVec all(total);
      ProgressPrinter pp(std::string("check: ") + name, opt.progress);
      run(cs, all, pp.hook());
      cols.push_back({name, true, BitVec(), 0});
      if (!qs) {
        cols.back().bits = std::move(all);
      } else {
        cols.back().bits = BitVec(r.queries);
        for (std::uint64_t i = 0; i < r.queries; ++i) cols.back().bits.set(i, all.get(rank_at(i)));
      }
    };
    if (judge_is_sign_table)
      r.notes.push_back("exact (sign table): the judge's verdicts are the sign table's; not run a second time");
    else
      batch("exact (sign table)",
            [](const ContactSet& c, BitVec& o, const Progress& p) { ex::planar_fc_exact_all(c, o, p); });
    batch("findints-exact (pencils)", ex::findints_exact_all);
  } else {
    r.notes.push_back("exact (sign table) and findints-exact (pencils) left out: C(n,4) = " + std::to_string(total) +
                      " exceeds the all-quadruple limit");
  }
  const std::size_t first_per_quad = cols.size();
  const ex::PlanarGmp gmp(exact_wrench_exprs(cs));
  struct PerQuad {
    const char* name;
    bool (*decide)(const ContactSet&, const Quad&);
    bool is_slow;
  };
  const PerQuad per_quad[] = {{"exact (per quadruple)", ex::planar_fc_exact, false},
                              {"findints-exact (per quadruple)", ex::findints_exact_decide, true},
                              {"quickhull", orc::quickhull_fc, true},
                              {"lp", orc::lp_planar_fc, true}};
  BitVec ref(subset.size());
  {
    ProgressPrinter pp("check: per-quadruple paths", opt.progress);
    for (const auto& p : per_quad) cols.push_back({p.name, false, BitVec(subset.size()), 0});
    for (std::size_t s = 0; s < subset.size(); ++s) {
      const Quad q = quad_at(subset[s]);
      ref.set(s, gmp.fc(q));
      for (std::size_t c = 0; c < std::size(per_quad); ++c) {
        if (per_quad[c].is_slow && !slow[s]) continue;
        cols[first_per_quad + c].bits.set(s, per_quad[c].decide(cs, q));
        ++cols[first_per_quad + c].decided;
      }
      if ((s & 0x3ff) == 0) pp.hook()(s, subset.size());
    }
    pp.hook()(subset.size(), subset.size());
  }
  r.reference_decided = subset.size();
  for (auto& c : cols)
    if (c.batch) c.decided = r.queries;
  for (const auto& c : cols) r.paths.push_back({c.name, c.decided, 0});
  const std::string ref_name = "exact-gmp (rational reference)";
  r.paths.push_back({ref_name, subset.size(), 0});

  // walk the queries: the per-quadruple paths at their subset positions
  const bool dense = subset.size() == r.queries;
  std::size_t s = 0;
  for (std::uint64_t i = 0; i < r.queries; ++i) {
    const bool in_subset = dense || (s < subset.size() && subset[s] == i);
    const bool base = in_subset ? ref.get(s) : cols[0].bits.get(i);
    auto decided_here = [&](std::size_t c) {
      if (cols[c].batch) return true;
      if (!in_subset) return false;
      return !per_quad[c - first_per_quad].is_slow || slow[s];
    };
    auto verdict = [&](std::size_t c) { return cols[c].batch ? cols[c].bits.get(i) : cols[c].bits.get(s); };
    bool differ = false;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (!decided_here(c)) continue;
      if (verdict(c) != base) {
        differ = true;
        ++r.paths[c].disagreements;
      }
    }
    if (differ) {
      ++r.disagreements;
      if (r.bugs.size() < opt.max_bugs) {
        const Quad q = quad_at(i);
        std::string m = "exact paths disagree on quadruple " + std::to_string(q[0]) + " " + std::to_string(q[1]) +
                        " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + " of " + cs.file + ":";
        if (in_subset) m += " " + ref_name + " says " + (base ? "FC" : "not FC") + ";";
        for (std::size_t c = 0; c < cols.size(); ++c)
          if (decided_here(c)) m += " " + cols[c].name + " says " + (verdict(c) ? "FC" : "not FC") + ";";
        ContactSet four;
        four.object = cs.object.empty() ? "oracle-check" : cs.object;
        for (auto x : q) four.contacts.push_back(cs.contacts[x]);
        m += " reproducer (its quadruple 0 1 2 3):\n" +
             format_contacts(four, "fcv --check-oracles: exact paths disagree on quadruple 0 1 2 3");
        r.bugs.push_back(m);
      }
    }
    if (in_subset) ++s;
  }
  return r;
}

void oracle_check_json(Json& j, const OracleCheck& c) {
  j.begin_object();
  j.field("queries", c.queries);
  j.field("reference", std::string("exact-gmp"));
  j.field("reference_decided", c.reference_decided);
  j.field("disagreements", c.disagreements);
  j.key("paths");
  j.begin_array();
  for (const auto& p : c.paths) {
    j.begin_object();
    j.field("name", p.name);
    j.field("decided", p.decided);
    j.field("disagreements", p.disagreements);
    j.end_object();
  }
  j.end_array();
  j.key("notes");
  j.begin_array();
  for (const auto& n : c.notes) j.value(n);
  j.end_array();
  j.end_object();
}

std::string oracle_check_text(const OracleCheck& c) {
  std::string s;
  char b[256];
  std::snprintf(b, sizeof b, "oracle check: %llu queries, %llu disagreements; every path against exact-gmp (rational):\n",
                static_cast<unsigned long long>(c.queries), static_cast<unsigned long long>(c.disagreements));
  s += b;
  for (const auto& p : c.paths) {
    std::snprintf(b, sizeof b, "  %-34s decided %12llu  disagreed %llu\n", p.name.c_str(),
                  static_cast<unsigned long long>(p.decided), static_cast<unsigned long long>(p.disagreements));
    s += b;
  }
  for (const auto& n : c.notes) s += "  note: " + n + "\n";
  return s;
}

SpatialOracleCheck check_spatial_oracles(const ContactSet& cs, const std::vector<Quad>& qs,
                                         const std::vector<Verdict>& truth, std::uint64_t budget, bool progress) {
  SpatialOracleCheck r;
  std::vector<std::size_t> fc;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth[i] == Verdict::FC) fc.push_back(i);
  r.fc_grasps = fc.size();
  std::vector<std::size_t> pick;
  if (fc.size() <= budget) pick = fc;
  else
    for (std::uint64_t k = 0; k < budget; ++k) pick.push_back(fc[k * fc.size() / budget]);
  ProgressPrinter pp("check: nsc-filter-corrected exactly on complete's FC grasps", progress);
  std::vector<flt::NscOutcome> out(pick.size());
  parallel_for(pick.size(), [&](std::size_t k) { out[k] = flt::nsc_filter_exact(cs, qs[pick[k]], flt::NscVariant::Corrected); }, 1);
  pp.hook()(pick.size(), pick.size());
  r.evaluated = pick.size();
  for (std::size_t k = 0; k < pick.size(); ++k) {
    if (out[k].undecided) ++r.undecided;
    if (out[k].pass) continue;
    ++r.violations;
    if (r.bugs.size() >= 5) continue;
    const Quad& q = qs[pick[k]];
    ContactSet four;
    four.object = cs.object;
    four.dim = 3;
    four.mu = cs.mu;
    for (auto x : q) four.contacts.push_back(cs.contacts[x]);
    r.bugs.push_back("nsc-filter-corrected evaluated exactly (sound by construction) rejects quadruple " +
                     std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
                     std::to_string(q[3]) + " of " + cs.file + ", which complete certifies FC (at " +
                     std::string(out[k].branch) + "); reproducer (its quadruple 0 1 2 3):\n" +
                     format_contacts(four, "fcv --check-oracles: complete FC, corrected filter rejects"));
  }
  return r;
}

}  // namespace fcv
