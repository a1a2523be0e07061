// fuzz/fuzz_spatial_differential.cpp — libFuzzer target, spatial frictional four-contact input: the bytes decode
// through the degeneracy-making 3D decoders of fuzz/generators3d.hpp into 4–6 contacts (dim 3, μ from a short
// list), the next word picks ONE of their quadruples, and the certified oracle `complete` decides it.
//
// Exact against exact (a violation is a bug in fcv: the set goes to stderr in the contacts format, then abort):
//   (a) every fc / not-fc certificate of `complete` passes the oracle's exact check, CompleteOracle::valid;
//   (b) the inscribed 8-edge pyramid at 256 bits decided by the exact LP (linearized_fc(…, 8, true)), an inner
//       approximation, never says FC where `complete` certifies not FC with a strict certificate (not on marginal
//       grasps, where the pyramid's edges, rounded at 852 bits, can stick out of the cones by 1e-256: found by this
//       target on a mirrored pair of contacts at 2^45).
// The oracle here is `complete` capped at double precision (decide(idx, 53): the double barrier stage and its marginal
// projection); a grasp it leaves undecided at that cap is skipped. The MPFR stages are left to `fcv compare` and
// `fcv fuzz`: under ASan + UBSan they cost 40–200 s on a marginal grasp they end up leaving undecided.
// Float beside it: the spatial float methods of the registry that are available and decide force closure. The
// double filters (nsc-filter, nsc-filter-corrected: microseconds; a necessary condition errs only by rejecting an FC
// grasp) run on every input; of the others — the peers that cost milliseconds (linearized-4/8/16 through the exact
// LP, qhull6-8 through qhull in R⁶), the filters at MPFR precisions, seed 004's tests — one runs per input, chosen by
// the word after the quadruple pick, so every method meets every kind of input and an input always takes the same
// path. `socp-float` is left out: it starts a Python process per call, far too slow for libFuzzer
// (bench_complete and `fcv compare` run it in batches). Check (b) runs when the chosen word is 1 mod 8.
// A float answer that differs from a decided `complete` verdict is recorded, not a crash: appended as one line
// `CLASS METHOD complete=fc|not-fc said=0|1|2 mu=%a` and the four contacts (px py pz nx ny nz, %a) to the file
// named by $FCV_FUZZ_RECORD when that is set (said=2: the hull or solver failed, answered "not FC"). Fork mode
// replays corpus inputs in every job, so the file repeats lines: `sort -u` it.
// Speed (fuzz/smoke.sh reports it): a few hundred executions per second per core under ASan + UBSan. Fork mode with a
// per-input timeout that is not fatal remains the way to run it (`-fork=1 -ignore_timeouts=1 -timeout=2`), for the
// rare input whose LP or hull is slow.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz/generators3d.hpp"
#include "fuzz/record_file.hpp"
#include "harness/registry.hpp"
#include "peers/linearized.hpp"
#include "model/contacts_io.hpp"
#include "oracle/complete.hpp"

namespace {

[[noreturn]] void bug(const char* what, const fcv::ContactSet& cs, const fcv::Quad& q, const fcv::orc::Certificate& c) {
  std::fprintf(stderr, "fcv fuzz: %s (complete: %s, stage %s) on quadruple %u %u %u %u of\n%s", what,
               fcv::verdict_name(c.verdict), c.stage.c_str(), q[0], q[1], q[2], q[3],
               fcv::format_contacts(cs).c_str());
  std::abort();
}

struct FloatMethods {
  // the double filters (µs), on every input; the rest, one per input: the peers (ms: exact LP or qhull in R⁶), the
  // filters at MPFR precisions, seed 004's force-closure tests
  std::vector<const fcv::Method*> cheap, peers;
};
const FloatMethods& float_methods() {
  static const FloatMethods v = [] {
    FloatMethods r;
    for (const auto& m : fcv::registry())
      if (m.spatial() && m.info.tier == fcv::Tier::Float && !m.info.has_tag("python") && m.is_available() &&
          m.info.property == "force-closure")  // a method of another property (Def. 6's θ-span) is not judged here
        (m.filter() && !m.info.has_tag("mpfr") ? r.cheap : r.peers).push_back(&m);
    return r;
  }();
  return v;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fcv;
  fuzz::ByteWords words(data, size);
  std::string cls;
  const ContactSet cs = fuzz::decode_any_spatial(words, &cls);
  const auto n = static_cast<std::uint32_t>(cs.size());
  const std::uint32_t pick = words.below(static_cast<std::uint32_t>(quad_count(n)));
  const std::uint64_t choice = words.next();
  const bool heavy = choice % 8 == 1;
  const Quad q = lex_quad(n, pick);
  const std::vector<std::uint32_t> idx{q[0], q[1], q[2], q[3]};

  const orc::CompleteOracle oracle(cs);
  const orc::Certificate cert = oracle.decide(idx, 53);
  if (cert.verdict != Verdict::Undecided && !oracle.valid(idx, cert))
    bug("a certificate of complete fails its exact check", cs, q, cert);
  // (b) on strict not-FC certificates only: on a marginal grasp (stage "marginal": u_i = 0 on whole cones) the
  // 852-bit pyramid's rounded edges may lie 1e-256 outside their cones, enough for the exact LP to find FC
  if (heavy && cert.verdict == Verdict::NotFC && cert.stage != "marginal" && linearized_fc(cs, idx, 8, true))
    bug("the inscribed 8-edge pyramid (852 bits, exact LP) says FC where complete certifies not FC", cs, q, cert);
  if (cert.verdict == Verdict::Undecided) return 0;
  const bool truth = cert.verdict == Verdict::FC;

  std::vector<Verdict> st;
  const auto& peers = float_methods().peers;
  std::vector<const Method*> run = float_methods().cheap;
  if (!peers.empty()) run.push_back(peers[(choice / 8) % peers.size()]);
  for (const Method* m : run) {
    m->decide(cs, {q}, st);
    if (st.size() != 1) bug(("the batch verdicts of " + m->name() + " have the wrong length").c_str(), cs, q, cert);
    const bool said_fc = st[0] == Verdict::FC;
    // decides-FC: any difference; a necessary condition (filter) errs only by rejecting an FC grasp, a sufficient
    // one only by accepting a grasp that is not FC
    const bool fault = m->info.contract == Contract::DecidesFC    ? said_fc != truth
                       : m->info.contract == Contract::Necessary ? truth && !said_fc
                                                            : !truth && said_fc;
    if (!fault) continue;
    if (std::FILE* f = fuzz::record_file()) {
      std::fprintf(f, "%s %s complete=%s said=%d mu=%a", cls.c_str(), m->name().c_str(), truth ? "fc" : "not-fc",
                   static_cast<int>(st[0]), cs.mu);
      for (auto x : q) {
        const Contact& c = cs.contacts[x];
        std::fprintf(f, "  %a %a %a %a %a %a", c.p[0], c.p[1], c.p[2], c.n[0], c.n[1], c.n[2]);
      }
      std::fprintf(f, "\n");
      std::fflush(f);
    }
  }
  return 0;
}
