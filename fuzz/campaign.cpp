// fuzz/campaign.cpp — see campaign.hpp.
#include "fuzz/campaign.hpp"

#include <cstdlib>
#include <cstdio>
#include <map>

#include "fuzz/generators.hpp"
#include "fuzz/generators3d.hpp"
#include "harness/compare.hpp"
#include "peers/python_peer.hpp"
#include "peers/linearized.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"
#include "support/clock.hpp"

namespace fcv::fuzz {

namespace {
// scripts/check_certificates.py on one batch's certificates; its rejection is a FuzzBug. Without a runnable Python
// the campaign says so once on stderr (the certificates are then checked by complete's own exact checks only).
void certificate_check(const std::string& certs, const std::string& contacts, std::uint64_t undecided,
                       const std::string& out, const std::string& cls) {
  static const bool have_python = python_can_import("fractions");
  if (!have_python) {
    static bool said = false;
    if (!said)
      std::fprintf(stderr, "fcv fuzz: %s cannot run scripts/check_certificates.py: certificates not re-checked by it\n",
                   peer_python().c_str());
    said = true;
    return;
  }
  const std::string cmd = shell_quote(peer_python()) + " " + shell_quote(peer_script("check_certificates.py")) + " " +
                          shell_quote(certs) + " --contacts " + shell_quote(contacts) + " --quiet --max-undecided " +
                          std::to_string(undecided) + " > " + shell_quote(out) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::string said;
    if (std::FILE* f = std::fopen(out.c_str(), "r")) {
      char b[4096];
      const std::size_t k = std::fread(b, 1, sizeof b, f);
      said.assign(b, k);
      std::fclose(f);
    }
    throw FuzzBug("scripts/check_certificates.py rejects complete's certificates on a batch of class " + cls + ":\n" +
                  said);
  }
}
}  // namespace

std::vector<std::string> default_fuzz_methods(int dim) {
  std::vector<std::string> out;
  for (const Method* m : methods_with(dim == 3 ? Domain::SpatialFrictional : Domain::PlanarFrictionless, "", Tier::Float))
    if (!m->info.has_tag("sweep") && !m->info.has_tag("external") && m->info.property == "force-closure")
      out.push_back(m->name());
  return out;
}

