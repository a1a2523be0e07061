// algo/nsc_filter.hpp — what seed 000's filter (algo/nsc_filter_algorithm.hpp) answers, for every evaluation of it:
// the variants (the paper's text, fcv's corrections), the outcome of one grasp (which test and branch decided), and
// the tests' ideal condition. The float evaluations are float/nsc_filter.hpp, the exact ones exact/nsc_filter_exact.hpp.
#pragma once
#include <cstdint>
#include <string>

namespace fcv::flt {

enum class NscVariant { Faithful, Corrected };

struct NscOutcome {
  bool pass;         // true: all five tests passed (undecided); false: rejected (not FC, if the filter is sound)
  std::int8_t test;  // -1 all five passed; 0 the force test; 1..4 the torque test with the origin at contact q[test-1]
  const char* branch;  // static string: the sub-case that decided (see the algorithm header); for a pass, the
                       // sub-case that passed the last test
  // exact evaluation only: CORE::Expr failed on this grasp (its process ended: exact/isolated_worker.hpp), so the
  // exact evaluation has no answer. It is reported as a pass — the filter rejects nothing it has not decided, which
  // keeps a necessary condition sound — and counted apart (model/stage_tally.hpp: stage `undecided`).
  bool undecided = false;
};


// "test 1 (forces) / BRANCH", "test K (torques at pJ) / BRANCH", or "passed": how tables tally soundness violations.
inline std::string nsc_outcome_text(const NscOutcome& o) {
  if (o.pass) return "passed";
  return (o.test == 0 ? std::string("test 1 (forces)")
                      : "test " + std::to_string(o.test + 1) + " (torques at p" + std::to_string(o.test) + ")") +
         " / " + o.branch;
}

// The ideal necessary condition of §3.1, decided exactly (CORE::Expr) without the paper's machinery:
// force = the four closed quadratic cones positively span R³ (decided in the dual: the four closed caps of half angle
// 90° − θ around the normals have no common point; needs μ > 0); torque[j] = the exact torque sets of the other three
// contacts, origin at contact q[j], positively span R³ (generic test on their generators). A grasp that is FC passes
// all five; the corrected filter must pass every grasp this passes.
struct NscIdeal {
  bool force;
  bool torque[4];
};
}  // namespace fcv::flt
