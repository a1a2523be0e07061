// harness/oracle_check.cpp — see oracle_check.hpp.
#include "harness/oracle_check.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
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

namespace {

// What one check decides: the queries, the quadruple of each, the subset the reference decides (increasing query
// indices) and, of those, the ones the slow per-quadruple paths decide.
struct CheckPlan {
  std::uint64_t queries = 0;
  std::function<Quad(std::uint64_t)> quad_at;
  std::vector<std::uint64_t> subset;
  std::vector<bool> slow;
};

// k evenly spread positions of count: ⌊k·count/budget⌋, or every position when count ≤ budget
std::vector<std::uint64_t> spread(std::uint64_t count, std::uint64_t budget) {
  std::vector<std::uint64_t> v;
  if (count <= budget)
    for (std::uint64_t i = 0; i < count; ++i) v.push_back(i);
  else
    for (std::uint64_t k = 0; k < budget; ++k)
      v.push_back(static_cast<std::uint64_t>((static_cast<unsigned __int128>(k) * count) / budget));
  return v;
}

struct PerQuad {
  const char* name;
  bool (*decide)(const ContactSet&, const Quad&);
  bool is_slow;
};
const PerQuad kPerQuad[] = {{"exact (per quadruple)", ex::planar_fc_exact, false},
                            {"findints-exact (per quadruple)", ex::findints_exact_decide, true},
                            {"quickhull", orc::quickhull_fc, true},
                            {"lp", orc::lp_planar_fc, true}};

// The reference (exact-gmp) on the plan's subset, and the per-quadruple paths appended to cols.
BitVec per_quad_columns(const ContactSet& cs, const CheckPlan& plan, std::vector<Column>& cols,
                        const OracleCheckOptions& opt) {
  const std::size_t first_per_quad = cols.size();
  const ex::PlanarGmp gmp(exact_wrench_exprs(cs));
  BitVec ref(plan.subset.size());
  ProgressPrinter pp("check: per-quadruple paths", opt.progress);
  for (const auto& p : kPerQuad) cols.push_back({p.name, false, BitVec(plan.subset.size()), 0});
  for (std::size_t s = 0; s < plan.subset.size(); ++s) {
    const Quad q = plan.quad_at(plan.subset[s]);
    ref.set(s, gmp.fc(q));
    for (std::size_t c = 0; c < std::size(kPerQuad); ++c) {
      if (kPerQuad[c].is_slow && !plan.slow[s]) continue;
      cols[first_per_quad + c].bits.set(s, kPerQuad[c].decide(cs, q));
      ++cols[first_per_quad + c].decided;
    }
    if ((s & 0x3ff) == 0) pp.hook()(s, plan.subset.size());
  }
  pp.hook()(plan.subset.size(), plan.subset.size());
  return ref;
}

// The per-quadruple paths on the plan's subset, then every query walked: any two answers that differ are a bug.
OracleCheck run_check(const ContactSet& cs, const CheckPlan& plan, std::vector<Column> cols, OracleCheck r,
                      const OracleCheckOptions& opt) {
  const std::vector<std::uint64_t>& subset = plan.subset;
  const std::vector<bool>& slow = plan.slow;
  r.queries = plan.queries;
  const std::size_t first_per_quad = cols.size();
  const BitVec ref = per_quad_columns(cs, plan, cols, opt);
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
      return !kPerQuad[c - first_per_quad].is_slow || slow[s];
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
        const Quad q = plan.quad_at(i);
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

const char* const kNotRunTwice = "exact (sign table): the judge's verdicts are the sign table's; not run a second time";

}  // namespace

OracleCheck check_planar_oracles(const ContactSet& cs, const std::vector<Quad>* qs, const BitVec& judge,
                                 const std::string& judge_name, const OracleCheckOptions& opt,
                                 bool judge_is_sign_table) {
  OracleCheck r;
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  const std::uint64_t total = quad_count(n);
  CheckPlan plan;
  plan.queries = qs ? qs->size() : total;
  plan.quad_at = [&](std::uint64_t i) { return qs ? (*qs)[i] : quad_unrank(i); };
  auto rank_at = [&](std::uint64_t i) { return qs ? quad_rank((*qs)[i]) : i; };
  // the queries the reference decides (all, or `reference_budget` spread evenly), and every how-many-th of them the
  // slow per-quadruple paths decide
  plan.subset = spread(plan.queries, opt.reference_budget);
  plan.slow.assign(plan.subset.size(), false);
  for (auto k : spread(plan.subset.size(), opt.per_quad_budget)) plan.slow[k] = true;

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
        cols.back().bits = BitVec(plan.queries);
        for (std::uint64_t i = 0; i < plan.queries; ++i) cols.back().bits.set(i, all.get(rank_at(i)));
      }
    };
    if (judge_is_sign_table)
      r.notes.push_back(kNotRunTwice);
    else
      batch("exact (sign table)",
            [](const ContactSet& c, BitVec& o, const Progress& p) { ex::planar_fc_exact_all(c, o, p); });
    batch("findints-exact (pencils)", ex::findints_exact_all);
  } else {
    r.notes.push_back("exact (sign table) and findints-exact (pencils) left out: C(n,4) = " + std::to_string(total) +
                      " exceeds the all-quadruple limit");
  }
  return run_check(cs, plan, std::move(cols), std::move(r), opt);
}