namespace {
// One compare's faults, added to the class tally of each method, with the first reproducers (both dims; a filter's
// false positives are its job, not faults).
void add_tally(ClassTally& tally, const CompareResult& r, const ContactSet& set, const FuzzOptions& opt) {
  for (const auto& m : r.methods) {
    if (m.method->info.tier != Tier::Float) continue;
    for (auto& mt : tally.methods) {
      if (mt.name != m.method->name()) continue;
      if (m.method->info.contract != Contract::Necessary) mt.false_positive += m.false_positive;
      if (m.method->info.contract != Contract::Sufficient) mt.false_negative += m.false_negative;
      mt.hull_failed += m.failed;
      if (m.attributed) {
        mt.attributed = true;
        auto add = [](std::uint64_t* t, const Attribution& a) { t[0] += a.input, t[1] += a.rounding, t[2] += a.algorithmic; };
        if (m.method->info.contract != Contract::Necessary) add(mt.fp_attr, m.fp_attr);
        if (m.method->info.contract != Contract::Sufficient) add(mt.fn_attr, m.fn_attr);
      }
      mt.boundary_faults += m.boundary_faults;
      mt.boundary_grasps += m.boundary_grasps;
      for (std::size_t e = 0; e < m.examples.size() && mt.reproducers.size() < opt.reproducers; ++e) {
        Reproducer rep;
        for (auto i : m.examples[e]) rep.contacts.push_back(set.contacts[i]);
        rep.dim = set.dim;
        rep.mu = set.mu;
        rep.exact = m.example_truth[e];
        rep.said = !rep.exact;
        mt.reproducers.push_back(rep);
      }
    }
  }
}

// Appends set s to the batch `all` and every quadruple of s (indices into `all`) to quads.
void append_set(ContactSet& all, std::vector<Quad>& quads, const ContactSet& s) {
  const auto off = static_cast<std::uint32_t>(all.contacts.size());
  const auto n = static_cast<std::uint32_t>(s.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k)
        for (std::uint32_t l = k + 1; l < n; ++l) quads.push_back(Quad{off + i, off + j, off + k, off + l});
  all.contacts.insert(all.contacts.end(), s.contacts.begin(), s.contacts.end());
}

// One batch of sets of one spatial class, concatenated (μ per set: the sets go through compare() one μ at a
// time, so a batch is split by μ).
void spatial_batch(const GeneratorClass& gc, std::uint64_t seed, std::uint64_t batch,
                   const std::vector<std::string>& methods, const FuzzOptions& opt, ClassTally& tally) {
  SeededWords words(seed);
  std::map<double, std::pair<ContactSet, std::vector<Quad>>> by_mu;
  for (std::uint64_t b = 0; b < batch; ++b) {
    const ContactSet s = gc.make(words);
    auto& [all, quads] = by_mu[s.mu];
    all.object = gc.name;
    all.dim = 3;
    all.mu = s.mu;
    append_set(all, quads, s);
  }
  tally.sets += batch;
  const std::vector<std::string>& all_methods = methods;
  for (auto& [mu, sq] : by_mu) {
    const ContactSet& cs = sq.first;
    CompareOptions so;
    so.progress = false;
    so.quads = &sq.second;
    so.max_examples = opt.reproducers;
    so.oracle_max_bits = 53;
    so.filters_exactly_everywhere = false;
    so.attribute_filters = false;  // the faithful filter's many faults would each cost a CORE::Expr evaluation
    so.keep_oracle = true;         // complete's verdicts and certificate stages, for the reproducers and checks
    // complete's certificates go to a file that the independent checker (scripts/check_certificates.py: Python,
    // exact rationals, no shared code) re-verifies below
    PeerTempDir tmp("fuzz3d");
    ContactSet on_file = cs;
    on_file.file = tmp.file("set.contacts");
    write_contacts_file(on_file.file, on_file, "fcv fuzz --dim 3 batch");
    so.certificates = tmp.file("certs.json");
    const CompareResult r = compare(on_file, all_methods, so);
    certificate_check(so.certificates, on_file.file, r.oracle_undecided, tmp.file("check.txt"), tally.name);
    const std::vector<Verdict>& st = r.oracle_verdicts;
    tally.queries += r.queries;
    tally.fc += r.oracle_fc;
    tally.undecided += r.oracle_undecided;
    auto four = [&](const Quad& q) {
      ContactSet f;
      f.object = "fuzz-bug";
      f.dim = 3;
      f.mu = cs.mu;
      for (auto i : q) f.contacts.push_back(cs.contacts[i]);
      return f;
    };
    add_tally(tally, r, cs, opt);
    // the corrected filter, exactly, on the FC grasps its double code rejects
    const Method* corr = find_method("nsc-filter-corrected");
    std::vector<Quad> fcq;
    for (std::size_t i = 0; i < sq.second.size(); ++i)
      if (st[i] == Verdict::FC) fcq.push_back(sq.second[i]);
    std::vector<Verdict> cst;
    corr->decide(cs, fcq, cst);
    for (std::size_t i = 0; i < fcq.size(); ++i)
      if (cst[i] != Verdict::FC && !corr->exactly(cs, fcq[i]))
        throw FuzzBug("nsc-filter-corrected evaluated exactly (sound by construction) rejects a grasp complete "
                      "certifies FC, class " + tally.name + ":\n" + format_contacts(four(fcq[i])));
    // the inner approximation against the oracle, on every eighth grasp certified not FC (strictly)
    std::size_t seen = 0;
    for (std::size_t i = 0; i < sq.second.size(); ++i) {
      // strict certificates only: on a marginal grasp the 852-bit edges may stick out of the cones by 1e-256
      if (st[i] != Verdict::NotFC || r.oracle_stages[i] == "marginal" || seen++ % 8 != 0) continue;
      const Quad& q = sq.second[i];
      if (linearized_fc(cs, {q[0], q[1], q[2], q[3]}, 8, true))
        throw FuzzBug("the inscribed 8-edge pyramid (852 bits, exact LP) says FC where complete certifies not FC, "
                      "class " + tally.name + ":\n" + format_contacts(four(q)));
    }
  }
}
}  // namespace

