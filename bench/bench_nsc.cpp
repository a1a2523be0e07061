// bench/bench_nsc.cpp — printed, never asserted. ns per query of seed 000's filter `nsc-filter` (faithful, double)
// and of the certified oracle `complete`, on the same grasps of the 3D corpus, same run, one thread each; also the
// corrected filter. Goal (seed 000 issue): the filter ≥ 500× faster than complete (the paper: 657× against Han et
// al.'s LMI test, 0.0056 ms vs 3.6783 ms per query).
//   usage: fcv_bench_nsc [--grasps K] [--reps R]      (K grasps per object, default 2000; filter timed best of R)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "support/clock.hpp"
#include "float/nsc_filter.hpp"
#include "harness/compare.hpp"
#include "harness/embedded_corpus.hpp"
#include "oracle/complete.hpp"

using namespace fcv;

namespace {
double now() { return now_s(); }  // support/clock.hpp
}  // namespace

int main(int argc, char** argv) {
  std::uint64_t per = 2000;
  int reps = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--grasps") && i + 1 < argc) per = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: fcv_bench_nsc [--grasps K] [--reps R]\n");
      return 2;
    }
  }
  std::printf("%-14s %8s %14s %14s %16s %10s %10s\n", "object", "grasps", "nsc-filter ns", "corrected ns",
              "complete ns", "ratio", "ratio corr.");
  double tf_all = 0, tc_all = 0, tk_all = 0;
  std::uint64_t n_all = 0;
  long sink = 0;  // printed at the end, so the loops are not optimised away
  for (const auto& cs : embedded_objects_3d()) {
    const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), per, 77);
    double tf = 1e30, tc = 1e30;
    for (int r = 0; r < reps; ++r) {  // the filter prepared once per contact set, as complete is (CompleteOracle)
      double t0 = now();
      const flt::NscFilterDouble filter(cs);
      for (const auto& q : qs) sink += filter(q, flt::NscVariant::Faithful).pass;
      tf = std::min(tf, now() - t0);
      t0 = now();
      const flt::NscFilterDouble corrected(cs);
      for (const auto& q : qs) sink += corrected(q, flt::NscVariant::Corrected).pass;
      tc = std::min(tc, now() - t0);
    }
    const orc::CompleteOracle o(cs);
    const double t0 = now();
    for (const auto& q : qs) sink += static_cast<int>(o.decide({q[0], q[1], q[2], q[3]}).verdict);
    const double tk = now() - t0;
    const double k = double(qs.size());
    std::printf("%-14s %8zu %14.1f %14.1f %16.1f %10.1f %10.1f\n", cs.object.c_str(), qs.size(), tf / k * 1e9,
                tc / k * 1e9, tk / k * 1e9, tk / tf, tk / tc);
    tf_all += tf, tc_all += tc, tk_all += tk, n_all += qs.size();
  }
  const double k = double(n_all);
  std::printf("%-14s %8llu %14.1f %14.1f %16.1f %10.1f %10.1f\n", "all", static_cast<unsigned long long>(n_all),
              tf_all / k * 1e9, tc_all / k * 1e9, tk_all / k * 1e9, tk_all / tf_all, tk_all / tc_all);
  std::printf("goal: nsc-filter >= 500x faster than complete; measured %.0fx (corrected filter %.0fx)\n",
              tk_all / tf_all, tk_all / tc_all);
  std::printf("(checksum %ld)\n", sink);
  return 0;
}
