// harness/queries.hpp — the grasps a comparison decides: every C(n,4) quadruple of a contact set (index = colex
// rank, so the whole-set runs' bit vectors are read directly) or a list (a seeded sample, or explicit quadruples).
#pragma once
#include <cstdint>
#include <vector>

#include "model/quad.hpp"

namespace fcv {

// Colex rank → quadruple.
Quad quad_unrank(std::uint64_t r);

// K distinct quadruples of n contacts (fewer if C(n,4) < K: then all), sorted lexicographically; deterministic.
std::vector<Quad> sample_quads(std::uint32_t n, std::uint64_t k, std::uint64_t seed);

struct Queries {
  const std::vector<Quad>* list = nullptr;  // null: every quadruple, colex order
  std::uint64_t count = 0;
  bool all() const { return list == nullptr; }
  Quad at(std::uint64_t i) const { return list ? (*list)[i] : quad_unrank(i); }
  // queries [i0, i1) as a list
  void slice(std::uint64_t i0, std::uint64_t i1, std::vector<Quad>& out) const;
};

}  // namespace fcv
