// harness/compare3d.cpp — see compare3d.hpp.
#include "harness/compare3d.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "float/nsc_filter.hpp"
#include "harness/compare.hpp"
#include "harness/progress.hpp"
#include "model/contacts_io.hpp"
#include "model/exact_number.hpp"
#include "oracle/complete.hpp"

namespace fcv {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
constexpr std::size_t kChunk = 4096;

void write_certificate(std::ofstream& out, bool& first, const Quad& q, const orc::Certificate& c) {
  std::string s = first ? "\n" : ",\n";
  first = false;
  s += "{\"quad\":[" + std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2]) + "," +
       std::to_string(q[3]) + "],\"verdict\":\"" + orc::verdict_name(c.verdict) + "\",\"stage\":\"" + c.stage + "\"";
  if (c.verdict == orc::Verdict::FC) {
    s += ",\"forces\":[";
    for (std::size_t i = 0; i < c.forces.size(); ++i) {
      s += i ? ",[" : "[";
      for (int d = 0; d < 3; ++d) s += (d ? ",\"" : "\"") + rational_string(c.forces[i][static_cast<std::size_t>(d)]) + "\"";
      s += "]";
    }
    s += "]";
  } else if (c.verdict == orc::Verdict::NotFC) {
    s += ",\"direction\":[";
    for (int d = 0; d < 6; ++d) s += (d ? ",\"" : "\"") + rational_string(c.direction[static_cast<std::size_t>(d)]) + "\"";
    s += "]";
  }
  s += "}";
  out << s;
}

// Status of a method on every query, chunk by chunk, with progress.
std::vector<std::uint8_t> statuses(const Method& m, const ContactSet& cs, const std::vector<Quad>& qs, bool progress,
                                   double* seconds) {
  ProgressPrinter pp(m.name, progress);
  const double t0 = now_s();
  std::vector<std::uint8_t> all;
  all.reserve(qs.size());
  std::vector<Quad> chunk;
  std::vector<std::uint8_t> st;
  for (std::size_t i0 = 0; i0 < qs.size(); i0 += kChunk) {
    const std::size_t i1 = std::min(qs.size(), i0 + kChunk);
    chunk.assign(qs.begin() + static_cast<std::ptrdiff_t>(i0), qs.begin() + static_cast<std::ptrdiff_t>(i1));
    m.status_batch(cs, chunk, st);
    if (st.size() != chunk.size()) throw std::runtime_error("method '" + m.name + "' answered the wrong number of grasps");
    all.insert(all.end(), st.begin(), st.end());
    pp.hook()(i1, qs.size());
  }
  *seconds = now_s() - t0;
  return all;
}
// The oracle's status on every query, chunk by chunk, with progress; for `complete`, note(i, certificate) sees each
// query's certificate (others: note is not called).
template <class Note>
std::vector<std::uint8_t> oracle_statuses(const Method& oracle, const ContactSet& cs, const std::vector<Quad>& qs,
                                          int max_bits, const std::string& label, bool progress, Note&& note) {
  ProgressPrinter pp(label, progress);
  std::vector<std::uint8_t> all;
  all.reserve(qs.size());
  std::vector<Quad> chunk;
  std::vector<std::uint8_t> st;
  std::vector<orc::Certificate> cv;
  for (std::size_t i0 = 0; i0 < qs.size(); i0 += kChunk) {
    const std::size_t i1 = std::min(qs.size(), i0 + kChunk);
    chunk.assign(qs.begin() + static_cast<std::ptrdiff_t>(i0), qs.begin() + static_cast<std::ptrdiff_t>(i1));
    if (oracle.name == "complete") {
      orc::complete_status_batch(cs, chunk, st, &cv, max_bits);
      for (std::size_t i = 0; i < chunk.size(); ++i) note(i0 + i, cv[i]);
    } else {
      oracle.status_batch(cs, chunk, st);
    }
    all.insert(all.end(), st.begin(), st.end());
    pp.hook()(i1, qs.size());
  }
  return all;
}

}  // namespace

