// bench/bench_exact_vs_naive.cpp — printed, never asserted (no timed assertions anywhere in fcv).
// On the hexagon (or FILE): time of `exact` over all C(n,4) quadruples divided by the time of `naive` over the same
// quadruples, measured in the same run (best of R repetitions each). Goal (foundation issue): ≤ 0.5.
// Also the plain GMP path's ratio, for scale: `exact-gmp` is timed on the first Q quadruples in colex order and its
// time per quadruple is compared with `naive`'s per-quadruple time (a full C(200,4) run of it takes minutes).
//   usage: fcv_bench_exact [FILE] [--reps R] [--gmp-quads Q]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "support/clock.hpp"
#include "exact/planar_fc_gmp.hpp"
#include "exact/planar_fc_memo.hpp"
#include "harness/registry.hpp"
#include "harness/embedded_corpus.hpp"
#include "model/contacts_io.hpp"
#include "model/wrench.hpp"

using namespace fcv;

namespace {
double now() { return now_s(); }  // support/clock.hpp
}  // namespace

int main(int argc, char** argv) {
  std::string file;
  int reps = 3;
  std::uint64_t gmp_quads = 2000000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--gmp-quads") && i + 1 < argc) gmp_quads = std::strtoull(argv[++i], nullptr, 10);
    else file = argv[i];
  }
  ContactSet cs;
  try {
    if (file.empty()) {
      for (auto& o : embedded_objects())
        if (o.object == "hexagon") cs = o;
    } else {
      cs = read_contacts_file(file);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "fcv: %s:%ld: %s\n", e.file().c_str(), e.line(), e.message().c_str());
    return 2;
  }
  const std::uint64_t q = quad_count(cs.size());
  std::printf("bench exact vs naive: object %s, n = %zu, %llu quadruples, best of %d\n", cs.object.c_str(),
              cs.size(), static_cast<unsigned long long>(q), reps);
  double t_naive = 1e300, t_exact = 1e300, t_table = 1e300;
  std::uint64_t fc_naive = 0, fc_exact = 0;
  ex::SignStats stats;
  for (int r = 0; r < reps; ++r) {
    BitVec a(q), b(q);
    double t0 = now();
    (*find_method("naive")).decide_all(cs, a, Progress{});
    double t1 = now();
    ex::SignTable table(exact_wrench_exprs(cs));
    double t2 = now();
    table.run_all(b, Progress{});
    double t3 = now();
    t_naive = std::min(t_naive, t1 - t0);
    t_exact = std::min(t_exact, t3 - t1);
    t_table = std::min(t_table, t2 - t1);
    fc_naive = a.count();
    fc_exact = b.count();
    stats = table.stats();
  }
  std::printf("  naive      %8.3f s   (%.2f ns/quadruple)   FC %llu\n", t_naive, 1e9 * t_naive / double(q),
              static_cast<unsigned long long>(fc_naive));
  std::printf("  exact      %8.3f s   (%.2f ns/quadruple)   FC %llu; sign table %.3f s: %llu exact signs, %llu "
              "needed the Mpzf fallback\n",
              t_exact, 1e9 * t_exact / double(q), static_cast<unsigned long long>(fc_exact), t_table,
              static_cast<unsigned long long>(stats.signs), static_cast<unsigned long long>(stats.fallbacks));
  std::printf("  ratio exact/naive = %.3f   (goal <= 0.5)\n", t_exact / t_naive);

  // Plain GMP path on a prefix of the colex order.
  const std::uint64_t gq = std::min<std::uint64_t>(gmp_quads, q);
  ex::PlanarGmp gmp(exact_wrench_exprs(cs));
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  std::uint64_t done = 0, fc = 0;
  const double g0 = now();
  for (std::uint32_t l = 3; l < n && done < gq; ++l)
    for (std::uint32_t k = 2; k < l && done < gq; ++k)
      for (std::uint32_t j = 1; j < k && done < gq; ++j)
        for (std::uint32_t i = 0; i < j && done < gq; ++i, ++done) fc += gmp.fc(Quad{i, j, k, l});
  const double tg = now() - g0;
  const double per_gmp = tg / double(gq), per_naive = t_naive / double(q);
  std::printf("  exact-gmp  %8.3f s on the first %llu quadruples (%.1f ns/quadruple, FC %llu)\n", tg,
              static_cast<unsigned long long>(gq), 1e9 * per_gmp, static_cast<unsigned long long>(fc));
  std::printf("  ratio exact-gmp/naive per quadruple = %.1f\n", per_gmp / per_naive);
  return 0;
}