std::vector<std::string> whole_set_methods(const std::vector<std::string>& methods) {
  std::vector<std::string> out;
  for (const auto& m : methods) {
    const Method* x = find_method(m);
    if (x && !x->can_fail && x->decide_all) out.push_back(m);
  }
  return out;
}

namespace {
// One whole set: compare on all its quadruples with every exact path cross-checked; a disagreement is a FuzzBug.
void whole_set_run(const ContactSet& set, const std::vector<std::string>& methods, const FuzzOptions& opt,
                   ClassTally& tally, std::uint64_t& checked) {
  CompareOptions co;
  co.progress = false;
  co.max_examples = opt.reproducers;
  co.check_oracles = true;
  co.check.per_quad_budget = opt.whole_oracle_quads;  // quickhull, lp, findints-exact per quadruple: a spread
  const CompareResult r = compare(set, methods, co);
  if (!r.check.ok())
    throw FuzzBug("exact paths disagree on a whole set of class " + tally.name + " (" + std::to_string(set.size()) +
                  " contacts):\n" + r.check.bugs.at(0) + "the whole set:\n" + format_contacts(set));
  for (const auto& p : r.check.paths) checked += p.decided;
  ++tally.sets;
  tally.queries += r.queries;
  tally.fc += r.oracle_fc;
  add_tally(tally, r, set, opt);
}
}  // namespace

