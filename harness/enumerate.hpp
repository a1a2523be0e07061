// harness/enumerate.hpp — the FC quadruples of one method on one contact set, in lexicographic order: what
// `fcv enumerate` writes (docs/cli.md §enumerate) and `fcv.enumerate` returns (docs/python.md). Contract: every
// quadruple of the set (or of the shard's anchors) that the method decides FC is passed to `write` once, in
// lexicographic order; those it leaves failed or undecided are counted, never written and never dropped silently.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"

namespace fcv {

struct EnumerateCounts {
  std::uint64_t undecided = 0;  // failed or without a certified answer (the FC ones are the caller's to count)
};

// Three paths, one order: a method's own streaming enumeration (FINDINTS), its whole-set bit vector, or batches
// of 4096 quadruples through `decide` (every method on a shard, and those with neither).
EnumerateCounts enumerate_fc(const Method& m, const ContactSet& cs, Shard shard, bool progress,
                             const std::function<void(const Quad&)>& write);

// The line a caller prints about `undecided` quadruples of `m` ("N quadruples undecided (why), not listed").
std::string undecided_message(const Method& m, std::uint64_t undecided);

}  // namespace fcv
