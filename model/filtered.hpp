// model/filtered.hpp — the one filtered evaluation of fcv's exact tier (docs/exact-tier.md §Filters), in the manner of
// CGAL's Filtered_predicate: a fast stage run under upward rounding (CGAL::Protect_FPU_rounding: interval bounds are
// enclosures) that returns a certain answer or nothing, then an exact stage that always answers; the stage that
// decided is tallied (model/stage_tally.hpp), so every exact path reports how its answers were reached.
// One quadruple or sign at a time (filtered), or a whole batch whose fast stage runs under one rounding guard
// (filtered_batch: the sign tables and FINDINTS' flags). The exact stage may tally itself (Stage tally = none) when
// it has stages of its own (error-free, then Mpzf; CORE, or undecided when CORE fails).
#pragma once
#include <CGAL/FPU.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "model/stage_tally.hpp"

namespace fcv {

using StageCounter = std::atomic<std::uint64_t> StageTally::*;

// fast() → std::optional<R> under upward rounding; exact() → R; exact_stage: the counter of exact() (null: exact()
// tallies itself).
template <class Fast, class Exact>
auto filtered(Fast&& fast, Exact&& exact, StageCounter exact_stage) -> decltype(exact()) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    if (auto r = fast()) {
      stage_add(&StageTally::interval);
      return *r;
    }
  }
  if (exact_stage) stage_add(exact_stage);
  return exact();
}

// The batch form: fast(i) for every i < n under one rounding guard, returning false when uncertain (it stores its
// answer itself); then exact(i) for the uncertain ones, in order.
template <class Fast, class Exact>
void filtered_batch(std::uint64_t n, Fast&& fast, Exact&& exact, StageCounter exact_stage) {
  thread_local std::vector<std::uint64_t> uncertain;  // reused (FINDINTS calls this per anchor pair); so exact()
                                                      // must not call filtered_batch itself
  uncertain.clear();
  {
    CGAL::Protect_FPU_rounding<true> guard;
    for (std::uint64_t i = 0; i < n; ++i)
      if (!fast(i)) uncertain.push_back(i);
  }
  stage_add(&StageTally::interval, n - uncertain.size());
  if (exact_stage) stage_add(exact_stage, uncertain.size());
  for (std::uint64_t i : uncertain) exact(i);
}

// A sign from an interval test: -1, 0, 1, or nothing (2 in the older int convention).
inline std::optional<int> certain_sign(int s) { return s == 2 ? std::nullopt : std::optional<int>(s); }

}  // namespace fcv
