// harness/compare.cpp — see compare.hpp. The steps of one comparison, each a function: choose the queries, run the
// oracle (with its certificates), the kernel checker, the third reference, then per method its verdicts, the counts
// by contract, the float-wrench reference, the exact evaluation and the attribution of its faults.
#include "harness/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "exact/planar_boundary.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/json.hpp"
#include "harness/progress.hpp"
#include "harness/registry.hpp"
#include "model/exact_number.hpp"
#include "model/wrench.hpp"
#include "support/clock.hpp"
#include "support/memory.hpp"
#include "support/parallel.hpp"

namespace fcv {

namespace {
constexpr std::uint64_t kMaxSpatialAll = 200000000ULL;        // a spatial all-quadruple run lists its quadruples

// The k lexicographically smallest quadruples offered (examples: the same for any order of the walk, and for any
// split into shards, whose quadruples are lexicographic runs).
struct Smallest {
  std::size_t k;
  std::vector<std::pair<Quad, bool>> items;  // sorted
  explicit Smallest(std::size_t k_) : k(k_) {}
  void offer(const Quad& q, bool truth) {
    if (k == 0 || (items.size() == k && !(q < items.back().first))) return;
    auto it = std::lower_bound(items.begin(), items.end(), q, [](const auto& a, const Quad& b) { return a.first < b; });
    items.insert(it, {q, truth});
    if (items.size() > k) items.pop_back();
  }
};

// One method's verdicts on the queries: FC bits, and the Failed (or, for an oracle, Undecided) ones.
struct Verdicts {
  BitVec fc, other;
  std::vector<std::string> stages;  // a certifying oracle: each certificate's stage
};

std::uint64_t popcount3(const BitVec& a, const BitVec& b, const BitVec& c, std::uint64_t (*f)(std::uint64_t, std::uint64_t, std::uint64_t)) {
  std::uint64_t n = 0;
  const auto &x = a.words(), &y = b.words(), &z = c.words();
  for (std::size_t i = 0; i < x.size(); ++i) n += static_cast<std::uint64_t>(__builtin_popcountll(f(x[i], y[i], z[i])));
  return n;
}
// a & ~b & ~c
std::uint64_t count_and_not2(const BitVec& a, const BitVec& b, const BitVec& c) {
  return popcount3(a, b, c, [](std::uint64_t x, std::uint64_t y, std::uint64_t z) { return x & ~y & ~z; });
}
std::uint64_t count_and(const BitVec& a, const BitVec& b) {
  return popcount3(a, b, b, [](std::uint64_t x, std::uint64_t y, std::uint64_t) { return x & y; });
}

// Stage tallies of the exact runs, by run (CompareResult::stages).
struct StageNotes {
  CompareResult& r;
  StageCounts st0 = stage_tally().read();
  void reset() { st0 = stage_tally().read(); }
  void note(const std::string& name) {
    const StageCounts now = stage_tally().read(), d = stage_delta(st0, now);
    if (d.total()) r.stages.emplace_back(name, d);
    st0 = now;
  }
};

// Verdicts of queries i0, i0+1, … into the bit vectors (a word at a time where i0 is word-aligned: the batch sizes
// are multiples of 64).
void set_verdict_bits(const std::vector<Verdict>& vs, std::uint64_t i0, Verdicts& v) {
  std::size_t k = 0;
  if (i0 % 64 == 0) {
    auto &fw = v.fc.words(), &ow = v.other.words();
    for (; k + 64 <= vs.size(); k += 64) {
      std::uint64_t f = 0, o = 0;
      for (unsigned b = 0; b < 64; ++b) {
        const auto x = static_cast<std::uint8_t>(vs[k + b]);
        f |= static_cast<std::uint64_t>(x == 1) << b;
        o |= static_cast<std::uint64_t>(x > 1) << b;
      }
      fw[(i0 + k) / 64] = f;
      ow[(i0 + k) / 64] = o;
    }
  }
  for (; k < vs.size(); ++k) {
    const Verdict x = vs[k];
    if (x == Verdict::FC) v.fc.set(i0 + k, true);
    else if (x != Verdict::NotFC) v.other.set(i0 + k, true);
  }
}

// Where certificates go, entry by entry (docs/formats.md §Certificates: one per line, joined by ",\n"). An oracle's:
// one per query, all to `main`. A method's claims (one per FC verdict): to `main`, or to `refuted` when the oracle
// says not FC there (a soundness violation; its certificate cannot be valid, and the checker must reject it).
struct CertSink {
  std::ofstream* main = nullptr;
  std::ofstream* refuted = nullptr;
  const Verdicts* oracle = nullptr;  // with refuted
  bool first_main = true, first_refuted = true;
  void put(std::ofstream& o, bool& first, const std::string& c) {
    o << (first ? "\n" : ",\n") << c;
    first = false;
  }
  void write(const CertifiedBatch& cb, std::uint64_t i0) {
    std::size_t c = 0;
    for (std::size_t k = 0; k < cb.verdicts.size() && c < cb.certificates.size(); ++k) {
      if (!refuted) {
        put(*main, first_main, cb.certificates[c++]);
        continue;
      }
      if (cb.verdicts[k] != Verdict::FC) continue;
      const bool refuted_here = !oracle->fc.get(i0 + k) && !oracle->other.get(i0 + k);
      if (refuted_here) put(*refuted, first_refuted, cb.certificates[c++]);
      else put(*main, first_main, cb.certificates[c++]);
    }
  }
};

// The verdicts of a method on the queries, batch by batch (a certifying oracle: with stages and certificates).
void decide_batches(const Method& m, const ContactSet& cs, const Queries& qs, const CompareOptions& opt,
                    const std::string& label, Verdicts& v, CertSink* certs, const Certify* cf) {
  ProgressPrinter pp(label, opt.progress);
  v.fc = BitVec(qs.count);
  v.other = BitVec(qs.count);
  const bool certify = cf != nullptr;
  const std::size_t chunk = certify ? 4096 : m.batch;
  if (!certify && m.concurrent && chunk % 64 == 0) {  // batches at once, each into its own words
    const std::uint64_t chunks = (qs.count + chunk - 1) / chunk;
    std::vector<std::size_t> wrong;
    std::mutex mu;
    parallel_for(chunks, [&](std::size_t c) {
      std::vector<Quad> b;
      std::vector<Verdict> out;
      const std::uint64_t i0 = c * chunk, i1 = std::min<std::uint64_t>(qs.count, i0 + chunk);
      qs.slice(i0, i1, b);
      m.decide(cs, b, out);
      if (out.size() != b.size()) {
        std::lock_guard<std::mutex> lock(mu);
        wrong.push_back(c);
        return;
      }
      set_verdict_bits(out, i0, v);
    }, 1);
    if (!wrong.empty()) throw std::runtime_error("method '" + m.name() + "' answered the wrong number of grasps");
    pp.hook()(qs.count, qs.count);
    return;
  }
  std::vector<Quad> batch;
  CertifiedBatch cb;
  for (std::uint64_t i0 = 0; i0 < qs.count; i0 += chunk) {
    const std::uint64_t i1 = std::min<std::uint64_t>(qs.count, i0 + chunk);
    qs.slice(i0, i1, batch);
    if (certify) (*cf)(cs, batch, opt.oracle_max_bits, certs != nullptr, cb);
    else m.decide(cs, batch, cb.verdicts);
    if (cb.verdicts.size() != batch.size())
      throw std::runtime_error("method '" + m.name() + "' answered the wrong number of grasps");
    set_verdict_bits(cb.verdicts, i0, v);
    if (m.certify) v.stages.insert(v.stages.end(), cb.stages.begin(), cb.stages.end());
    if (certs) certs->write(cb, i0);
    pp.hook()(i1, qs.count);
  }
}

// All verdicts: the whole-set run when the method has one and cannot fail, batches otherwise. A certifying oracle
// runs its certify(); a method whose claims are asked for (certs, and no certify) its certify_claims().
Verdicts verdicts(const Method& m, const ContactSet& cs, const Queries& qs, const CompareOptions& opt,
                  double* seconds, CertSink* certs = nullptr, const std::string& label = "") {
  run_method_check(m, cs, qs.all());
  Verdicts v;
  const Certify* cf = m.certify ? &m.certify : certs && m.certify_claims ? &m.certify_claims : nullptr;
  if (qs.all() && m.decide_all && !m.can_fail && !cf) {
    v.fc = run_method(m, cs, opt.progress, seconds);
    v.other = BitVec(qs.count);
    return v;
  }
  if (qs.sharded() && !m.can_fail && !cf && (m.decide_shard || m.enumerate)) {  // the shard's bulk run
    const Stopwatch sw;
    ProgressPrinter pp(label.empty() ? m.name() : label, opt.progress);
    v.fc = BitVec(qs.count);
    v.other = BitVec(qs.count);
    (m.decide_shard ? m.decide_shard : shard_run_of(m.enumerate))(cs, qs.shard, v.fc, pp.hook());
    if (seconds) *seconds = sw.seconds();
    return v;
  }
  const Stopwatch sw;
  decide_batches(m, cs, qs, opt, label.empty() ? m.name() : label, v, certs, cf);
  if (seconds) *seconds = sw.seconds();
  return v;
}

std::string mu_text(double mu) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", mu);
  return b;
}

// The oracle's verdicts, with its certificates written to opt.certificates when asked.
Verdicts run_oracle(const ContactSet& cs, const Queries& qs, const CompareOptions& opt, CompareResult& r) {
  const bool certs = !opt.certificates.empty();
  if (certs && !r.oracle->certify) throw std::invalid_argument("--certificates needs the oracle 'complete'");
  std::ofstream out;
  if (certs) {
    out.open(opt.certificates, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + opt.certificates);
    out << certificate_file_head(cs);
  }
  CertSink sink{&out};
  Verdicts v = verdicts(*r.oracle, cs, qs, opt, &r.oracle_seconds, certs ? &sink : nullptr);
  if (certs) {
    out << certificate_file_tail();
    if (!out) throw std::runtime_error("cannot write " + opt.certificates);
  }
  r.oracle_fc = v.fc.count();
  r.oracle_undecided = v.other.count();
  r.oracle_not_fc = r.queries - r.oracle_fc - r.oracle_undecided;
  for (const auto& s : v.stages) ++r.certificate_stages[s];
  if (opt.keep_oracle) {
    r.oracle_stages = v.stages;
    r.oracle_verdicts.resize(qs.count);
    for (std::uint64_t i = 0; i < qs.count; ++i)
      r.oracle_verdicts[i] = v.fc.get(i) ? Verdict::FC : v.other.get(i) ? Verdict::Undecided : Verdict::NotFC;
  }
  return v;
}

// The one refusal of a run that does not fit --max-memory: "N contacts give Q quadruples: WHAT [SIZE], more than …".
[[noreturn]] void refuse_memory(const ContactSet& cs, std::uint64_t q, const std::string& what, std::uint64_t bytes) {
  throw std::invalid_argument(std::to_string(cs.size()) + " contacts give " + std::to_string(q) + " quadruples: " + what +
                              (bytes ? " " + size_text(bytes) : std::string()) + ", more than --max-memory " +
                              size_text(memory_limit()) + " allows (a larger --max-memory, or --sample K)");
}

// An all-quadruple compare holds at its peak the oracle's two verdict vectors, the judged method's two, one exact
// evaluation (attribution), the third reference's two, the float-wrench references, and with keep_verdicts two per
// method: refused before any work when that exceeds memory_limit() (--max-memory).
std::uint64_t peak_vectors(const std::vector<const Method*>& ms, const CompareOptions& opt) {
  std::uint64_t vectors = 5 + (opt.geometry ? 2 : 0) + (opt.keep_verdicts ? 2 * ms.size() : 0);
  for (const Method* m : ms) vectors += m && m->rounded_wrenches ? 1 : 0;
  return vectors;
}
void check_memory(const ContactSet& cs, const std::vector<const Method*>& ms, const CompareOptions& opt, std::uint64_t q) {
  const std::uint64_t vectors = peak_vectors(ms, opt);
  const std::uint64_t need = vectors * verdict_bytes(q);
  if (need <= memory_limit()) return;
  refuse_memory(cs, q,
                "this compare keeps up to " + std::to_string(vectors) + " verdict vectors of " +
                    size_text(verdict_bytes(q)) + " (" + size_text(need) + ")",
                0);
}

}  // namespace