namespace {

// One planar round of one class: a batch of sets concatenated into one contact set (the quadruples stay within each
// set), each set alone through every exact path first.
void planar_batch(const GeneratorClass& gc, std::uint64_t seed, std::uint64_t batch,
                  const std::vector<std::string>& methods, const FuzzOptions& opt, ClassTally& tally) {
  SeededWords words(seed);
  ContactSet all_sets;
  all_sets.object = gc.name;
  std::vector<Quad> quads;
  for (std::uint64_t b = 0; b < batch; ++b) {
    const ContactSet s = gc.make(words);
    append_set(all_sets, quads, s);
    // the set alone through the batch paths (sign table, findints-exact's pencils) and every per-quadruple
    // exact path, cross-checked (the concatenated batch below is decided per quadruple)
    CompareOptions cc;
    cc.progress = false;
    cc.check_oracles = true;
    const CompareResult chk = compare(s, {}, cc);
    if (!chk.check.ok())
      throw FuzzBug("exact paths disagree on a set of class " + tally.name + ":\n" + chk.check.bugs.at(0) +
                    "the whole set:\n" + format_contacts(s));
  }
  CompareOptions co;
  co.progress = false;
  co.quads = &quads;
  co.max_examples = opt.reproducers;
  // the exact paths are cross-checked set by set above (every quadruple of each set, batch paths included)
  const CompareResult r = compare(all_sets, methods, co);
  tally.sets += batch;
  tally.queries += r.queries;
  tally.fc += r.oracle_fc;
  add_tally(tally, r, all_sets, opt);
}

std::vector<ClassTally> empty_tallies(const std::vector<GeneratorClass>& classes, const std::vector<std::string>& ms) {
  std::vector<ClassTally> out;
  for (const auto& c : classes) {
    ClassTally t;
    t.name = c.name;
    t.what = c.what;
    for (const auto& m : ms) t.methods.push_back(MethodTally{m, 0, 0, 0, 0, 0, {}});
    out.push_back(t);
  }
  return out;
}

// Adds one unit's tally to the class's: counts, and the unit's reproducers after those kept so far (up to the cap),
// so that adding the units in campaign order gives the tally of one process running them in that order.
void merge_tally(ClassTally& into, const ClassTally& u, std::size_t reproducers) {
  into.sets += u.sets;
  into.queries += u.queries;
  into.fc += u.fc;
  into.undecided += u.undecided;
  for (std::size_t k = 0; k < into.methods.size(); ++k) {
    MethodTally& a = into.methods[k];
    const MethodTally& b = u.methods.at(k);
    a.false_positive += b.false_positive;
    a.false_negative += b.false_negative;
    a.hull_failed += b.hull_failed;
    a.boundary_faults += b.boundary_faults;
    a.boundary_grasps += b.boundary_grasps;
    a.attributed = a.attributed || b.attributed;
    for (int t = 0; t < 3; ++t) a.fp_attr[t] += b.fp_attr[t], a.fn_attr[t] += b.fn_attr[t];
    for (const auto& rep : b.reproducers)
      if (a.reproducers.size() < reproducers) a.reproducers.push_back(rep);
  }
}

const std::vector<GeneratorClass>& classes_of(int dim) {
  return dim == 3 ? spatial_generator_classes() : generator_classes();
}

std::vector<bool> chosen_classes(const FuzzOptions& opt) {
  const auto& classes = classes_of(opt.dim);
  std::vector<bool> chosen(classes.size(), opt.classes.empty());
  for (const auto& name : opt.classes) {
    std::size_t ci = 0;
    while (ci < classes.size() && classes[ci].name != name) ++ci;
    if (ci == classes.size())
      throw std::invalid_argument("unknown fuzz class '" + name + "' for dim " + std::to_string(opt.dim) +
                                  " (docs/corpus.md §Fuzz classes)");
    chosen[ci] = true;
  }
  return chosen;
}

std::uint64_t per_round(const FuzzOptions& opt) { return opt.dim == 3 ? 16 : 64; }

// One unit: a batch of sets of one class (its seed from the campaign seed, the round and the class), or one whole
// set of a whole-set class.
UnitResult run_unit(const FuzzOptions& opt, const std::vector<std::string>& methods, const FuzzUnit& u) {
  UnitResult r;
  r.unit = u;
  if (!u.whole) {
    const GeneratorClass& gc = classes_of(opt.dim)[u.cls];
    r.tally = empty_tallies({gc}, methods).at(0);
    const std::uint64_t seed = opt.seed * 0x9e3779b97f4a7c15ULL + u.index * 131 + u.cls;
    if (opt.dim == 3) spatial_batch(gc, seed, u.batch, methods, opt, r.tally);
    else planar_batch(gc, seed, u.batch, methods, opt, r.tally);
    return r;
  }
  const auto& wc = whole_set_classes();
  r.tally = empty_tallies({wc[u.cls]}, whole_set_methods(methods)).at(0);
  SeededWords words(opt.seed * 0xc2b2ae3d27d4eb4fULL + u.index * 977 + u.cls);
  ContactSet set = wc[u.cls].make(words);
  set.file = "whole set " + std::to_string(u.index) + " of class " + wc[u.cls].name;
  whole_set_run(set, whole_set_methods(methods), opt, r.tally, r.checked_paths);
  return r;
}

FuzzResult empty_result(const FuzzOptions& opt, const std::vector<std::string>& methods) {
  FuzzResult res;
  res.seed = opt.seed;
  res.dim = opt.dim;
  res.classes = empty_tallies(classes_of(opt.dim), methods);
  if (opt.dim == 2 && opt.whole_count) res.whole = empty_tallies(whole_set_classes(), whole_set_methods(methods));
  return res;
}

void add_unit(FuzzResult& res, const UnitResult& u, const FuzzOptions& opt) {
  merge_tally(u.unit.whole ? res.whole.at(u.unit.cls) : res.classes.at(u.unit.cls), u.tally, opt.reproducers);
  res.whole_checked_paths += u.checked_paths;
}

// Only the chosen classes, in their order.
void keep_chosen(FuzzResult& res, const FuzzOptions& opt) {
  const auto chosen = chosen_classes(opt);
  std::vector<ClassTally> kept;
  for (std::size_t ci = 0; ci < res.classes.size(); ++ci)
    if (chosen[ci]) kept.push_back(std::move(res.classes[ci]));
  res.classes = std::move(kept);
}

void unit_progress(const FuzzOptions& opt, const std::vector<FuzzUnit>& units, std::size_t i, std::uint64_t queries,
                   const Stopwatch& clock) {
  if (!opt.progress) return;
  const FuzzUnit& u = units[i];
  const bool last_of_round = i + 1 == units.size() || units[i + 1].whole != u.whole || units[i + 1].index != u.index;
  if (!last_of_round) return;
  if (u.whole)
    std::fprintf(stderr, "fcv fuzz: whole sets %llu/%llu per class, %.1f s\n",
                 static_cast<unsigned long long>(u.index + 1), static_cast<unsigned long long>(opt.whole_count),
                 clock.seconds());
  else
    std::fprintf(stderr, "fcv fuzz: round %llu, %.1f s, %llu quadruples\n", static_cast<unsigned long long>(u.index + 1),
                 clock.seconds(), static_cast<unsigned long long>(queries));
}

// A campaign with a time budget: rounds until the budget is spent (not sharded: its units depend on the clock).
FuzzResult run_timed(const FuzzOptions& opt, const std::vector<std::string>& methods) {
  FuzzResult res = empty_result(opt, methods);
  const auto chosen = chosen_classes(opt);
  const std::uint64_t target_sets = opt.count ? opt.count : ~std::uint64_t{0};
  const Stopwatch clock;
  auto out_of_time = [&] { return clock.seconds() >= opt.seconds; };
  std::uint64_t queries = 0;
  for (std::uint64_t round = 0;; ++round) {
    bool done = true;
    for (std::size_t ci = 0; ci < chosen.size(); ++ci) {
      const ClassTally& tally = res.classes[ci];
      if (!chosen[ci] || tally.sets >= target_sets) continue;
      done = false;
      const FuzzUnit u{false, ci, round, std::min(per_round(opt), target_sets - tally.sets)};
      const UnitResult r = run_unit(opt, methods, u);
      queries += r.tally.queries;
      add_unit(res, r, opt);
      if (out_of_time()) break;
    }
    if (opt.progress && !done)
      std::fprintf(stderr, "fcv fuzz: round %llu, %.1f s, %llu quadruples\n", static_cast<unsigned long long>(round + 1),
                   clock.seconds(), static_cast<unsigned long long>(queries));
    if (done || out_of_time()) break;
  }
  keep_chosen(res, opt);
  std::vector<FuzzUnit> whole;
  for (const auto& u : fuzz_units(opt))
    if (u.whole) whole.push_back(u);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    add_unit(res, run_unit(opt, methods, whole[i]), opt);
    unit_progress(opt, whole, i, 0, clock);
  }
  res.seconds = clock.seconds();
  return res;
}

}  // namespace

