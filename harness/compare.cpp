// harness/compare.cpp — see compare.hpp.
#include "harness/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "exact/planar_boundary.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/progress.hpp"
#include "model/sample.hpp"
#include "model/wrench.hpp"

namespace fcv {

namespace {
constexpr std::uint64_t kMaxQueries = 4000000000ULL;  // 500 MB per verdict vector

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string pct(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5f", x * 100.0);
  return b;
}
}  // namespace

Quad quad_unrank(std::uint64_t r) {
  Quad q{};
  for (int m = 4; m >= 1; --m) {
    std::uint64_t x = static_cast<std::uint64_t>(m) - 1;
    // largest x with C(x, m) <= r
    std::uint64_t lo = x, hi = x + 1;
    while (binom(hi, static_cast<unsigned>(m)) <= r) hi *= 2;
    while (hi - lo > 1) {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      if (binom(mid, static_cast<unsigned>(m)) <= r) lo = mid;
      else hi = mid;
    }
    q[static_cast<std::size_t>(m - 1)] = static_cast<std::uint32_t>(lo);
    r -= binom(lo, static_cast<unsigned>(m));
  }
  return q;
}

std::uint64_t run_method_check(const Method& m, const ContactSet& cs, bool all_quadruples) {
  if (!m.is_available()) throw std::invalid_argument("method '" + m.name + "' is not available: " + m.why_unavailable);
  if (m.input == "planar-frictionless-4" && (cs.dim != 2 || cs.mu != 0.0))
    throw std::invalid_argument("method '" + m.name + "' takes planar frictionless contacts (dim 2, mu 0)");
  if (m.spatial() && cs.dim != 3)
    throw std::invalid_argument("method '" + m.name + "' takes spatial contacts (dim 3)");
  const std::uint64_t q = quad_count(cs.size());
  if (!all_quadruples) return q;
  if (q > kMaxQueries)
    throw std::invalid_argument(std::to_string(cs.size()) + " contacts give " + std::to_string(q) +
                                " quadruples; an all-quadruple run takes at most " + std::to_string(kMaxQueries));
  return q;
}

BitVec run_method(const Method& m, const ContactSet& cs, bool progress, double* seconds) {
  const std::uint64_t q = run_method_check(m, cs);
  if (!m.run_all) throw std::invalid_argument("method '" + m.name + "' has no whole-set run");
  BitVec out(q);
  ProgressPrinter pp(m.name, progress);
  const double t0 = now_s();
  m.run_all(cs, out, pp.hook());
  if (seconds) *seconds = now_s() - t0;
  return out;
}

std::vector<Quad> sample_quads(std::uint32_t n, std::uint64_t k, std::uint64_t seed) {
  const std::uint64_t total = quad_count(n);
  std::vector<Quad> out;
  if (k >= total) {
    for (std::uint64_t r = 0; r < total; ++r) out.push_back(quad_unrank(r));
  } else {
    SplitMix64 rng(seed);
    std::set<Quad> seen;
    while (seen.size() < k) seen.insert(random_quad(rng, n));
    out.assign(seen.begin(), seen.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// Queries: every quadruple (index = colex rank) or a sample (index = position in the sample).
struct Queries {
  const std::vector<Quad>* sample = nullptr;
  std::uint64_t count = 0;
  Quad at(std::uint64_t i) const { return sample ? (*sample)[i] : quad_unrank(i); }
};

// Verdicts of a method on the queries; hull-based methods also count their failures against the oracle.
BitVec verdicts(const Method& m, const ContactSet& cs, const Queries& qs, const BitVec* truth, bool progress,
                MethodResult* mr, double* seconds) {
  if (!qs.sample && !m.hull_based()) return run_method(m, cs, progress, seconds);
  run_method_check(m, cs, !qs.sample);
  ProgressPrinter pp(m.name, progress);
  const double t0 = now_s();
  BitVec v;
  v = BitVec(qs.count);
  auto note = [&](std::uint64_t i, std::uint8_t st) {
    v.set(i, st == 1);
    if (mr && st == 2) {
      ++mr->hull_failed;
      if (truth && truth->get(i)) ++mr->hull_failed_fc;
    }
  };
  if (m.status_batch) {
    std::vector<Quad> batch;
    std::vector<std::uint8_t> st;
    std::uint64_t i0 = 0;
    const std::uint64_t chunk = 200000;
    while (i0 < qs.count) {
      const std::uint64_t i1 = std::min(qs.count, i0 + chunk);
      batch.clear();
      for (std::uint64_t i = i0; i < i1; ++i) batch.push_back(qs.at(i));
      m.status_batch(cs, batch, st);
      for (std::uint64_t i = i0; i < i1; ++i) note(i, st[i - i0]);
      pp.hook()(i1, qs.count);
      i0 = i1;
    }
  } else if (m.status) {
    for (std::uint64_t i = 0; i < qs.count; ++i) {
      note(i, m.status(cs, qs.at(i)));
      if ((i & 0xffff) == 0) pp.hook()(i, qs.count);
    }
  } else {
    for (std::uint64_t i = 0; i < qs.count; ++i) v.set(i, m.decide(cs, qs.at(i)));
  }
  if (seconds) *seconds = now_s() - t0;
  return v;
}

}  // namespace

CompareResult compare(const ContactSet& cs, const std::vector<std::string>& names, const CompareOptions& opt) {
  CompareResult r;
  r.file = cs.file;
  r.object = cs.object;
  r.dim = cs.dim;
  r.mu = cs.mu;
  r.n = cs.size();
  r.oracle = find_method(opt.oracle);
  if (!r.oracle) throw std::invalid_argument("unknown oracle '" + opt.oracle + "'");
  if (r.oracle->tier == Tier::Float)
    throw std::invalid_argument("--oracle takes a method of tier exact or oracle; '" + opt.oracle + "' is a float method");
  std::vector<const Method*> ms;
  for (const auto& n : names) {
    const Method* m = find_method(n);
    if (!m) throw std::invalid_argument("unknown method '" + n + "' (fcv methods lists them)");
    if (!m->is_available()) throw std::invalid_argument("method '" + n + "' is not available: " + m->why_unavailable);
    ms.push_back(m);
  }
  std::vector<Quad> sample;
  Queries qs;
  if (opt.quads) {
    run_method_check(*r.oracle, cs, false);  // input kind
    sample = *opt.quads;
    qs.sample = &sample;
    qs.count = sample.size();
    r.sampled = true;
    r.seed = 0;
  } else if (opt.sample) {
    run_method_check(*r.oracle, cs, false);  // input kind
    sample = sample_quads(static_cast<std::uint32_t>(cs.size()), opt.sample, opt.seed);
    qs.sample = &sample;
    qs.count = sample.size();
    r.sampled = true;
    r.seed = opt.seed;
  } else {
    qs.count = quad_count(cs.size());
  }
  r.queries = qs.count;
  StageCounts st0 = stage_tally().read();
  auto note_stages = [&](const std::string& name) {
    const StageCounts now = stage_tally().read(), d = stage_delta(st0, now);
    if (d.total()) r.stages.emplace_back(name, d);
    st0 = now;
  };
  const BitVec oracle = verdicts(*r.oracle, cs, qs, nullptr, opt.progress, nullptr, &r.oracle_seconds);
  r.oracle_fc = oracle.count();
  note_stages(r.oracle->name);
  if (opt.check_oracles) {
    OracleCheckOptions co = opt.check;
    co.progress = opt.progress;
    // without a sample, the judge `exact` answered through its sign table (verdicts() → run_all)
    r.check = check_planar_oracles(cs, qs.sample, oracle, r.oracle->name, co, !qs.sample && r.oracle->name == "exact");
    r.checked = true;
    note_stages("oracle check");
  }

  // The third reference: the oracle on the object's exact geometry, and its boundary grasps.
  BitVec truth, hull;
  if (opt.geometry) {
    const ContactSet& g = *opt.geometry;
    GeometryReference& gr = r.geometry;
    gr = open_geometry_reference(cs, g);
    const double t0 = now_s();
    bool same = true;
    for (std::size_t i = 0; i < cs.size() && same; ++i)
      same = cs.contacts[i].p == g.contacts[i].p && cs.contacts[i].n == g.contacts[i].n;
    truth = same ? oracle : verdicts(*r.oracle, g, qs, nullptr, opt.progress, nullptr, nullptr);
    if (!same) note_stages(r.oracle->name + " on the exact geometry");
    hull = BitVec(qs.count);
    if (qs.sample) {
      for (std::uint64_t i = 0; i < qs.count; ++i) hull.set(i, ex::planar_in_hull(g, qs.at(i)));
    } else {
      ProgressPrinter pp("boundary grasps of the exact geometry", opt.progress);
      ex::planar_in_hull_all(g, hull, pp.hook());
    }
    note_stages("boundary grasps of the exact geometry");
    gr.fc = truth.count();
    gr.boundary = hull.count_and_not(truth);
    gr.input_false_positive = oracle.count_and_not(truth);
    gr.input_false_negative = truth.count_and_not(oracle);
    gr.seconds = now_s() - t0;
  }

  std::map<std::vector<double>, BitVec> fw_cache;  // exact verdicts on a given set of float wrenches
  for (const Method* m : ms) {
    MethodResult mr;
    mr.method = m;
    mr.hull_based = m->hull_based();
    st0 = stage_tally().read();
    const BitVec v = m == r.oracle ? oracle : verdicts(*m, cs, qs, &oracle, opt.progress, &mr, &mr.seconds);
    if (m == r.oracle) mr.seconds = r.oracle_seconds;
    else if (m->tier != Tier::Float) note_stages(m->name);
    mr.fc = v.count();
    mr.false_positive = v.count_and_not(oracle);
    mr.false_negative = oracle.count_and_not(v);
    if (opt.geometry) {
      mr.geo_false_positive = v.count_and_not(truth);
      mr.geo_false_negative = truth.count_and_not(v);
      const auto &vw = v.words(), &tw = truth.words(), &hw = hull.words();
      for (std::size_t i = 0; i < vw.size(); ++i)
        mr.geo_boundary_fc += static_cast<std::uint64_t>(__builtin_popcountll(vw[i] & hw[i] & ~tw[i]));
    }

    const BitVec* fw = nullptr;
    if (m->float_ops) {
      mr.attributed = true;
      const auto wr = m->float_ops->wrenches(cs);
      std::vector<double> key;
      for (const auto& w : wr) key.insert(key.end(), {w.fx, w.fy, w.t});
      auto it = fw_cache.find(key);
      if (it == fw_cache.end()) {
        BitVec b(r.queries);
        const auto exprs = given_wrench_exprs(wr);
        if (qs.sample) {
          for (std::uint64_t i = 0; i < qs.count; ++i) {
            const Quad q = qs.at(i);
            b.set(i, ex::planar_fc_exact_given(exprs[q[0]], exprs[q[1]], exprs[q[2]], exprs[q[3]]));
          }
        } else {
          ProgressPrinter pp(m->name + " (exact verdict on its float wrenches)", opt.progress);
          ex::planar_fc_exact_all(exprs, b, pp.hook());
        }
        it = fw_cache.emplace(std::move(key), std::move(b)).first;
        note_stages("exact on the float wrenches of " + m->name);
      }
      fw = &it->second;
      mr.fw_fc = fw->count();
      mr.fw_false_positive = v.count_and_not(*fw);
      mr.fw_false_negative = fw->count_and_not(v);
    }
    // The same algorithm evaluated exactly, for enumerators: one whole-set run (indexed by colex rank).
    BitVec exactly;
    const bool per_quad_exact = qs.sample && m->exact_eval;  // explicit quadruples of a large set: no O(n⁴) run
    if (m->exactly_all && mr.attributed && !per_quad_exact) {
      exactly = BitVec(quad_count(cs.size()));
      ProgressPrinter pp(m->name + " (evaluated exactly)", opt.progress);
      m->exactly_all(cs, exactly, pp.hook());
    }
    // Walk the faults: attribution and examples.
    const auto& a = v.words();
    const auto& o = oracle.words();
    std::vector<Quad> ex;
    st0 = stage_tally().read();  // attribution's exact evaluations are not a judge's run: not tallied
    for (std::size_t wi = 0; wi < a.size(); ++wi) {
      std::uint64_t x = a[wi] ^ o[wi];
      while (x) {
        const unsigned b = static_cast<unsigned>(__builtin_ctzll(x));
        x &= x - 1;
        const std::uint64_t idx = wi * 64 + b;
        const Quad q = qs.at(idx);
        const bool said = v.get(idx), truth = oracle.get(idx);
        if (ex.size() < 1000) ex.push_back(q);
        if (!mr.attributed) continue;
        Attribution& at = said ? mr.fp_attr : mr.fn_attr;
        const bool exact_eval = per_quad_exact    ? m->exact_eval(cs, q)
                                : m->exactly_all ? exactly.get(quad_rank(q))
                                                 : m->float_ops->decide_exactly(cs, q);
        if (exact_eval != truth) ++at.algorithmic;
        else if (fw->get(idx) != truth) ++at.input;
        else ++at.rounding;
      }
    }
    std::sort(ex.begin(), ex.end());
    if (ex.size() > opt.max_examples) ex.resize(opt.max_examples);
    mr.examples = ex;
    r.methods.push_back(std::move(mr));
  }
  return r;
}

void json_quads(Json& j, const std::vector<Quad>& qs) {
  j.begin_array();
  for (const auto& q : qs) {
    j.begin_array();
    for (auto i : q) j.value(static_cast<std::uint64_t>(i));
    j.end_array();
  }
  j.end_array();
}

void compare_json_head(Json& j, const CompareHead& h) {
  j.key("input");
  j.begin_object();
  j.field("file", h.file);
  j.field("object", h.object);
  j.field("dim", h.dim);
  j.field("n", h.n);
  j.field("mu", h.mu);
  j.end_object();
  j.field("queries", h.queries);
  if (h.sampled) {
    j.key("sample");
    j.begin_object();
    j.field("count", h.queries);
    j.field("seed", h.seed);
    j.end_object();
  }
  j.field("oracle", h.oracle->name);
  j.field("oracle_fc", h.oracle_fc);
}

GeometryReference open_geometry_reference(const ContactSet& cs, const ContactSet& g) {
  if (g.dim != cs.dim || g.size() != cs.size() || g.mu != cs.mu)
    throw std::invalid_argument("the exact geometry " + g.file + " must have the dim, mu and count of " + cs.file +
                                " (contact i of one is contact i of the other)");
  GeometryReference gr;
  gr.present = true;
  gr.file = g.file;
  gr.object = g.object;
  return gr;
}

std::string geometry_reference_text(const GeometryReference& g, const std::string& file, std::uint64_t queries,
                                    const std::vector<GeometryRow>& rows) {
  std::string s;
  char b[768];
  std::snprintf(b, sizeof b,
                "exact geometry %s (object %s): %llu FC, %llu boundary grasps, %llu undecided; the oracle on %s "
                "against it: FP %llu, FN %llu (input faults: rounding of the file's data alone)\n",
                g.file.c_str(), g.object.c_str(), (unsigned long long)g.fc, (unsigned long long)g.boundary,
                (unsigned long long)g.undecided, file.c_str(), (unsigned long long)g.input_false_positive,
                (unsigned long long)g.input_false_negative);
  s += b;
  std::snprintf(b, sizeof b, "%-26s %12s %10s %10s %12s %14s\n", "vs exact geometry", "fc", "FP", "FN", "fault %",
                "boundary FP");
  s += b;
  for (const auto& m : rows) {
    std::snprintf(b, sizeof b, "%-26s %12llu %10llu %10llu %12s %14llu\n", m.name.c_str(), (unsigned long long)m.fc,
                  (unsigned long long)m.fp, (unsigned long long)m.fn,
                  pct(queries ? double(m.faults) / double(queries) : 0.0).c_str(), (unsigned long long)m.boundary_fc);
    s += b;
  }
  return s;
}

void geometry_reference_json(Json& j, const GeometryReference& g, std::uint64_t queries, bool with_timing) {
  j.key("geometry");
  j.begin_object();
  j.field("file", g.file);
  j.field("object", g.object);
  j.field("fc", g.fc);
  j.field("boundary", g.boundary);
  j.field("undecided", g.undecided);
  j.field("input_false_positive", g.input_false_positive);
  j.field("input_false_negative", g.input_false_negative);
  j.field("input_fault_ratio",
          queries ? static_cast<double>(g.input_false_positive + g.input_false_negative) / static_cast<double>(queries)
                  : 0.0);
  if (with_timing) j.field("seconds", g.seconds);
  j.end_object();
}

void geometry_method_json(Json& j, std::uint64_t fp, std::uint64_t fn, std::uint64_t faults, std::uint64_t queries,
                          std::uint64_t boundary_fc) {
  j.key("geometry_reference");
  j.begin_object();
  j.field("false_positive", fp);
  j.field("false_negative", fn);
  j.field("fault_ratio", queries ? static_cast<double>(faults) / static_cast<double>(queries) : 0.0);
  j.field("boundary_false_positive", boundary_fc);
  j.end_object();
}

void compare_json(Json& j, const CompareResult& r, bool with_timing) {
  j.begin_object();
  compare_json_head(j, {r.file, r.object, r.dim, r.n, r.mu, r.queries, r.sampled, r.seed, r.oracle, r.oracle_fc});
  if (with_timing) j.field("oracle_seconds", r.oracle_seconds);
  j.key("methods");
  j.begin_array();
  for (const auto& m : r.methods) {
    j.begin_object();
    j.field("name", m.method->name);
    j.field("tier", tier_name(m.method->tier));
    j.field("contract", contract_name(m.method->contract));
    j.field("source", m.method->source);
    j.field("fc", m.fc);
    j.field("false_positive", m.false_positive);
    j.field("false_negative", m.false_negative);
    j.field("fault_ratio", r.queries ? static_cast<double>(m.faults()) / static_cast<double>(r.queries) : 0.0);
    j.key("faults_per_fc");
    if (r.oracle_fc) j.value(static_cast<double>(m.faults()) / static_cast<double>(r.oracle_fc));
    else j.null();
    if (with_timing) j.field("seconds", m.seconds);
    else j.key("seconds"), j.null();
    j.field("hull_failed", m.hull_failed);
    if (m.hull_based) j.field("hull_failed_fc", m.hull_failed_fc);
    if (m.attributed) {
      j.key("attribution");
      j.begin_object();
      for (int s = 0; s < 2; ++s) {
        const Attribution& a = s == 0 ? m.fp_attr : m.fn_attr;
        j.key(s == 0 ? "false_positive" : "false_negative");
        j.begin_object();
        j.field("input", a.input);
        j.field("rounding", a.rounding);
        j.field("algorithmic", a.algorithmic);
        j.end_object();
      }
      j.end_object();
      j.key("float_wrench_reference");
      j.begin_object();
      j.field("fc", m.fw_fc);
      j.field("false_positive", m.fw_false_positive);
      j.field("false_negative", m.fw_false_negative);
      j.field("fault_ratio", r.queries ? static_cast<double>(m.fw_false_positive + m.fw_false_negative) /
                                             static_cast<double>(r.queries)
                                       : 0.0);
      j.end_object();
    }
    if (r.geometry.present)
      geometry_method_json(j, m.geo_false_positive, m.geo_false_negative, m.geo_faults(), r.queries, m.geo_boundary_fc);
    j.key("examples");
    json_quads(j, m.examples);
    j.end_object();
  }
  j.end_array();
  if (r.geometry.present) geometry_reference_json(j, r.geometry, r.queries, with_timing);
  if (r.checked) {
    j.key("oracle_check");
    oracle_check_json(j, r.check);
  }
  j.key("stages");
  j.begin_object();
  for (const auto& [name, c] : r.stages) {
    j.key(name);
    stages_json(j, c);
  }
  j.end_object();
  j.end_object();
}

void stages_json(Json& j, const StageCounts& c) {
  j.begin_object();
  j.field("interval", c.interval);
  j.field("error_free", c.error_free);
  j.field("mpzf", c.mpzf);
  j.field("gmp", c.gmp);
  j.field("core", c.core);
  j.field("undecided", c.undecided);
  j.end_object();
}

std::string compare_table(const CompareResult& r) {
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b, "%s: object %s, n = %llu, queries = %llu (%s), oracle %s: %llu FC\n", r.file.c_str(),
                r.object.c_str(), static_cast<unsigned long long>(r.n), static_cast<unsigned long long>(r.queries),
                r.sampled ? "a fixed-seed sample of distinct quadruples" : "all C(n,4) quadruples",
                r.oracle->name.c_str(), static_cast<unsigned long long>(r.oracle_fc));
  s += b;
  std::snprintf(b, sizeof b, "%-18s %-6s %-10s %12s %10s %10s %12s %9s %11s  %s\n", "method", "tier", "contract",
                "fc", "FP", "FN", "fault %", "seconds", "hull failed",
                "attribution FP / FN (input, rounding, algorithmic)");
  s += b;
  for (const auto& m : r.methods) {
    std::string attr = "-";
    if (m.attributed) {
      char a[160];
      std::snprintf(a, sizeof a, "FP %llu/%llu/%llu  FN %llu/%llu/%llu", (unsigned long long)m.fp_attr.input,
                    (unsigned long long)m.fp_attr.rounding, (unsigned long long)m.fp_attr.algorithmic,
                    (unsigned long long)m.fn_attr.input, (unsigned long long)m.fn_attr.rounding,
                    (unsigned long long)m.fn_attr.algorithmic);
      attr = a;
    }
    const std::string failed = m.hull_based ? std::to_string(m.hull_failed) : "-";
    std::snprintf(b, sizeof b, "%-18s %-6s %-10s %12llu %10llu %10llu %12s %9.3f %11s  %s\n", m.method->name.c_str(),
                  tier_name(m.method->tier), contract_name(m.method->contract), (unsigned long long)m.fc,
                  (unsigned long long)m.false_positive, (unsigned long long)m.false_negative,
                  pct(r.queries ? double(m.faults()) / double(r.queries) : 0.0).c_str(), m.seconds, failed.c_str(),
                  attr.c_str());
    s += b;
  }
  if (r.geometry.present) {
    std::vector<GeometryRow> rows;
    for (const auto& m : r.methods)
      rows.push_back({m.method->name, m.fc, m.geo_false_positive, m.geo_false_negative, m.geo_faults(),
                      m.geo_boundary_fc});
    s += geometry_reference_text(r.geometry, r.file, r.queries, rows);
  }
  if (r.checked) s += oracle_check_text(r.check);
  for (const auto& [name, c] : r.stages) {
    std::snprintf(b, sizeof b,
                  "stages of %s: interval %llu, error-free %llu, Mpzf %llu, GMP %llu, CORE %llu, undecided %llu\n",
                  name.c_str(), (unsigned long long)c.interval, (unsigned long long)c.error_free,
                  (unsigned long long)c.mpzf, (unsigned long long)c.gmp, (unsigned long long)c.core,
                  (unsigned long long)c.undecided);
    s += b;
  }
  return s;
}

}  // namespace fcv