std::uint64_t verdict_bytes(std::uint64_t quads) { return (quads + 63) / 64 * 8; }

std::string certificate_file_head(const ContactSet& cs) {
  return "{\"input\":{\"file\":" + Json::quote(cs.file) + ",\"object\":" + Json::quote(cs.object) + ",\"dim\":3,\"n\":" +
         std::to_string(cs.size()) + ",\"mu\":" + mu_text(cs.mu) + "},\"mu\":\"" + rational_string(exact_q(cs.mu)) +
         "\",\"certificates\":[";
}

std::string certificate_file_tail() { return "\n]}\n"; }

std::uint64_t MethodResult::faults() const {
  switch (method->info.contract) {
    case Contract::Necessary: return false_negative;
    case Contract::Sufficient: return false_positive;
    case Contract::DecidesFC: break;
  }
  return false_positive + false_negative;
}

std::uint64_t MethodResult::geo_faults() const {
  switch (method->info.contract) {
    case Contract::Necessary: return geo_false_negative;
    case Contract::Sufficient: return geo_false_positive;
    case Contract::DecidesFC: break;
  }
  return geo_false_positive + geo_false_negative;
}

const MethodResult* CompareResult::result_of(const Method* m) const {
  for (const auto& x : methods)
    if (x.method == m) return &x;
  return nullptr;
}