SpatialCompareResult compare_spatial(const ContactSet& cs, const std::vector<std::string>& names,
                                     const SpatialOptions& opt) {
  SpatialCompareResult r;
  r.file = cs.file;
  r.object = cs.object;
  r.n = cs.size();
  r.mu = cs.mu;
  r.oracle = find_method(opt.oracle);
  if (!r.oracle) throw std::invalid_argument("unknown oracle '" + opt.oracle + "'");
  if (!r.oracle->spatial() || r.oracle->tier == Tier::Float)
    throw std::invalid_argument("oracle '" + opt.oracle + "' is not a spatial exact oracle (use complete)");
  run_method_check(*r.oracle, cs, false);
  std::vector<const Method*> ms;
  for (const auto& n : names) {
    const Method* m = find_method(n);
    if (!m) throw std::invalid_argument("unknown method '" + n + "' (fcv methods lists them)");
    run_method_check(*m, cs, false);
    if (!m->spatial()) throw std::invalid_argument("method '" + n + "' takes planar contacts");
    ms.push_back(m);
  }
  if (cs.size() < 4) throw std::invalid_argument("a spatial compare needs at least 4 contacts");
  std::vector<Quad> qs;
  if (opt.quads) {
    qs = *opt.quads;
    r.sampled = true;
  } else if (opt.sample) {
    qs = sample_quads(static_cast<std::uint32_t>(cs.size()), opt.sample, opt.seed);
    r.sampled = true;
    r.seed = opt.seed;
  } else {
    if (quad_count(cs.size()) > 200000000ULL)
      throw std::invalid_argument(std::to_string(cs.size()) + " contacts: too many quadruples for an all-quadruple "
                                  "spatial run; use --sample K");
    qs = sample_quads(static_cast<std::uint32_t>(cs.size()), quad_count(cs.size()), 1);  // all, lexicographic
  }
  r.queries = qs.size();

  // The oracle, with certificates when asked (streamed, chunk by chunk).
  std::vector<std::uint8_t> truth;
  {
    const bool certs = !opt.certificates.empty();
    if (certs && r.oracle->name != "complete")
      throw std::invalid_argument("--certificates needs the oracle 'complete'");
    std::ofstream out;
    bool first = true;
    if (certs) {
      out.open(opt.certificates, std::ios::binary);
      if (!out) throw std::runtime_error("cannot write " + opt.certificates);
      out << "{\"input\":{\"file\":\"" << cs.file << "\",\"object\":\"" << cs.object << "\",\"dim\":3,\"n\":"
          << cs.size() << ",\"mu\":" << [&] {
               char b[64];
               std::snprintf(b, sizeof b, "%.17g", cs.mu);
               return std::string(b);
             }()
          << "},\"mu\":\"" << rational_string(exact_q(cs.mu)) << "\",\"certificates\":[";
    }
    const double t0 = now_s();
    truth = oracle_statuses(*r.oracle, cs, qs, opt.oracle_max_bits, r.oracle->name, opt.progress,
                            [&](std::size_t i, const orc::Certificate& c) {
                              ++r.stages[c.stage];
                              if (certs) write_certificate(out, first, qs[i], c);
                              if (opt.keep_oracle) r.oracle_stage.push_back(c.stage);
                            });
    r.oracle_seconds = now_s() - t0;
    if (certs) {
      out << "\n]}\n";
      if (!out) throw std::runtime_error("cannot write " + opt.certificates);
    }
  }
  if (opt.keep_oracle) r.oracle_status = truth;
  for (auto t : truth) {
    if (t == 1) ++r.oracle_fc;
    else if (t == 0) ++r.oracle_not_fc;
    else ++r.oracle_undecided;
  }

  // The third reference: the oracle on the object's exact geometry.
  std::vector<std::uint8_t> gtruth;
  std::vector<bool> marginal;
  if (opt.geometry) {
    const ContactSet& g = *opt.geometry;
    GeometryReference& gr = r.geometry;
    gr = open_geometry_reference(cs, g);
    const double t0 = now_s();
    marginal.assign(qs.size(), false);
    gtruth = oracle_statuses(*r.oracle, g, qs, opt.oracle_max_bits, r.oracle->name + " on the exact geometry",
                             opt.progress,
                             [&](std::size_t i, const orc::Certificate& c) { marginal[i] = c.stage == "marginal"; });
    for (std::size_t i = 0; i < qs.size(); ++i) {
      if (gtruth[i] == 2) {
        ++gr.undecided;
        continue;
      }
      gr.fc += gtruth[i] == 1;
      gr.boundary += gtruth[i] == 0 && marginal[i];
      if (truth[i] == 2) continue;  // the file's own oracle undecided: neither an input fault nor not
      gr.input_false_positive += truth[i] == 1 && gtruth[i] == 0;
      gr.input_false_negative += truth[i] == 0 && gtruth[i] == 1;
    }
    gr.seconds = now_s() - t0;
  }

  if (opt.check_oracles && r.oracle->name == "complete") {
    r.checked = true;
    std::vector<std::size_t> fc;
    for (std::size_t i = 0; i < truth.size(); ++i)
      if (truth[i] == 1) fc.push_back(i);
    r.check_fc_grasps = fc.size();
    std::vector<std::size_t> pick;
    if (fc.size() <= opt.check_budget) pick = fc;
    else
      for (std::uint64_t k = 0; k < opt.check_budget; ++k) pick.push_back(fc[k * fc.size() / opt.check_budget]);
    ProgressPrinter pp("check: nsc-filter-corrected exactly on complete's FC grasps", opt.progress);
    std::vector<flt::NscOutcome> out(pick.size());
    {
      std::vector<std::thread> th;
      for (unsigned t = 0; t < 2; ++t)
        th.emplace_back([&, t] {
          for (std::size_t k = t; k < pick.size(); k += 2)
            out[k] = flt::nsc_filter_exact(cs, qs[pick[k]], flt::NscVariant::Corrected);
        });
      for (auto& x : th) x.join();
    }
    pp.hook()(pick.size(), pick.size());
    r.check_evaluated = pick.size();
    for (std::size_t k = 0; k < pick.size(); ++k) {
      if (out[k].undecided) ++r.check_undecided;
      if (out[k].pass) continue;
      ++r.check_violations;
      if (r.check_bugs.size() >= 5) continue;
      const Quad& q = qs[pick[k]];
      ContactSet four;
      four.object = cs.object;
      four.dim = 3;
      four.mu = cs.mu;
      for (auto x : q) four.contacts.push_back(cs.contacts[x]);
      r.check_bugs.push_back("nsc-filter-corrected evaluated exactly (sound by construction) rejects quadruple " +
                             std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
                             std::to_string(q[3]) + " of " + cs.file + ", which complete certifies FC (at " +
                             std::string(out[k].branch) + "); reproducer (its quadruple 0 1 2 3):\n" +
                             format_contacts(four, "fcv --check-oracles: complete FC, corrected filter rejects"));
    }
  }

  for (const Method* m : ms) {
    SpatialMethodResult mr;
    mr.method = m;
    std::vector<std::uint8_t> said;
    if (m == r.oracle) said = truth, mr.seconds = r.oracle_seconds;
    else said = statuses(*m, cs, qs, opt.progress, &mr.seconds);
    const bool filter = m->contract == Contract::Necessary;
    mr.attributed = m->tier == Tier::Float && (!filter || opt.attribute_filters);
    std::vector<std::size_t> faults;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const bool fc = said[i] == 1;
      if (fc) ++mr.fc;
      if (said[i] == 2) {
        ++mr.failed;
        if (truth[i] == 1) ++mr.failed_fc;
      }
      if (truth[i] == 2) {
        if (fc && m != r.oracle) ++mr.fc_on_undecided;
        continue;
      }
      const bool t = truth[i] == 1;
      if (!t && !fc) ++mr.rejected_not_fc;
      if (fc == t) continue;
      if (fc) {
        ++mr.false_positive;
        if (filter) continue;  // a filter's false positive is not a fault (it is the complete method's job)
      } else {
        ++mr.false_negative;
      }
      faults.push_back(i);
    }
    mr.filter = filter;
    if (opt.geometry)
      for (std::size_t i = 0; i < qs.size(); ++i) {
        if (gtruth[i] == 2) continue;
        const bool fc = said[i] == 1, t = gtruth[i] == 1;
        if (fc && !t) {
          ++mr.geo_false_positive;
          if (marginal[i]) ++mr.geo_boundary_fc;
        }
        if (!fc && t) ++mr.geo_false_negative;
      }
    if (filter && m->exact_eval && opt.filters_exactly_everywhere) {
      // the same algorithm evaluated exactly, on every query
      mr.evaluated_exactly = true;
      ProgressPrinter pp(m->name + " (evaluated exactly)", opt.progress);
      const double t0 = now_s();
      std::vector<std::uint8_t> ex(qs.size());
      const StageCounts stages0 = stage_tally().read();
      {
        std::vector<std::thread> th;
        for (unsigned t = 0; t < 2; ++t)
          th.emplace_back([&, t] {
            for (std::size_t i = t; i < qs.size(); i += 2) ex[i] = m->exact_eval(cs, qs[i]) ? 1 : 0;
          });
        for (auto& x : th) x.join();
      }
      pp.hook()(qs.size(), qs.size());
      mr.exact_stages = stage_delta(stages0, stage_tally().read());
      mr.exact_seconds = now_s() - t0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        const bool pass = said[i] == 1, epass = ex[i] == 1;
        if (pass != epass) ++mr.float_vs_exact;
        if (truth[i] == 2) continue;
        if (truth[i] == 1 && !epass) {
          ++mr.exact_soundness_violations;
          if (m->explain_exact) ++mr.exact_violations_by_branch[m->explain_exact(cs, qs[i])];
        }
        if (truth[i] == 0 && !epass) ++mr.exact_rejected_not_fc;
      }
    }
    if (filter && m->explain)
      for (auto i : faults)
        if (said[i] != 1) ++mr.violations_by_branch[m->explain(cs, qs[i])];
    // attribution (exact_eval only on the faults)
    if (mr.attributed) {
      for (auto i : faults) {
        const bool fc = said[i] == 1, t = truth[i] == 1;
        const bool persists = m->exact_eval && m->exact_eval(cs, qs[i]) != t;
        if (fc) (persists ? mr.fp_algorithmic : mr.fp_rounding)++;
        else (persists ? mr.fn_algorithmic : mr.fn_rounding)++;
      }
    }
    for (std::size_t e = 0; e < faults.size() && e < opt.max_examples; ++e) mr.examples.push_back(qs[faults[e]]);
    r.methods.push_back(std::move(mr));
  }
  return r;
}