OracleCheck check_planar_oracles_shard(const ContactSet& cs, const Queries& qs, const BitVec& judge,
                                       const std::string& judge_name, const OracleCheckOptions& opt,
                                       bool judge_is_sign_table) {
  OracleCheck r;
  const std::uint64_t total = quad_count(static_cast<std::uint32_t>(cs.size()));
  CheckPlan plan;
  plan.queries = qs.count;
  plan.quad_at = [&](std::uint64_t i) { return qs.at(i); };
  // the whole set's subset (⌊k·T/B⌋ over the lexicographic positions) and slow marks (⌊m·G/P⌋ over the subset),
  // restricted to the shard: the N shards decide exactly the whole subset between them
  const std::uint64_t B = opt.reference_budget, P = opt.per_quad_budget;
  const std::uint64_t G = std::min(total, B);
  auto position = [&](std::uint64_t k) {  // the subset's k-th lexicographic position
    return total <= B ? k : static_cast<std::uint64_t>((static_cast<unsigned __int128>(k) * total) / B);
  };
  auto first_k = [&](std::uint64_t pos) {  // the least k whose position is ≥ pos
    if (total <= B) return pos;
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(pos) * B + total - 1) / total);
  };
  auto is_slow = [&](std::uint64_t k) {
    if (G <= P) return true;
    const auto m = static_cast<std::uint64_t>((static_cast<unsigned __int128>(k) * P + G - 1) / G);
    return m < P && static_cast<std::uint64_t>((static_cast<unsigned __int128>(m) * G) / P) == k;
  };
  for (std::uint64_t k = first_k(qs.start), end = std::min(G, first_k(qs.start + qs.count)); k < end; ++k) {
    plan.subset.push_back(position(k) - qs.start);
    plan.slow.push_back(is_slow(k));
  }
  std::vector<Column> cols;
  cols.push_back({"judge (" + judge_name + ")", true, judge, 0});
  auto batch = [&](const char* name, const ShardRun& run) {
    cols.push_back({name, true, BitVec(qs.count), 0});
    ProgressPrinter pp(std::string("check: ") + name, opt.progress);
    run(cs, qs.shard, cols.back().bits, pp.hook());
  };
  if (judge_is_sign_table)
    r.notes.push_back(kNotRunTwice);
  else
    batch("exact (sign table)", [](const ContactSet& c, Shard sh, BitVec& o, const Progress& p) {
      ex::planar_fc_exact_shard(exact_wrench_exprs(c), sh, o, p);
    });
  batch("findints-exact (pencils)", [](const ContactSet& c, Shard s, BitVec& out, const Progress& p) {
    ex::findints_exact_shard(c, false, s, out, p);
  });
  if (!ex::lex_table_fits(cs.size()))
    r.notes.push_back("exact's signs came from the pencils (the sign table exceeds its share of --max-memory): the two "
                      "batch paths share that code here");
  return run_check(cs, plan, std::move(cols), std::move(r), opt);
}

void merge_check(OracleCheck& a, const OracleCheck& b, std::size_t max_bugs) {
  a.queries += b.queries;
  a.reference_decided += b.reference_decided;
  a.disagreements += b.disagreements;
  for (std::size_t i = 0; i < a.paths.size() && i < b.paths.size(); ++i)
    a.paths[i].decided += b.paths[i].decided, a.paths[i].disagreements += b.paths[i].disagreements;
  for (const auto& bug : b.bugs)
    if (a.bugs.size() < max_bugs) a.bugs.push_back(bug);
  for (const auto& note : b.notes)
    if (std::find(a.notes.begin(), a.notes.end(), note) == a.notes.end()) a.notes.push_back(note);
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