bool CompareResult::ok() const { return !checked || (check.ok() && spatial_check.violations == 0); }

std::uint64_t run_method_check(const Method& m, const ContactSet& cs, bool all_quadruples) {
  if (!m.is_available()) throw std::invalid_argument("method '" + m.name() + "' is not available: " + m.why_unavailable);
  if (m.info.domain == Domain::PlanarFrictionless && !domain_accepts(m.info.domain, cs))
    throw std::invalid_argument("method '" + m.name() + "' takes planar frictionless contacts (dim 2, mu 0)");
  if (m.spatial() && cs.dim != 3)
    throw std::invalid_argument("method '" + m.name() + "' takes spatial contacts (dim 3)");
  const std::uint64_t q = quad_count(cs.size());
  if (!all_quadruples) return q;
  if (verdict_bytes(q) > memory_limit()) refuse_memory(cs, q, "one verdict vector of them takes", verdict_bytes(q));
  return q;
}

BitVec run_method(const Method& m, const ContactSet& cs, bool progress, double* seconds) {
  const std::uint64_t q = run_method_check(m, cs);
  if (!m.decide_all) throw std::invalid_argument("method '" + m.name() + "' has no whole-set run");
  BitVec out(q);
  ProgressPrinter pp(m.name(), progress);
  const Stopwatch sw;
  m.decide_all(cs, out, pp.hook());
  if (seconds) *seconds = sw.seconds();
  return out;
}

