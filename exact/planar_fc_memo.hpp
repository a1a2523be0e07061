// exact/planar_fc_memo.hpp — method `exact`: the fast path of the exact positive-span decision.
// Source: docs/background.md / seed 004 Lemma 1: four wrenches positively span R³ ⇔ their four signed cofactors
// (−1)^i det(W without row i) are non-zero and of one sign. Contract: decides FC, planar frictionless, four contacts.
//
// Every cofactor is the orientation sign of a triple of wrenches, so the decision of a quadruple only needs the
// signs of its four triples. SignTable computes sign det(w_i, w_j, w_k) once for every triple i<j<k (O(n³) exact
// signs), and classifying all C(n,4) quadruples is then O(n⁴) table look-ups. Each sign is exact:
//   1. interval filter (CGAL::Interval_nt, directed rounding) on the determinant, with every torque taken about
//      the least-squares centre o of the lines of action and enclosed tightly (computed exactly, then rounded
//      outwards). Taking torques about o is a column operation, so no sign changes; a circle's contacts, whose
//      wrenches lie close to one plane, then have tiny torques and the filter decides 99.9 % of their triples
//      (about the origin it decided 15 %);
//   2. the equal-force rule: when two contacts share a normal (one side of a polygon) the determinant is
//      (τ_i − τ_j)·(f_j × f_k), whose two signs are exact from the enclosures and an error-free 2×2 product;
//   3. otherwise an exact re-evaluation with CGAL::Mpzf (multiprecision dyadic floats: the inputs are doubles,
//      so +, −, × are exact).
// tests/test_agreement.cpp checks every sign of the table against rational determinants.
// No decimal strings, no square roots, no division. Shares no code with the plain path (planar_fc_gmp).
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/contacts.hpp"
#include "model/method.hpp"
#include "model/quad.hpp"
#include "model/wrench.hpp"

namespace fcv::ex {

struct SignStats {
  std::uint64_t signs = 0;      // orientation signs computed
  std::uint64_t fallbacks = 0;  // of which neither the interval filter nor the equal-force rule could decide (Mpzf)
  std::uint64_t equal_forces = 0;  // decided by the equal-force rule (SignTable only)
};

// Exact sign of det(rows a, b, c) of three planar wrenches.
int orientation(const PlanarWrenchExpr& a, const PlanarWrenchExpr& b, const PlanarWrenchExpr& c,
                SignStats* stats = nullptr);

// The tightest interval [lo, hi] of doubles around the exact torque about o, a·b − c·d − o_x f_y + o_y f_x
// (evaluated exactly, then rounded outwards), so tiny torques are still told from zero.
std::array<double, 2> torque_enclosure(const PlanarWrenchExpr& w, double ox = 0, double oy = 0);
// The point o minimising the sum of squared torques about o (in double; used only to make torques small).
std::array<double, 2> least_squares_centre(const std::vector<PlanarWrenchExpr>& w);

// Four wrenches positively span R³, decided from their four orientation signs.
inline bool fc_from_signs(int s123, int s023, int s013, int s012) {
  return s123 != 0 && s023 == -s123 && s013 == s123 && s012 == -s123;
}

// The two decisions of a quadruple from its four orientation signs S_012, S_013, S_023, S_123 (indices are positions
// in the quadruple), shared by every layout of the signs (SignTable, LexSignTable, exact/pencils.hpp): positive
// span, and the thesis' naive algorithm evaluated on exact signs (exact/naive_exactly.cpp derives it: σ = −1 if
// S_012 < 0 else 1, τ = −1 if S_012 > 0 else 1; FC ⇔ σS_013 < 0, τS_023 < 0 and σS_123 < 0, and the corrected
// reading also needs S_012 ≠ 0). Both are false when S_123 = 0.
struct SpanRule {
  bool operator()(int s012, int s013, int s023, int s123) const {
    return (s123 != 0) & (s023 == -s123) & (s013 == s123) & (s012 == -s123);
  }
};
struct NaiveRule {
  bool corrected = false;
  bool operator()(int s012, int s013, int s023, int s123) const {
    const int sigma = s012 < 0 ? -1 : 1, tau = s012 > 0 ? -1 : 1;
    return !(corrected && s012 == 0) & (sigma * s013 < 0) & (tau * s023 < 0) & (sigma * s123 < 0);
  }
};

// The orientation predicate sign det(w_i, w_j, w_k) in its stages, for callers that lay the signs out
// themselves (SignTable; findints-exact's per-apex blocks): torques about the least-squares centre, enclosed;
// cross(j, k) and filtered_sign(c, i) are the interval filter (the caller holds CGAL::Protect_FPU_rounding<true>),
// filtered_sign returns 2 when the interval contains 0 without being 0; exact_sign (default rounding) decides such
// a triple by the equal-force rule or Mpzf. The wrenches must outlive the object.
class Orientations {
 public:
  explicit Orientations(const std::vector<PlanarWrenchExpr>& w);
  struct Cross {  // an interval enclosure of w_j × w_k
    double lo[3], hi[3];
  };
  Cross cross(std::uint32_t j, std::uint32_t k) const;
  int filtered_sign(const Cross& c, std::uint32_t i) const;  // sign of w_i · c, or 2
  int exact_sign(std::uint32_t i, std::uint32_t j, std::uint32_t k, SignStats& stats) const;

