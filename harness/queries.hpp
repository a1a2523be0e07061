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

// The queries: a list; or every quadruple in colex order; or one shard of them (shard.count > 1, docs/sharding.md),
// its quadruples in lexicographic order (index i: lexicographic position start + i).
struct Queries {
  const std::vector<Quad>* list = nullptr;  // null: every quadruple (colex), or the shard
  std::uint64_t count = 0;
  Shard shard;                       // count > 1: the shard
  std::uint64_t start = 0;           // the shard's first lexicographic position
  const LexRanker* lex = nullptr;    // the shard's ranks
  std::uint32_t n = 0;               // the shard's contacts
  bool all() const { return list == nullptr && shard.all(); }
  bool sharded() const { return list == nullptr && !shard.all(); }
  bool whole_set() const { return list == nullptr; }  // every quadruple of the set or of a shard: the bulk runs
  Quad at(std::uint64_t i) const { return list ? (*list)[i] : lex ? lex->unrank(start + i) : quad_unrank(i); }
  // queries [i0, i1) as a list
  void slice(std::uint64_t i0, std::uint64_t i1, std::vector<Quad>& out) const;
};

// The quadruples of increasing query indices (a walk over a verdict vector's set bits): close indices are reached
// by stepping to the successor, far ones by unranking. Any index is answered; increasing ones are fast.
class QueryWalker {
 public:
  explicit QueryWalker(const Queries& qs) : qs_(qs) {}
  Quad at(std::uint64_t i);

 private:
  void step();
  const Queries& qs_;
  std::uint64_t i_ = ~std::uint64_t{0};
  Quad q_{};
};

}  // namespace fcv
