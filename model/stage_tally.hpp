// model/stage_tally.hpp — which stage of a filtered exact predicate decided each sign, as s2geometry's precision
// tallies: the interval filter (CGAL::Interval_nt), an error-free double evaluation (the equal-force rule: exact
// 2×2 products by FMA, torque enclosures), an exact multiprecision evaluation (CGAL::Mpzf; GMP rationals for
// exact-gmp), CORE::Expr (the filters' exact evaluation), and evaluations CORE could not finish (undecided).
// Process-wide counters that only grow (relaxed atomics: any thread may add); a caller reads them before and after a
// run (`delta`) to attribute the signs of that run — `compare` does so per exact path (its JSON's "stages").
#pragma once
#include <atomic>
#include <cstdint>

namespace fcv {

struct StageCounts {
  std::uint64_t interval = 0, error_free = 0, mpzf = 0, gmp = 0, core = 0, undecided = 0;
  std::uint64_t total() const { return interval + error_free + mpzf + gmp + core + undecided; }
};

struct StageTally {
  std::atomic<std::uint64_t> interval{0}, error_free{0}, mpzf{0}, gmp{0}, core{0}, undecided{0};
  StageCounts read() const {
    return {interval.load(std::memory_order_relaxed), error_free.load(std::memory_order_relaxed),
            mpzf.load(std::memory_order_relaxed),     gmp.load(std::memory_order_relaxed),
            core.load(std::memory_order_relaxed),     undecided.load(std::memory_order_relaxed)};
  }
};

inline StageTally& stage_tally() {
  static StageTally t;
  return t;
}

inline void stage_add(std::atomic<std::uint64_t> StageTally::*which, std::uint64_t k = 1) {
  (stage_tally().*which).fetch_add(k, std::memory_order_relaxed);
}

inline StageCounts stage_delta(const StageCounts& before, const StageCounts& after) {
  return {after.interval - before.interval, after.error_free - before.error_free, after.mpzf - before.mpzf,
          after.gmp - before.gmp,           after.core - before.core,             after.undecided - before.undecided};
}

}  // namespace fcv