std::vector<FuzzUnit> fuzz_units(const FuzzOptions& opt) {
  std::vector<FuzzUnit> units;
  const auto chosen = chosen_classes(opt);
  const std::uint64_t target = opt.count ? opt.count : 200;
  if (!(opt.seconds > 0))
    for (std::uint64_t round = 0; round * per_round(opt) < target; ++round)
      for (std::size_t ci = 0; ci < chosen.size(); ++ci)
        if (chosen[ci]) units.push_back({false, ci, round, std::min(per_round(opt), target - round * per_round(opt))});
  if (opt.dim == 2)
    for (std::uint64_t k = 0; k < opt.whole_count; ++k)
      for (std::size_t ci = 0; ci < whole_set_classes().size(); ++ci) units.push_back({true, ci, k, 1});
  return units;
}

std::vector<UnitResult> run_fuzz_units(const FuzzOptions& opt, Shard shard) {
  const auto methods = opt.methods.empty() ? default_fuzz_methods(opt.dim) : opt.methods;
  const auto units = fuzz_units(opt);
  const Stopwatch clock;
  std::vector<UnitResult> out;
  std::uint64_t queries = 0;
  const std::size_t mine = units.size() / shard.count + (shard.k < units.size() % shard.count ? 1 : 0);
  for (std::size_t i = shard.k; i < units.size(); i += shard.count) {
    const Stopwatch unit_clock;
    out.push_back(run_unit(opt, methods, units[i]));
    out.back().position = i;
    out.back().seconds = unit_clock.seconds();
    queries += out.back().tally.queries;
    if (shard.count == 1) unit_progress(opt, units, i, queries, clock);
    else if (opt.progress)
      std::fprintf(stderr, "fcv fuzz: shard %u/%u, unit %zu/%zu, %.1f s\n", shard.k, shard.count, out.size(), mine,
                   clock.seconds());
  }
  return out;
}

