// bench/bench_findints.cpp — printed, never asserted. The thesis' Table 4.1 layout for FINDINTS: per object, the
// time of `findints`, the ratio naive/findints (%) and findints-exact/findints, all measured in the same run (best
// of R repetitions), at n = 100 and 200 (fixed-seed sub-samples of the embedded corpus) and n = 400 (files of
// DIR400, written by scripts/gen_corpus_2d.py --count 400; scripts/bench.sh does this). Then the corpus averages
// and each method's fitted growth exponent of time over n (least squares on log t = e log n + c).
// Goals (FINDINTS issue), n = 200, corpus average: naive/findints ≥ 12.5; findints-exact ≤ 1.5 × findints.
//   usage: fcv_bench_findints [--dir400 DIR] [--reps R] [--objects a,b,...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "support/clock.hpp"
#include "exact/findints_exact.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/contacts_io.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {
double now() { return now_s(); }  // support/clock.hpp


template <class F>
double best_of(int reps, F f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    f();
    best = std::min(best, now() - t0);
  }
  return best;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= double(x.size()), my /= double(y.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxy / sxx;
}
}  // namespace

int main(int argc, char** argv) {
  std::string dir400, only;
  int reps = 3;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--dir400") && i + 1 < argc) dir400 = argv[++i];
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--objects") && i + 1 < argc) only = argv[++i];
    else {
      std::fprintf(stderr, "fcv: usage: fcv_bench_findints [--dir400 DIR] [--reps R] [--objects a,b]\n");
      return 2;
    }
  }
  std::vector<ContactSet> objects;
  for (auto& o : embedded_objects())
    if (only.empty() || ("," + only + ",").find("," + o.object + ",") != std::string::npos) objects.push_back(o);
  std::vector<std::size_t> ns = {100, 200};
  if (!dir400.empty()) ns.push_back(400);
  else std::printf("(n = 400 skipped: no --dir400; scripts/bench.sh generates it)\n");

  std::map<std::size_t, std::vector<double>> t_naive, t_fi, t_fx, t_fs, t_xs;
  std::printf("Table 4.1 layout — frictionless, all C(n,4) quadruples, best of %d, same run\n", reps);
  std::printf("%-18s %5s %13s %11s %17s %19s %9s | %17s %9s %8s\n", "object", "n", "findints (s)", "naive (s)",
              "naive/findints %", "findints-exact (s)", "exact/fi", "streamed: fi (s)", "naive/fi", "exact/fi");
  for (std::size_t n : ns) {
    for (std::size_t oi = 0; oi < objects.size(); ++oi) {
      ContactSet cs;
      if (n == 400) {
        try {
          cs = read_contacts_file(dir400 + "/" + objects[oi].object + ".contacts");
        } catch (const InputError& e) {
          std::fprintf(stderr, "fcv: %s:%ld: %s\n", e.file().c_str(), e.line(), e.message().c_str());
          return 2;
        }
      } else {
        cs = subsample(objects[oi], n, 1000 + oi);
      }
      BitVec b(quad_count(cs.size()));
      const double tn = best_of(reps, [&] { (*find_method("naive")).decide_all(cs, b, Progress{}); });
      const double tf = best_of(reps, [&] { (*find_method("findints")).decide_all(cs, b, Progress{}); });
      const double tx = best_of(reps, [&] { ex::findints_exact_all(cs, b, Progress{}); });
      // streamed: the enumerators' own output (a sink that counts and checksums), no bit vector
      std::uint64_t sum = 0;
      QuadSink sink{[](void* c, const Quad& q) { *static_cast<std::uint64_t*>(c) += q[0] ^ (q[3] << 8); }, &sum};
      const double tfs = best_of(reps, [&] { (*find_method("findints")).enumerate(cs, sink, Progress{}, Shard{}); });
      const double txs = best_of(reps, [&] { ex::findints_exact_stream(cs, sink, Progress{}, Shard{}); });
      t_naive[n].push_back(tn);
      t_fi[n].push_back(tf);
      t_fx[n].push_back(tx);
      t_fs[n].push_back(tfs);
      t_xs[n].push_back(txs);
      std::printf("%-18s %5zu %13.4f %11.4f %17.0f %19.4f %9.2f | %17.4f %9.2f %8.2f\n", cs.object.c_str(), cs.size(),
                  tf, tn, 100 * tn / tf, tx, tx / tf, tfs, tn / tfs, txs / tfs);
      std::fflush(stdout);
    }
  }
  std::printf("\ncorpus averages (mean of per-object ratios)\n");
  for (std::size_t n : ns) {
    double rn = 0, rx = 0, mf = 0, rns = 0, rxs = 0;
    for (std::size_t i = 0; i < t_fi[n].size(); ++i) {
      rn += t_naive[n][i] / t_fi[n][i], rx += t_fx[n][i] / t_fi[n][i], mf += t_fi[n][i];
      rns += t_naive[n][i] / t_fs[n][i], rxs += t_xs[n][i] / t_fs[n][i];
    }
    const double k = double(t_fi[n].size());
    std::printf("  n = %3zu: findints %.4f s; into the bit vector: naive/findints = %.2f (goal at n=200: >= 12.5), "
                "findints-exact/findints = %.2f (goal <= 1.5); streamed: naive/findints = %.2f, "
                "findints-exact/findints = %.2f\n",
                n, mf / k, rn / k, rx / k, rns / k, rxs / k);
  }
  if (ns.size() >= 2) {
    std::vector<double> lx;
    for (std::size_t n : ns) lx.push_back(std::log(double(n)));
    auto expo = [&](std::map<std::size_t, std::vector<double>>& t) {
      std::vector<double> ly;
      for (std::size_t n : ns) {
        double s = 0;
        for (double v : t[n]) s += v;
        ly.push_back(std::log(s / double(t[n].size())));
      }
      return slope(lx, ly);
    };
    std::printf("fitted growth exponents of time over n (%s): naive %.2f, findints %.2f, findints-exact %.2f\n",
                ns.size() == 3 ? "n = 100, 200, 400" : "n = 100, 200", expo(t_naive), expo(t_fi), expo(t_fx));
  }
  return 0;
}
