// fuzz/shrink.hpp — `fcv shrink`: reduce a contact set on which a method disagrees with the exact oracle to a
// minimal one that still disagrees, delta-debugging style: first the fewest contacts (the disagreeing quadruple's
// four), then the simplest numbers (each coordinate replaced, while the disagreement persists, by 0, ±1, a power of
// two, or its value rounded to fewer mantissa bits), repeated until nothing changes.
// Spatial sets (dim 3): the judge is `complete` (a grasp it leaves undecided is no disagreement), μ is kept, the 24
// coordinates are simplified the same way, each coordinate's candidates judged in one batch; a filter (necessary
// condition) disagrees only by rejecting an FC grasp.
#pragma once
#include <string>

#include "harness/registry.hpp"
#include "model/contacts.hpp"

namespace fcv::fuzz {

struct ShrinkResult {
  ContactSet set;  // four contacts; the disagreement is on quadruple 0 1 2 3
  bool exact = false, said = false;  // the oracle's verdict (exact, or complete for dim 3) and the method's
  int accepted_steps = 0;
};

// Throws std::invalid_argument when the method agrees with `exact` on every quadruple of cs.
ShrinkResult shrink(const ContactSet& cs, const Method& m);

// Writes the shrunk set as a regression contacts file (expected exact verdict in its header comments) into dir;
// returns the path.
std::string write_regression(const ShrinkResult& r, const Method& m, const std::string& dir);

}  // namespace fcv::fuzz