void compare_spatial_json(Json& j, const SpatialCompareResult& r, bool with_timing) {
  j.begin_object();
  compare_json_head(j, {r.file, r.object, 3, r.n, r.mu, r.queries, r.sampled, r.seed, r.oracle, r.oracle_fc});
  j.field("oracle_not_fc", r.oracle_not_fc);
  j.field("oracle_undecided", r.oracle_undecided);
  if (r.checked) {
    j.key("oracle_check");
    j.begin_object();
    j.field("fc_grasps", r.check_fc_grasps);
    j.field("corrected_filter_exactly", r.check_evaluated);
    j.field("undecided", r.check_undecided);
    j.field("disagreements", r.check_violations);
    j.end_object();
  }
  if (with_timing) j.field("oracle_seconds", r.oracle_seconds);
  if (!r.stages.empty()) {
    j.key("certificate_stages");
    j.begin_object();
    for (const auto& [k, v] : r.stages) j.field(k, v);
    j.end_object();
  }
  const std::uint64_t decided = r.queries - r.oracle_undecided;
  j.key("methods");
  j.begin_array();
  for (const auto& m : r.methods) {
    j.begin_object();
    j.field("name", m.method->name);
    j.field("tier", tier_name(m.method->tier));
    j.field("contract", contract_name(m.method->contract));
    j.field("source", m.method->source);
    j.field("fc", m.fc);
    if (m.method == r.oracle || m.method->name == "complete") j.field("undecided", m.failed);
    else j.field(m.method->hull_flag ? "hull_failed" : "solver_failed", m.failed);
    j.field("false_positive", m.false_positive);
    j.field("false_negative", m.false_negative);
    j.field("fault_ratio", r.queries ? double(m.faults()) / double(r.queries) : 0.0);
    j.field("compared", decided);
    j.key("faults_per_fc");
    if (r.oracle_fc) j.value(double(m.faults()) / double(r.oracle_fc));
    else j.null();
    j.field("fc_where_oracle_undecided", m.fc_on_undecided);
    if (m.method->contract == Contract::Necessary) {
      j.field("soundness_violations", m.false_negative);
      j.key("specificity");
      if (r.oracle_not_fc) j.value(double(m.rejected_not_fc) / double(r.oracle_not_fc));
      else j.null();
      j.key("soundness_violations_by_branch");
      j.begin_object();
      for (const auto& [k, v] : m.violations_by_branch) j.field(k, v);
      j.end_object();
      if (m.evaluated_exactly) {
        j.key("exact_evaluation");
        j.begin_object();
        j.field("disagreements_with_float", m.float_vs_exact);
        j.field("soundness_violations", m.exact_soundness_violations);
        j.field("undecided", m.exact_stages.undecided);
        j.key("stages");
        stages_json(j, m.exact_stages);
        j.key("specificity");
        if (r.oracle_not_fc) j.value(double(m.exact_rejected_not_fc) / double(r.oracle_not_fc));
        else j.null();
        j.key("soundness_violations_by_branch");
        j.begin_object();
        for (const auto& [k, v] : m.exact_violations_by_branch) j.field(k, v);
        j.end_object();
        if (with_timing) j.field("seconds", m.exact_seconds);
        j.end_object();
      }
    }
    if (m.attributed) {
      const std::string lab = m.method->algorithmic_label;
      j.key("attribution");
      j.begin_object();
      j.key("false_positive");
      j.begin_object();
      j.field("rounding", m.fp_rounding);
      j.field(lab, m.fp_algorithmic);
      j.end_object();
      j.key("false_negative");
      j.begin_object();
      j.field("rounding", m.fn_rounding);
      j.field(lab, m.fn_algorithmic);
      j.end_object();
      j.end_object();
    }
    if (with_timing) j.field("seconds", m.seconds);
    else j.key("seconds"), j.null();
    if (r.geometry.present)
      geometry_method_json(j, m.geo_false_positive, m.geo_false_negative, m.geo_faults(), r.queries, m.geo_boundary_fc);
    j.key("examples");
    json_quads(j, m.examples);
    j.end_object();
  }
  j.end_array();
  if (r.geometry.present) geometry_reference_json(j, r.geometry, r.queries, with_timing);
  j.end_object();
}