namespace {

// "(use --oracle X)": the oracle of a property, for the message of a method judged by another property's oracle.
std::string property_hint(const std::string& property) {
  for (const auto& m : registry())
    if (m.info.tier == Tier::Oracle && m.info.property == property) return " (use --oracle " + m.name() + ")";
  return "";
}

// The oracle and the methods, looked up and checked against the input (the messages the CLI prints).
std::vector<const Method*> resolve(const ContactSet& cs, const std::vector<std::string>& names,
                                   const CompareOptions& opt, CompareResult& r) {
  const bool spatial = cs.dim == 3;
  const std::string oracle = opt.oracle.empty() ? judge_of(r.domain).name() : opt.oracle;
  r.oracle = find_method(oracle);
  if (!r.oracle) throw std::invalid_argument("unknown oracle '" + oracle + "'");
  if (spatial && (!r.oracle->spatial() || r.oracle->info.tier == Tier::Float))
    throw std::invalid_argument("oracle '" + oracle + "' is not a spatial exact oracle (use complete)");
  if (!spatial && r.oracle->info.tier == Tier::Float)
    throw std::invalid_argument("--oracle takes a method of tier exact or oracle; '" + oracle + "' is a float method");
  if (spatial) run_method_check(*r.oracle, cs, false);
  std::vector<const Method*> ms;
  for (const auto& n : names) {
    const Method* m = find_method(n);
    if (!m) throw std::invalid_argument("unknown method '" + n + "' (fcv methods lists them)");
    if (!m->is_available()) throw std::invalid_argument("method '" + n + "' is not available: " + m->why_unavailable);
    if (m->info.property != r.oracle->info.property)
      throw std::invalid_argument("method '" + n + "' decides " + m->info.property + ", the oracle '" +
                                  r.oracle->name() + "' " + r.oracle->info.property +
                                  property_hint(m->info.property));
    if (spatial) {
      run_method_check(*m, cs, false);
      if (!m->spatial()) throw std::invalid_argument("method '" + n + "' takes planar contacts");
    }
    ms.push_back(m);
  }
  if (spatial && cs.size() < 4) throw std::invalid_argument("a spatial compare needs at least 4 contacts");
  return ms;
}

// The queries: explicit, a sample, or every quadruple (colex ranks in 2D; a lexicographic list in 3D, whose methods
// all decide in batches).
Queries choose_queries(const ContactSet& cs, const CompareOptions& opt, CompareResult& r, std::vector<Quad>& list,
                       const LexRanker& lex) {
  Queries qs;
  const ShardSpan span = shard_span(static_cast<std::uint32_t>(cs.size()), opt.shard);
  const bool spatial = r.domain == Domain::SpatialFrictional;
  if (opt.quads || opt.sample) {
    if (!spatial) run_method_check(*r.oracle, cs, false);  // input kind
    list = opt.quads ? *opt.quads : sample_quads(static_cast<std::uint32_t>(cs.size()), opt.sample, opt.seed);
    r.sampled = true;
    r.seed = opt.quads ? 0 : opt.seed;
    qs.list = &list;
    qs.count = list.size();
  } else if (spatial) {
    if (quad_count(cs.size()) > kMaxSpatialAll)
      throw std::invalid_argument(std::to_string(cs.size()) + " contacts: too many quadruples for an all-quadruple "
                                  "spatial run; use --sample K");
    list = sample_quads(static_cast<std::uint32_t>(cs.size()), quad_count(cs.size()), 1);  // all, lexicographic
    if (!opt.shard.all())  // the shard's run of them
      list = std::vector<Quad>(list.begin() + static_cast<std::ptrdiff_t>(span.start),
                               list.begin() + static_cast<std::ptrdiff_t>(span.start + span.count));
    qs.list = &list;
    qs.count = list.size();
  } else if (!opt.shard.all()) {
    qs.shard = opt.shard;
    qs.n = static_cast<std::uint32_t>(cs.size());
    qs.lex = &lex;
    qs.start = span.start;
    qs.count = span.count;
  } else {
    qs.count = quad_count(cs.size());
  }
  r.queries = qs.count;
  return qs;
}

// The third reference: the oracle on the object's exact geometry, and its boundary grasps (planar: the origin on the
// hull's boundary, decided exactly; spatial: the oracle's marginal certificates).
struct Truth {
  Verdicts v;
  BitVec boundary;
};
Truth geometry_reference(const ContactSet& cs, const Queries& qs, const Verdicts& oracle, const CompareOptions& opt,
                         CompareResult& r, StageNotes& notes) {
  const ContactSet& g = *opt.geometry;
  GeometryReference& gr = r.geometry;
  gr = open_geometry_reference(cs, g);
  const Stopwatch sw;
  bool same = true;
  for (std::size_t i = 0; i < cs.size() && same; ++i)
    same = cs.contacts[i].p == g.contacts[i].p && cs.contacts[i].n == g.contacts[i].n;
  Truth t;
  CompareOptions go = opt;
  go.certificates.clear();
  t.v = same ? oracle : verdicts(*r.oracle, g, qs, go, nullptr, nullptr, r.oracle->name() + " on the exact geometry");
  if (!same) notes.note(r.oracle->name() + " on the exact geometry");
  t.boundary = BitVec(qs.count);
  if (r.domain == Domain::SpatialFrictional) {
    for (std::uint64_t i = 0; i < qs.count; ++i) t.boundary.set(i, !t.v.fc.get(i) && !t.v.other.get(i) && t.v.stages[i] == "marginal");
  } else {
    if (qs.sharded()) {
      ProgressPrinter pp("boundary grasps of the exact geometry", opt.progress);
      ex::planar_in_hull_shard(g, qs.shard, t.boundary, pp.hook());
    } else if (!qs.all()) {
      for (std::uint64_t i = 0; i < qs.count; ++i) t.boundary.set(i, ex::planar_in_hull(g, qs.at(i)));
    } else {
      ProgressPrinter pp("boundary grasps of the exact geometry", opt.progress);
      ex::planar_in_hull_all(g, t.boundary, pp.hook());
    }
    notes.note("boundary grasps of the exact geometry");
    for (std::size_t w = 0; w < t.boundary.words().size(); ++w) t.boundary.words()[w] &= ~t.v.fc.words()[w];
  }
  gr.fc = t.v.fc.count();
  gr.undecided = t.v.other.count();
  gr.boundary = t.boundary.count();
  gr.input_false_positive = count_and_not2(oracle.fc, t.v.fc, t.v.other);
  gr.input_false_negative = count_and_not2(t.v.fc, oracle.fc, oracle.other);
  gr.seconds = sw.seconds();
  return t;
}

// The boundary faults of a method with a declared convention (docs/external-methods.md §Boundary grasps): on each
// boundary grasp the expected answer is the convention's, judged by the contract.
std::uint64_t boundary_faults(const Method& m, const BitVec& fc, const BitVec& boundary) {
  const Contract c = m.info.contract;
  switch (m.info.boundary) {
    case Boundary::NotFC: return c == Contract::Necessary ? 0 : count_and(fc, boundary);
    case Boundary::FC: return c == Contract::Sufficient ? 0 : boundary.count_and_not(fc);
    case Boundary::Either:
    case Boundary::Undeclared: break;
  }
  return 0;
}

// The boundary grasps of the compared file (docs/external-methods.md §Boundary grasps): planar, the origin in the
// closed hull of the four wrenches but not FC, decided exactly; spatial, `complete`'s marginal certificates.
BitVec boundary_grasps(const ContactSet& cs, const Queries& qs, const Verdicts& oracle, const CompareOptions& opt,
                       CompareResult& r) {
  BitVec b(qs.count);
  if (r.domain == Domain::SpatialFrictional) {
    if (!r.oracle->certify)
      throw std::invalid_argument("a declared boundary convention in 3D needs the oracle complete (its marginal "
                                  "certificates tell boundary grasps apart)");
    for (std::uint64_t i = 0; i < qs.count; ++i)
      b.set(i, !oracle.fc.get(i) && !oracle.other.get(i) && oracle.stages[i] == "marginal");
  } else {
    if (!qs.all()) {
      std::vector<std::uint8_t> in(qs.count);
      parallel_for(qs.count, [&](std::size_t i) { in[i] = ex::planar_in_hull(cs, qs.at(i)) ? 1 : 0; }, 64);
      for (std::uint64_t i = 0; i < qs.count; ++i) b.set(i, in[i] == 1);
    } else {
      ProgressPrinter pp("boundary grasps", opt.progress);
      ex::planar_in_hull_all(cs, b, pp.hook());
    }
    for (std::size_t w = 0; w < b.words().size(); ++w) b.words()[w] &= ~oracle.fc.words()[w];
  }
  r.boundary_grasps = b.count();
  r.boundary_computed = true;
  return b;
}

// Counts of one method's verdicts against the oracle, and against the third reference. `boundary` (declared
// conventions only): the boundary grasps, left out of the false positives and judged apart.
void count(MethodResult& mr, const Verdicts& v, const Verdicts& oracle, const Truth* truth, bool is_oracle,
           const BitVec* boundary) {
  mr.fc = v.fc.count();
  mr.failed = v.other.count();
  mr.failed_fc = count_and(v.other, oracle.fc);
  mr.false_positive = count_and_not2(v.fc, oracle.fc, oracle.other);
  mr.false_negative = oracle.fc.count_and_not(v.fc);
  mr.fc_on_undecided = is_oracle ? 0 : count_and(v.fc, oracle.other);
  mr.rejected_not_fc = v.fc.size() - oracle.fc.count() - oracle.other.count() - mr.false_positive;
  if (boundary) {
    mr.boundary_declared = true;
    mr.boundary_grasps = boundary->count();
    mr.boundary_fc = count_and(v.fc, *boundary);
    mr.false_positive -= mr.boundary_fc;  // boundary grasps are never FC nor undecided for the oracle
    mr.rejected_not_fc -= mr.boundary_grasps - mr.boundary_fc;
    mr.boundary_faults = boundary_faults(*mr.method, v.fc, *boundary);
  }
  if (!truth) return;
  mr.geo_false_positive = count_and_not2(v.fc, truth->v.fc, truth->v.other);
  mr.geo_false_negative = truth->v.fc.count_and_not(v.fc);
  mr.geo_boundary_fc = count_and(v.fc, truth->boundary);
}

// The exact verdicts on a method's rounded wrenches (cached: methods that round alike share them).
const BitVec& float_wrench_reference(const Method& m, const ContactSet& cs, const Queries& qs, const CompareOptions& opt,
                                     std::map<std::vector<double>, BitVec>& cache, StageNotes& notes) {
  const auto wr = m.rounded_wrenches(cs);
  std::vector<double> key;
  for (const auto& w : wr) key.insert(key.end(), {w.fx, w.fy, w.t});
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  BitVec b(qs.count);
  const auto exprs = given_wrench_exprs(wr);
  if (qs.sharded()) {
    ProgressPrinter pp(m.name() + " (exact verdict on its float wrenches)", opt.progress);
    ex::planar_fc_exact_shard(exprs, qs.shard, b, pp.hook());
  } else if (!qs.all()) {
    for (std::uint64_t i = 0; i < qs.count; ++i) {
      const Quad q = qs.at(i);
      b.set(i, ex::planar_fc_exact_given(exprs[q[0]], exprs[q[1]], exprs[q[2]], exprs[q[3]]));
    }
  } else {
    ProgressPrinter pp(m.name() + " (exact verdict on its float wrenches)", opt.progress);
    ex::planar_fc_exact_all(exprs, b, pp.hook());
  }
  it = cache.emplace(std::move(key), std::move(b)).first;
  notes.note("exact on the float wrenches of " + m.name());
  return it->second;
}

// A filter's exact evaluation on every query: its disagreements with the float code and its own soundness.
void evaluate_exactly(MethodResult& mr, const Verdicts& v, const Verdicts& oracle, const ContactSet& cs,
                      const Queries& qs, const CompareOptions& opt) {
  const Method& m = *mr.method;
  ExactEvaluation& e = mr.exact;
  e.present = true;
  ProgressPrinter pp(m.name() + " (evaluated exactly)", opt.progress);
  const Stopwatch sw;
  std::vector<std::uint8_t> ex(qs.count);
  const StageCounts stages0 = stage_tally().read();
  parallel_for(qs.count, [&](std::size_t i) { ex[i] = m.exactly(cs, qs.at(i)) ? 1 : 0; }, 1);
  pp.hook()(qs.count, qs.count);
  e.stages = stage_delta(stages0, stage_tally().read());
  e.seconds = sw.seconds();
  for (std::uint64_t i = 0; i < qs.count; ++i) {
    const bool pass = v.fc.get(i), epass = ex[i] == 1;
    if (pass != epass) ++e.float_vs_exact;
    if (oracle.other.get(i)) continue;
    if (oracle.fc.get(i) && !epass) {
      ++e.soundness_violations;
      if (m.explain_exactly) ++e.violations_by_branch[m.explain_exactly(cs, qs.at(i))];
    }
    if (!oracle.fc.get(i) && !epass) ++e.rejected_not_fc;
  }
}

// The first boundary faults of a method with a declared convention, lexicographic.
void boundary_examples(MethodResult& mr, const Verdicts& v, const BitVec& boundary, const Queries& qs,
                       const CompareOptions& opt) {
  const Boundary b = mr.method->info.boundary;
  Smallest ex(opt.max_examples);
  QueryWalker walk(qs);
  for (std::size_t wi = 0; wi < boundary.words().size(); ++wi) {
    std::uint64_t x = boundary.words()[wi] & (b == Boundary::NotFC ? v.fc.words()[wi] : ~v.fc.words()[wi]);
    for (; x; x &= x - 1) {
      const std::uint64_t idx = wi * 64 + static_cast<unsigned>(__builtin_ctzll(x));
      if (idx < qs.count) ex.offer(walk.at(idx), false);
    }
  }
  for (const auto& e : ex.items) mr.boundary_examples.push_back(e.first);
}

// The faults of one method, in query order: attribution, branches, examples.
void walk_faults(MethodResult& mr, const Verdicts& v, const Verdicts& oracle, const BitVec* fw, const ContactSet& cs,
                 const Queries& qs, const CompareOptions& opt, const BitVec* boundary) {
  const Method& m = *mr.method;
  const bool filter = m.filter(), sufficient = m.info.contract == Contract::Sufficient;
  const bool per_quad_exact = !qs.whole_set() && m.exactly;  // explicit quadruples of a large set: no O(n⁴) run
  BitVec exactly;  // indexed like the queries
  const bool faults = mr.false_positive + mr.false_negative > 0;
  if (mr.attributed && faults && !per_quad_exact && ((qs.all() && m.exactly_all) || (qs.sharded() && m.exactly_shard))) {
    exactly = BitVec(qs.count);
    ProgressPrinter pp(m.name() + " (evaluated exactly)", opt.progress);
    if (qs.all()) m.exactly_all(cs, exactly, pp.hook());
    else m.exactly_shard(cs, qs.shard, exactly, pp.hook());
  }
  Smallest ex(opt.max_examples);  // (quadruple, the oracle's verdict)
  if (opt.per_contact) mr.fp_per_contact.assign(cs.size(), 0), mr.fn_per_contact.assign(cs.size(), 0);
  const auto &a = v.fc.words(), &o = oracle.fc.words(), &u = oracle.other.words();
  QueryWalker walk(qs);
  for (std::size_t wi = 0; wi < a.size(); ++wi) {
    std::uint64_t x = (a[wi] ^ o[wi]) & ~u[wi];
    if (boundary) x &= ~boundary->words()[wi];  // judged apart (boundary_examples)
    if (filter) x &= ~a[wi];       // a filter's passes of not-FC grasps are its job, not faults
    if (sufficient) x &= a[wi];    // a sufficient test's rejections of FC grasps likewise
    while (x) {
      const std::uint64_t idx = wi * 64 + static_cast<unsigned>(__builtin_ctzll(x));
      x &= x - 1;
      const Quad q = walk.at(idx);
      const bool said = v.fc.get(idx), truth = oracle.fc.get(idx);
      ex.offer(q, truth);
      if (opt.per_contact)
        for (std::uint32_t c : q) ++(said ? mr.fp_per_contact : mr.fn_per_contact)[c];
      if (filter && m.explain && !said) ++mr.violations_by_branch[m.explain(cs, q)];
      if (!mr.attributed) continue;
      Attribution& at = said ? mr.fp_attr : mr.fn_attr;
      const bool has_exact = per_quad_exact || exactly.size() || m.exactly;
      const bool exact_eval = !has_exact ? truth : exactly.size() ? exactly.get(idx) : m.exactly(cs, q);
      if (exact_eval != truth) ++at.algorithmic;
      else if (fw && fw->get(idx) != truth) ++at.input;
      else ++at.rounding;
    }
  }
  for (const auto& [q, truth] : ex.items) mr.examples.push_back(q), mr.example_truth.push_back(truth);
  if (boundary && mr.boundary_faults) boundary_examples(mr, v, *boundary, qs, opt);
}

// A method's verdicts; with opt.claim_certificates and a method that certifies its claims, the certificate of each
// claim of FC goes to DIR/NAME.json (docs/formats.md §Certificates), or to DIR/NAME.refuted.json where the oracle
// says not FC; mr.claim_certificates and mr.refuted_certificates name them.
Verdicts method_verdicts(const Method& m, const ContactSet& cs, const Queries& qs, const CompareOptions& opt,
                         const Verdicts& oracle, MethodResult& mr) {
  if (opt.claim_certificates.empty() || !m.certify_claims) return verdicts(m, cs, qs, opt, &mr.seconds);
  std::filesystem::create_directories(opt.claim_certificates);
  const std::filesystem::path dir(opt.claim_certificates);
  mr.claim_certificates = (dir / (m.name() + ".json")).string();
  mr.refuted_certificates = (dir / (m.name() + ".refuted.json")).string();
  std::ofstream out(mr.claim_certificates, std::ios::binary), ref(mr.refuted_certificates, std::ios::binary);
  if (!out || !ref) throw std::runtime_error("cannot write " + (out ? mr.refuted_certificates : mr.claim_certificates));
  out << certificate_file_head(cs);
  ref << certificate_file_head(cs);
  CertSink sink{&out, &ref, &oracle};
  Verdicts v = verdicts(m, cs, qs, opt, &mr.seconds, &sink);
  out << certificate_file_tail();
  ref << certificate_file_tail();
  if (!out || !ref) throw std::runtime_error("cannot write " + (out ? mr.refuted_certificates : mr.claim_certificates));
  return v;
}

// One method, start to end.
MethodResult judge(const Method& m, const ContactSet& cs, const Queries& qs, const Verdicts& oracle,
                   const Truth* truth, const BitVec* boundary, const CompareOptions& opt, CompareResult& r,
                   StageNotes& notes, std::map<std::vector<double>, BitVec>& fw_cache) {
  MethodResult mr;
  mr.method = &m;
  notes.reset();
  const bool is_oracle = &m == r.oracle;
  const Verdicts v = is_oracle ? oracle : method_verdicts(m, cs, qs, opt, oracle, mr);
  if (is_oracle) mr.seconds = r.oracle_seconds;
  else if (m.info.tier != Tier::Float) notes.note(m.name());
  const BitVec* bd = m.info.boundary != Boundary::Undeclared ? boundary : nullptr;
  count(mr, v, oracle, truth, is_oracle, bd);
  mr.attributed = m.info.tier == Tier::Float && (!m.filter() || opt.attribute_filters);
  const BitVec* fw = nullptr;
  if (m.rounded_wrenches && mr.attributed && m.rounded_wrenches(cs).size() == cs.size()) {
    fw = &float_wrench_reference(m, cs, qs, opt, fw_cache, notes);
    mr.float_wrench = true;
    mr.fw_fc = fw->count();
    mr.fw_false_positive = v.fc.count_and_not(*fw);
    mr.fw_false_negative = fw->count_and_not(v.fc);
  }
  if (m.filter() && m.exactly && opt.filters_exactly_everywhere) evaluate_exactly(mr, v, oracle, cs, qs, opt);
  walk_faults(mr, v, oracle, fw, cs, qs, opt, bd);
  notes.reset();  // attribution's exact evaluations are not a judge's run: not tallied
  if (opt.keep_verdicts) mr.verdict_fc = v.fc, mr.verdict_failed = v.other;
  return mr;
}

}  // namespace

