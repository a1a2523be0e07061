// exact/pencils.hpp — the exact angular pencils of FINDINTS' exact engine (exact/findints_exact.cpp), as an
// orientation oracle in O(n²) memory. Source: thesis ch. IV §4.3 (the lines through an apex, sorted once), decided
// exactly as docs/exact-tier.md describes. Contract: every orientation sign det(w_a, w_b, w_c) of the wrenches,
// exactly, from n ranks per apex.
//
// For each apex c, the lines span(w_c, w_x), x ≠ c, are sorted into their exact angular order about w_c. Projected
// along w_c, w_x becomes a plane vector g_x (sign det(w_c, w_x, w_y) is the sign of g_x × g_y; g_x = 0 when
// w_x ∥ w_c). With a reference line r (the first x with g_x ≠ 0), h_x = ±1 picks the representative u_x = h_x g_x
// in the closed upper half plane of g_r (the ray along g_r on r's line itself), and pos_x is the rank of u_x's
// angle in [0, π), equal angles (one line) sharing a rank. Then, exactly,
//     sign det(w_c, w_x, w_y) = h_x · h_y · sign(pos_y − pos_x)        (h = 0 when g = 0)
// (two vectors of angles ψ_x < ψ_y in [0, π) have a positive cross product). One row of n ranks per apex replaces
// the n² orientation signs with that apex; it is built with O(n lg n) exact signs (exact/planar_fc_memo's
// Orientations: interval filter, then the equal-force rule or Mpzf), O(n² lg n) for all apexes.
//
// The shard runs below are the route of `exact` (and of the float-wrench reference and the naive variants' exact
// evaluation) when the C(n,3)-byte lexicographic sign table would not fit --max-memory (docs/sharding.md §Count
// mode): 5 n² bytes instead of n³/6. They then share this code with findints-exact.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "model/method.hpp"
#include "model/quad.hpp"
#include "model/wrench.hpp"

namespace fcv::ex {

class Pencils {
 public:
  explicit Pencils(const std::vector<PlanarWrenchExpr>& w);
  std::uint32_t size() const { return n_; }
  std::uint32_t pos(std::uint32_t c, std::uint32_t x) const { return pos_[static_cast<std::size_t>(c) * n_ + x]; }
  int h(std::uint32_t c, std::uint32_t x) const { return h_[static_cast<std::size_t>(c) * n_ + x]; }
  std::uint32_t groups(std::uint32_t c) const { return groups_[c]; }  // distinct lines in c's pencil
  // sign det(w_a, w_b, w_c), any three distinct indices
  int sign(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const std::uint32_t pb = pos(a, b), pc = pos(a, c);
    return h(a, b) * h(a, c) * (pc > pb ? 1 : pc < pb ? -1 : 0);
  }
  // The quadruples of one shard, lexicographic, one bit each: FC (positive span, exact/planar_fc_memo.hpp
  // fc_from_signs), or the naive algorithm's answer on the exact signs (exact/naive_exactly.cpp).
  void run_shard(Shard shard, BitVec& out, const Progress& progress) const;
  void run_shard_naive(Shard shard, bool corrected, BitVec& out, const Progress& progress) const;
  static std::uint64_t bytes(std::uint64_t n) { return 5 * n * n + 4 * n; }

 private:
  template <class Decide>
  void run_shard_by(Shard shard, BitVec& out, const Progress& progress, Decide decide) const;
  std::uint32_t n_;
  std::vector<std::uint32_t> pos_;     // pos_[c·n + x]: rank of x's line in the pencil of c
  std::vector<std::int8_t> h_;         // h_[c·n + x]: the representative's sign, 0 when w_x ∥ w_c
  std::vector<std::uint32_t> groups_;  // number of distinct lines in each pencil
};

// The pencils of these wrenches, kept for the next calls with the same wrenches (two entries, safe across threads).
std::shared_ptr<const Pencils> pencils_of(const std::vector<PlanarWrenchExpr>& w);

}  // namespace fcv::ex