std::string compare_spatial_table(const SpatialCompareResult& r) {
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b,
                "%s: object %s, n = %llu, mu = %.17g, queries = %llu (%s), oracle %s: %llu FC, %llu not FC, "
                "%llu undecided\n",
                r.file.c_str(), r.object.c_str(), (unsigned long long)r.n, r.mu, (unsigned long long)r.queries,
                r.sampled ? "a fixed-seed sample of distinct quadruples" : "all C(n,4) quadruples",
                r.oracle->name.c_str(), (unsigned long long)r.oracle_fc, (unsigned long long)r.oracle_not_fc,
                (unsigned long long)r.oracle_undecided);
  s += b;
  std::snprintf(b, sizeof b, "%-16s %-6s %-10s %9s %9s %8s %8s %10s %9s %8s  %s\n", "method", "tier", "contract", "fc",
                "undec/fail", "FP", "FN", "fault %", "seconds", "sound.viol", "attribution FP / FN (rounding, algorithmic|linearization)");
  s += b;
  for (const auto& m : r.methods) {
    std::string attr = "-";
    if (m.attributed) {
      char a[200];
      std::snprintf(a, sizeof a, "FP %llu/%llu  FN %llu/%llu (%s)", (unsigned long long)m.fp_rounding,
                    (unsigned long long)m.fp_algorithmic, (unsigned long long)m.fn_rounding,
                    (unsigned long long)m.fn_algorithmic, m.method->algorithmic_label);
      attr = a;
    }
    std::string sv = "-";
    if (m.method->contract == Contract::Necessary) {
      char a[64];
      std::snprintf(a, sizeof a, "%llu spec %.4f", (unsigned long long)m.false_negative,
                    r.oracle_not_fc ? double(m.rejected_not_fc) / double(r.oracle_not_fc) : 0.0);
      sv = a;
    }
    std::snprintf(b, sizeof b, "%-16s %-6s %-10s %9llu %9llu %8llu %8llu %10.5f %9.3f %8s  %s\n",
                  m.method->name.c_str(), tier_name(m.method->tier), contract_name(m.method->contract),
                  (unsigned long long)m.fc, (unsigned long long)m.failed, (unsigned long long)m.false_positive,
                  (unsigned long long)m.false_negative, r.queries ? 100.0 * double(m.faults()) / double(r.queries) : 0.0,
                  m.seconds, sv.c_str(), attr.c_str());
    s += b;
  }
  for (const auto& m : r.methods) {
    if (!m.filter) continue;
    std::snprintf(b, sizeof b, "%s: soundness_violations %llu, specificity %.6f, false positives (passes not FC) %llu\n",
                  m.method->name.c_str(), (unsigned long long)m.false_negative,
                  r.oracle_not_fc ? double(m.rejected_not_fc) / double(r.oracle_not_fc) : 0.0,
                  (unsigned long long)m.false_positive);
    s += b;
    for (const auto& [k, v] : m.violations_by_branch) s += "  violation at " + k + ": " + std::to_string(v) + "\n";
    if (m.evaluated_exactly) {
      std::snprintf(b, sizeof b,
                    "  evaluated exactly: soundness_violations %llu (algorithmic), specificity %.6f, float vs exact "
                    "disagreements %llu, undecided %llu\n",
                    (unsigned long long)m.exact_soundness_violations,
                    r.oracle_not_fc ? double(m.exact_rejected_not_fc) / double(r.oracle_not_fc) : 0.0,
                    (unsigned long long)m.float_vs_exact, (unsigned long long)m.exact_stages.undecided);
      s += b;
      for (const auto& [k, v] : m.exact_violations_by_branch)
        s += "  exact violation at " + k + ": " + std::to_string(v) + "\n";
    }
  }
  if (r.checked) {
    std::snprintf(b, sizeof b,
                  "oracle check: complete certifies %llu FC; nsc-filter-corrected evaluated exactly on %llu of them: "
                  "%llu rejections (bugs), %llu undecided\n",
                  (unsigned long long)r.check_fc_grasps, (unsigned long long)r.check_evaluated,
                  (unsigned long long)r.check_violations, (unsigned long long)r.check_undecided);
    s += b;
  }
  if (r.geometry.present) {
    std::vector<GeometryRow> rows;
    for (const auto& m : r.methods)
      rows.push_back({m.method->name, m.fc, m.geo_false_positive, m.geo_false_negative, m.geo_faults(),
                      m.geo_boundary_fc});
    s += geometry_reference_text(r.geometry, r.file, r.queries, rows);
  }
  return s;
}

}  // namespace fcv