// One comparison: every query (all, a sample, explicit ones, or one shard of them).
CompareResult compare_one(const ContactSet& cs, const std::vector<std::string>& names, const CompareOptions& opt) {
  CompareResult r;
  r.domain = cs.dim == 3 ? Domain::SpatialFrictional : Domain::PlanarFrictionless;
  r.file = cs.file;
  r.object = cs.object;
  r.dim = cs.dim;
  r.mu = cs.mu;
  r.n = cs.size();
  const std::vector<const Method*> ms = resolve(cs, names, opt, r);
  std::vector<Quad> list;
  const LexRanker lex(static_cast<std::uint32_t>(cs.size()));
  const Queries qs = choose_queries(cs, opt, r, list, lex);
  if (qs.whole_set()) check_memory(cs, ms, opt, qs.count);
  StageNotes notes{r};
  const Verdicts oracle = run_oracle(cs, qs, opt, r);
  notes.note(r.oracle->name());
  if (opt.check_oracles && r.domain == Domain::PlanarFrictionless) {
    OracleCheckOptions co = opt.check;
    co.progress = opt.progress;
    // without a sample, the judge `exact` answered through its sign table (its whole-set run)
    r.check = qs.sharded() ? check_planar_oracles_shard(cs, qs, oracle.fc, r.oracle->name(), co,
                                                        r.oracle == &judge_of(r.domain))
                           : check_planar_oracles(cs, qs.list, oracle.fc, r.oracle->name(), co,
                                                  qs.all() && r.oracle == &judge_of(r.domain));
    r.checked = true;
    notes.note("oracle check");
  }
  Truth truth;
  if (opt.geometry) truth = geometry_reference(cs, qs, oracle, opt, r, notes);
  if (opt.check_oracles && r.domain == Domain::SpatialFrictional && r.oracle->certify) {
    std::vector<Verdict> tv(qs.count);
    for (std::uint64_t i = 0; i < qs.count; ++i)
      tv[i] = oracle.fc.get(i) ? Verdict::FC : oracle.other.get(i) ? Verdict::Undecided : Verdict::NotFC;
    r.spatial_check = check_spatial_oracles(cs, list, tv, opt.check_budget, opt.progress);
    r.checked = true;
  }
  BitVec boundary;
  if (std::any_of(ms.begin(), ms.end(), [](const Method* m) { return m->info.boundary != Boundary::Undeclared; })) {
    boundary = boundary_grasps(cs, qs, oracle, opt, r);
    notes.reset();
  }
  std::map<std::vector<double>, BitVec> fw_cache;  // exact verdicts on a given set of float wrenches
  for (const Method* m : ms)
    r.methods.push_back(
        judge(*m, cs, qs, oracle, opt.geometry ? &truth : nullptr, &boundary, opt, r, notes, fw_cache));
  if (opt.keep_verdicts && !qs.all()) r.query_list = list;
  return r;
}