 private:
  const std::vector<PlanarWrenchExpr>& w_;
  std::vector<std::array<double, 2>> tau_;  // torque enclosures about the centre
};

class SignTable {
 public:
  explicit SignTable(const std::vector<PlanarWrenchExpr>& w);
  // i < j < k
  int sign(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return s_[c3_[k] + c2_[j] + i];
  }
  std::uint32_t size() const { return n_; }
  const SignStats& stats() const { return stats_; }
  bool fc(const Quad& q) const {
    return fc_from_signs(sign(q[1], q[2], q[3]), sign(q[0], q[2], q[3]), sign(q[0], q[1], q[3]),
                         sign(q[0], q[1], q[2]));
  }
  // Every quadruple in colex order, one bit each.
  void run_all(BitVec& out, const Progress& progress) const;
  // Every quadruple decided by the thesis' naive algorithm on these exact signs (see LexSignTable::run_shard_naive).
  void run_all_naive(bool corrected, BitVec& out, const Progress& progress) const;

 private:
  template <class Decide>
  void run_all_by(BitVec& out, const Progress& progress, Decide decide) const;

 public:

 private:
  struct Triple {
    std::uint32_t i, j, k;
  };
  Triple unrank3(std::uint64_t r) const {  // (i, j, k) of colex rank r
    const auto k = static_cast<std::uint32_t>(std::upper_bound(c3_.begin(), c3_.end(), r) - c3_.begin() - 1);
    const std::uint64_t rest = r - c3_[k];
    const auto j = static_cast<std::uint32_t>(std::upper_bound(c2_.begin(), c2_.end(), rest) - c2_.begin() - 1);
    return {static_cast<std::uint32_t>(rest - c2_[j]), j, k};
  }
  std::uint32_t n_;
  std::vector<std::uint64_t> c2_, c3_;
  std::vector<std::int8_t> s_;
  SignStats stats_;
};

// The same signs laid out in lexicographic order of the triples (a, b, c): for a fixed pair (a, b) the signs of
// every c > b are one contiguous row, so the quadruples of an anchor (i, j) in lexicographic order read four rows
// sequentially — the layout of a shard (docs/sharding.md), whose quadruples run in lexicographic order. Built in
// parallel over a; det(w_a, w_b, w_c) = w_c · (w_a × w_b), one cross product per row.
class LexSignTable {
 public:
  explicit LexSignTable(const std::vector<PlanarWrenchExpr>& w);
  const std::int8_t* row(std::uint32_t a, std::uint32_t b) const {  // row[c] = sign det(w_a, w_b, w_c), c > b
    return s_.data() + (c3_[n_] - c3_[n_ - a] + c2_[n_ - 1 - a] - c2_[n_ - b]) - (b + 1);
  }
  // The quadruples of one shard (shard.count > 1), lexicographic, one bit each.
  void run_shard(Shard shard, BitVec& out, const Progress& progress) const;
  // The same shard decided by the thesis' naive algorithm (algo/naive_algorithm.hpp) on these exact signs: its
  // exact evaluation, for the attribution of the naive variants' faults (exact/naive_exactly.cpp derives it).
  void run_shard_naive(Shard shard, bool corrected, BitVec& out, const Progress& progress) const;

 private:
  template <class Decide>
  void run_shard_by(Shard shard, BitVec& out, const Progress& progress, Decide decide) const;
  std::uint32_t n_;
  std::vector<std::uint64_t> c2_, c3_;
  std::vector<std::int8_t> s_;
};

// The route of the shard runs below: the lexicographic sign table when its C(n,3) bytes take at most a quarter of
// --max-memory (support/memory.hpp; two tables then fit in half of it), else the O(n²) pencils of exact/pencils.hpp
// (docs/sharding.md §Count mode). force_sign_route: 0 automatic, 1 the table, 2 the pencils (tests).
bool lex_table_fits(std::uint64_t n);
void force_sign_route(int route);

// The lexicographic sign table of these wrenches, kept for the next calls with the same wrenches (the shards of one
// compare share it; the two most recent tables are kept, safe across threads).
std::shared_ptr<const LexSignTable> lex_sign_table(const std::vector<PlanarWrenchExpr>& w);
// One shard of planar_fc_exact_all (by the route above).
void planar_fc_exact_shard(const std::vector<PlanarWrenchExpr>& w, Shard shard, BitVec& out, const Progress& progress);
// One shard decided by the thesis' naive algorithm on the exact signs of w (the same route).
void naive_exact_shard(const std::vector<PlanarWrenchExpr>& w, bool corrected, Shard shard, BitVec& out,
                       const Progress& progress);

// Every orientation sign of the whole set computed once, in the sign table's stages and order, and discarded: the
// stage tallies of `exact`'s table without its C(n,3) bytes (the report's tier statistics, which no shard or chunk
// of a run can give: docs/sharding.md §Report shards).
SignStats orientation_signs_once(const std::vector<PlanarWrenchExpr>& w);

bool planar_fc_exact(const ContactSet& cs, const Quad& q);
// The exact decision on four given wrenches.
inline bool planar_fc_exact_given(const PlanarWrenchExpr& w0, const PlanarWrenchExpr& w1, const PlanarWrenchExpr& w2,
                                  const PlanarWrenchExpr& w3) {
  return fc_from_signs(orientation(w1, w2, w3), orientation(w0, w2, w3), orientation(w0, w1, w3),
                       orientation(w0, w1, w2));
}
void planar_fc_exact_all(const ContactSet& cs, BitVec& out, const Progress& progress, SignStats* stats = nullptr);
// The same exact decision on given wrenches (for example a float method's rounded wrenches).
void planar_fc_exact_all(const std::vector<PlanarWrenchExpr>& w, BitVec& out, const Progress& progress,
                         SignStats* stats = nullptr);

Method make_exact();  // the method `exact`, the planar judge

}  // namespace fcv::ex