FuzzResult merge_fuzz_units(const FuzzOptions& opt, const std::vector<UnitResult>& units) {
  const auto methods = opt.methods.empty() ? default_fuzz_methods(opt.dim) : opt.methods;
  FuzzResult res = empty_result(opt, methods);
  for (const auto& u : units) add_unit(res, u, opt), res.seconds += u.seconds;
  keep_chosen(res, opt);
  return res;
}

FuzzResult run_fuzz(const FuzzOptions& opt) {
  const auto methods = opt.methods.empty() ? default_fuzz_methods(opt.dim) : opt.methods;
  if (opt.seconds > 0) return run_timed(opt, methods);
  const Stopwatch clock;
  FuzzResult res = merge_fuzz_units(opt, run_fuzz_units(opt, Shard{0, 1}));
  res.seconds = clock.seconds();
  return res;
}

namespace {
// One class of a campaign: its counts, and per method faults, ratio and reproducers.
void class_json(Json& j, const ClassTally& c, int dim) {
  j.begin_object();
  j.field("name", c.name);
  j.field("what", c.what);
  j.field("sets", c.sets);
  j.field("queries", c.queries);
  j.field("fc", c.fc);
  if (dim == 3) j.field("undecided", c.undecided);
  j.key("methods");
  j.begin_array();
  for (const auto& m : c.methods) {
    j.begin_object();
    j.field("name", m.name);
    j.field("faults", m.faults());
    const std::uint64_t decided = c.queries - c.undecided;
    j.field("fault_ratio", decided ? double(m.faults()) / double(decided) : 0.0);
    j.field("false_positive", m.false_positive);
    j.field("false_negative", m.false_negative);
    j.field("hull_failed", m.hull_failed);
    const Method* me = find_method(m.name);
    if (me && me->info.boundary != Boundary::Undeclared) {
      j.field("boundary_grasps", m.boundary_grasps);
      j.field("boundary_faults", m.boundary_faults);
    }
    if (m.attributed) {
      j.key("attribution");
      j.begin_object();
      for (const auto& [key, t] : {std::pair{"false_positive", m.fp_attr}, std::pair{"false_negative", m.fn_attr}}) {
        j.key(key);
        j.begin_object();
        j.field("input", t[0]);
        j.field("rounding", t[1]);
        j.field(me && !me->persists_label.empty() ? me->persists_label : std::string("algorithmic"), t[2]);
        j.end_object();
      }
      j.end_object();
    }
    j.key("reproducers");
    j.begin_array();
    for (const auto& rep : m.reproducers) {
      j.begin_object();
      j.key("contacts");
      j.begin_array();
      for (const auto& k : rep.contacts) {
        j.begin_array();
        if (rep.dim == 3)
          for (double x : {k.p[0], k.p[1], k.p[2], k.n[0], k.n[1], k.n[2]}) j.value(hexfloat(x));
        else
          for (double x : {k.p[0], k.p[1], k.n[0], k.n[1]}) j.value(hexfloat(x));
        j.end_array();
      }
      j.end_array();
      if (rep.dim == 3) j.field("mu", hexfloat(rep.mu));
      j.field("exact", rep.exact ? "fc" : "not-fc");
      j.field("said", rep.said ? "fc" : "not-fc");
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}
}  // namespace

void fuzz_json(Json& j, const FuzzResult& r, bool with_timing) {
  j.begin_object();
  j.field("seed", r.seed);
  j.field("dim", static_cast<std::uint64_t>(r.dim));
  if (with_timing) j.field("seconds", r.seconds);
  j.key("classes");
  j.begin_array();
  for (const auto& c : r.classes) class_json(j, c, r.dim);
  j.end_array();
  if (!r.whole.empty()) {
    j.key("whole_sets");
    j.begin_object();
    j.field("checked_decisions", r.whole_checked_paths);
    j.key("classes");
    j.begin_array();
    for (const auto& c : r.whole) class_json(j, c, 2);
    j.end_array();
    j.end_object();
  }
  j.end_object();
}

namespace {
// The rows of one table of classes: name, (sets), queries, FC, (undecided), then each method's fault ratio (%) over
// the decided queries.
std::string class_rows(const std::vector<ClassTally>& classes, int dim, bool with_sets, int name_width) {
  std::string s;
  char b[256];
  std::snprintf(b, sizeof b, "%-*s", name_width, "class");
  s += b;
  if (with_sets) {
    std::snprintf(b, sizeof b, " %5s", "sets");
    s += b;
  }
  std::snprintf(b, sizeof b, " %9s %9s", "queries", "FC");
  s += b;
  if (dim == 3) {
    std::snprintf(b, sizeof b, " %9s", "undecided");
    s += b;
  }
  for (const auto& m : classes[0].methods) {
    std::snprintf(b, sizeof b, " %15s", m.name.c_str());
    s += b;
  }
  s += "\n";
  for (const auto& c : classes) {
    std::snprintf(b, sizeof b, "%-*s", name_width, c.name.c_str());
    s += b;
    if (with_sets) {
      std::snprintf(b, sizeof b, " %5llu", static_cast<unsigned long long>(c.sets));
      s += b;
    }
    std::snprintf(b, sizeof b, " %9llu %9llu", static_cast<unsigned long long>(c.queries),
                  static_cast<unsigned long long>(c.fc));
    s += b;
    if (dim == 3) {
      std::snprintf(b, sizeof b, " %9llu", static_cast<unsigned long long>(c.undecided));
      s += b;
    }
    for (const auto& m : c.methods) {
      const std::uint64_t decided = c.queries - c.undecided;
      std::snprintf(b, sizeof b, " %15.4f", decided ? 100.0 * double(m.faults()) / double(decided) : 0.0);
      s += b;
    }
    s += "\n";
  }
  return s;
}
}  // namespace

std::string fuzz_table(const FuzzResult& r) {
  std::string s;
  char b[256];
  std::snprintf(b, sizeof b, "fcv fuzz: seed %llu, fault ratio (%%) per degeneracy class and method\n",
                static_cast<unsigned long long>(r.seed));
  s += b;
  if (r.classes.empty()) return s;
  s += class_rows(r.classes, r.dim, false, 20);
  if (!r.whole.empty()) {
    std::snprintf(b, sizeof b,
                  "whole contact sets (5-40 contacts, all quadruples; every exact path cross-checked: %llu decisions, "
                  "no disagreement)\n",
                  static_cast<unsigned long long>(r.whole_checked_paths));
    s += b;
    s += class_rows(r.whole, 2, true, 24);
  }
  return s;
}

}  // namespace fcv::fuzz