namespace {

template <class T>
void add_map(std::map<std::string, T>& a, const std::map<std::string, T>& b) {
  for (const auto& [k, v] : b) a[k] += v;
}
void add_stages(StageCounts& a, const StageCounts& b) {
  a.interval += b.interval, a.error_free += b.error_free, a.mpzf += b.mpzf;
  a.gmp += b.gmp, a.core += b.core, a.undecided += b.undecided;
}
void add_attr(Attribution& a, const Attribution& b) { a.input += b.input, a.rounding += b.rounding, a.algorithmic += b.algorithmic; }
void add_counts(std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
}
template <class T>
void append_first(std::vector<T>& a, const std::vector<T>& b, std::size_t k) {
  for (std::size_t i = 0; i < b.size() && a.size() < k; ++i) a.push_back(b[i]);
}

void merge_method(MethodResult& a, const MethodResult& b, std::size_t max_examples) {
  a.fc += b.fc, a.failed += b.failed, a.failed_fc += b.failed_fc;
  a.false_positive += b.false_positive, a.false_negative += b.false_negative;
  a.fc_on_undecided += b.fc_on_undecided, a.rejected_not_fc += b.rejected_not_fc;
  a.seconds += b.seconds;
  a.attributed = a.attributed || b.attributed;
  add_attr(a.fp_attr, b.fp_attr);
  add_attr(a.fn_attr, b.fn_attr);
  a.float_wrench = a.float_wrench || b.float_wrench;
  a.fw_fc += b.fw_fc, a.fw_false_positive += b.fw_false_positive, a.fw_false_negative += b.fw_false_negative;
  add_map(a.violations_by_branch, b.violations_by_branch);
  ExactEvaluation& e = a.exact;
  e.present = e.present || b.exact.present;
  e.seconds += b.exact.seconds;
  e.float_vs_exact += b.exact.float_vs_exact, e.soundness_violations += b.exact.soundness_violations;
  e.rejected_not_fc += b.exact.rejected_not_fc;
  add_stages(e.stages, b.exact.stages);
  add_map(e.violations_by_branch, b.exact.violations_by_branch);
  // examples: the lexicographically first; every quadruple of b comes after every one of a
  const std::size_t had = a.examples.size();
  append_first(a.examples, b.examples, max_examples);
  for (std::size_t i = 0; had + i < a.examples.size(); ++i) a.example_truth.push_back(b.example_truth[i]);
  a.geo_false_positive += b.geo_false_positive, a.geo_false_negative += b.geo_false_negative;
  a.geo_boundary_fc += b.geo_boundary_fc;
  a.boundary_declared = a.boundary_declared || b.boundary_declared;
  a.boundary_grasps += b.boundary_grasps, a.boundary_fc += b.boundary_fc, a.boundary_faults += b.boundary_faults;
  append_first(a.boundary_examples, b.boundary_examples, max_examples);
  add_counts(a.fp_per_contact, b.fp_per_contact);
  add_counts(a.fn_per_contact, b.fn_per_contact);
}

// The chunks of a bulk planar compare (docs/sharding.md §Chunks): how many quadruples one chunk holds so that its
// verdict vectors, times the chunks decided at once, and the lexicographic sign table fit --max-memory.
std::uint64_t chunk_quads(const ContactSet& cs, std::uint64_t vectors, unsigned tables, unsigned workers,
                          const CompareOptions& opt) {
  if (opt.chunk_quads) return opt.chunk_quads;
  // besides the vectors and the tables: the FINDINTS engines (pencils, ranks and Gram bounds, 21 n² bytes each; a
  // few live and up to four pooled) and the rest of the process, so that the resident set stays within the limit
  const std::uint64_t n = cs.size();
  const std::uint64_t limit = memory_limit();
  const std::uint64_t table = tables * binom(n, 3) + 8 * 21 * n * n + std::min<std::uint64_t>(limit / 8, 256 << 20);
  const std::uint64_t per = limit > table ? (limit - table) / (vectors * workers) : 0;
  const std::uint64_t quads = std::min<std::uint64_t>(std::uint64_t{1} << 31, per * 8);
  if (quads < (std::uint64_t{1} << 20))
    refuse_memory(cs, quad_count(cs.size()), "a chunk of 2^20 of them with the sign table takes",
                  vectors * workers * verdict_bytes(std::uint64_t{1} << 20) + table);
  return quads;
}

// Chunks may run side by side when every method is fcv's own planar code (no subprocess, no plugin, no filter
// with per-query stage tallies).
bool chunks_side_by_side(const std::vector<const Method*>& ms) {
  for (const Method* m : ms)
    if (!m || m->filter() || m->info.has_tag("external") || m->info.has_tag("python") || m->info.has_tag("peer") ||
        m->info.has_tag("hull-peer"))
      return false;
  return true;
}

// A bulk planar compare in chunks: the shard opt.shard (or the whole set) cut into S sub-shards of the shard
// order (shard K of N is the union of shards K·S … K·S + S − 1 of N·S), each compared alone, merged in order.
CompareResult compare_chunked(const ContactSet& cs, const std::vector<std::string>& names, const CompareOptions& opt,
                              std::uint64_t vectors, bool side_by_side) {
  if (opt.keep_verdicts || opt.keep_oracle)
    throw std::invalid_argument("per-grasp outputs (--verdicts) keep every quadruple's verdict; they do not fit "
                                "--max-memory " + size_text(memory_limit()) + " here, or this run is sharded");
  // the kernel checker runs on each chunk (harness/oracle_check.hpp check_planar_oracles_shard): two more vectors,
  // and the chunks one after another (its per-quadruple paths use the cores themselves)
  if (opt.check_oracles) vectors += 2, side_by_side = false;
  const auto n = static_cast<std::uint32_t>(cs.size());
  const unsigned workers = side_by_side ? std::max(1u, threads()) : 1u;
  const ShardSpan span = shard_span(n, opt.shard);
  // the lexicographic sign tables the chunks share (the cache of exact/planar_fc_memo keeps two): the judge
  // `exact`'s, the float-wrench references', the naive variants' exact evaluation (an exactly_shard that is not an
  // enumeration); none when the table would not fit and the O(n²) pencils serve instead (§Count mode)
  unsigned tables = 0;
  for (const auto& name : names) {
    const Method* m = find_method(name);
    tables += m && m->rounded_wrenches ? 1 : 0;
    tables += m && m->decide_shard && m->info.tier != Tier::Float ? 1 : 0;
    tables += m && m->exactly_shard && !m->enumerate ? 1 : 0;
  }
  const Method* oracle = find_method(opt.oracle.empty() ? judge_of(Domain::PlanarFrictionless).name() : opt.oracle);
  tables += oracle && oracle->decide_shard ? 1 : 0;
  if (!ex::lex_table_fits(n)) tables = 0;
  const std::uint64_t per = chunk_quads(cs, vectors, std::min(tables, 2u), workers, opt);
  std::uint64_t S = (span.count + per - 1) / std::max<std::uint64_t>(per, 1);
  if (span.count >= (std::uint64_t{workers} << 24)) S = std::max<std::uint64_t>(S, workers);  // worth the cores
  if (opt.shard.all()) S = std::max<std::uint64_t>(S, 2);  // the sub-shards must be shards (count > 1)
  S = std::max<std::uint64_t>(S, 1);
  if (S * opt.shard.count > 0xffffffffULL) throw std::invalid_argument("too many shards");
  std::vector<CompareResult> parts(S);
  ProgressPrinter pp("compare, " + std::to_string(S) + " chunks", opt.progress);
  std::atomic<std::uint64_t> next{0}, done{0};
  std::mutex mu;
  std::exception_ptr failure;
  auto work = [&] {
    for (std::uint64_t s; (s = next.fetch_add(1)) < S;) {
      try {
        CompareOptions o = opt;
        o.shard = Shard{static_cast<std::uint32_t>(opt.shard.k * S + s), static_cast<std::uint32_t>(opt.shard.count * S)};
        o.progress = false;
        parts[s] = compare_one(cs, names, o);
        const std::uint64_t d = done.fetch_add(parts[s].queries) + parts[s].queries;
        std::lock_guard<std::mutex> lock(mu);
        pp.hook()(d, span.count);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        next = S;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  CompareResult r = std::move(parts[0]);
  for (std::uint64_t s = 1; s < S; ++s) merge_compare(r, parts[s], opt.max_examples);
  r.shard = opt.shard;
  r.stages.clear();  // (one chunk's own tallies too: docs/sharding.md §What a merge keeps)
  return r;
}

}  // namespace

void merge_compare(CompareResult& a, const CompareResult& b, std::size_t max_examples) {
  if (a.methods.size() != b.methods.size() || a.oracle != b.oracle || a.n != b.n)
    throw std::invalid_argument("merge: the two results compare different methods, oracles or contact sets");
  a.queries += b.queries;
  a.oracle_fc += b.oracle_fc, a.oracle_not_fc += b.oracle_not_fc, a.oracle_undecided += b.oracle_undecided;
  a.oracle_seconds += b.oracle_seconds;
  add_map(a.certificate_stages, b.certificate_stages);
  for (std::size_t i = 0; i < a.methods.size(); ++i) merge_method(a.methods[i], b.methods[i], max_examples);
  a.boundary_grasps += b.boundary_grasps;
  a.boundary_computed = a.boundary_computed || b.boundary_computed;
  if (a.checked && b.checked) merge_check(a.check, b.check, OracleCheckOptions{}.max_bugs);
  GeometryReference &g = a.geometry;
  const GeometryReference& h = b.geometry;
  g.fc += h.fc, g.boundary += h.boundary, g.undecided += h.undecided;
  g.input_false_positive += h.input_false_positive, g.input_false_negative += h.input_false_negative;
  g.seconds += h.seconds;
  a.stages.clear();  // the work of each part, not of the whole (docs/sharding.md §What a merge keeps)
}

CompareResult compare(const ContactSet& cs, const std::vector<std::string>& names, const CompareOptions& opt) {
  const bool bulk_planar = cs.dim != 3 && !opt.quads && !opt.sample;
  if (!bulk_planar) {
    if (cs.dim == 3 && opt.check_oracles && !opt.shard.all())
      throw std::invalid_argument("the spatial kernel checker runs on unsharded compares (its sample of the oracle's "
                                  "FC grasps is the whole set's)");
    CompareResult r = compare_one(cs, names, opt);
    r.shard = opt.shard;
    if (!opt.shard.all()) r.stages.clear();
    return r;
  }
  std::vector<const Method*> ms;
  for (const auto& n : names) ms.push_back(find_method(n));
  const std::uint64_t vectors = peak_vectors(ms, opt);
  const bool fits = vectors * verdict_bytes(quad_count(cs.size())) <= memory_limit();
  if (fits && opt.shard.all() && !opt.chunk_quads) return compare_one(cs, names, opt);
  ms.push_back(find_method(opt.oracle.empty() ? judge_of(Domain::PlanarFrictionless).name() : opt.oracle));
  return compare_chunked(cs, names, opt, vectors, chunks_side_by_side(ms));
}

}  // namespace fcv
