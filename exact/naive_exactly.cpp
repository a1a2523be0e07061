// exact/naive_exactly.cpp — methods `naive`, `naive-ld`, `naive-fma` and `naive-corrected` (float/naive*.cpp)
// evaluated exactly: the same code (algo/naive_algorithm.hpp) on CGAL::Mpzf, exact multiprecision dyadic floats
// (every double is one). The algorithm uses +, −, × and comparisons only, so nothing is rounded. Contract: decides
// FC (the algorithm's answer, evaluated exactly; attribution of the naive variants' faults).
//
// Shards (docs/sharding.md) take a second route to the same answers, without an Mpzf evaluation per fault: every
// quantity the algorithm tests is the sign of an orientation determinant of the exact wrenches. With S_abc =
// sign det(w_a, w_b, w_c) over the quadruple's positions 0…3: half_space(w1, w2, w3) tests S_012 and flips when it
// is negative, so dot(h12, −w4) has the sign −σ·S_013 (σ = −1 if S_012 < 0, else 1); half_space(w1, w3, w2) tests
// det(w1, w3, w2) = −S_012, so dot(h13, −w4) has the sign −τ·S_023 (τ = −1 if S_012 > 0, else 1); half_space(w2,
// w3, w1) tests det(w2, w3, w1) = S_012, so dot(h23, −w4) has the sign −σ·S_123; the flat-cone case is S_012 = 0.
// exact/planar_fc_memo's lexicographic sign table (or, above its memory share, exact/pencils.hpp) holds every S
// exactly; LexSignTable::run_shard_naive (Pencils::run_shard_naive) applies the rule, SignTable::run_all_naive likewise for the whole set in colex order. tests/test_shards.cpp checks the two routes agree on every quadruple of the corpus objects it runs.
#include <CGAL/Mpzf.h>

#include "exact/planar_exactly.hpp"
#include "exact/planar_fc_memo.hpp"
#include "model/wrench.hpp"

namespace {
#include "algo/naive_algorithm.hpp"

template <bool Corrected>
bool exactly(const fcv::ContactSet& cs, const fcv::Quad& q) {
  using E = CGAL::Mpzf;
  const auto& c = cs.contacts;
  return naive_fc<E, Corrected>(planar_wrench<E>(c[q[0]]), planar_wrench<E>(c[q[1]]), planar_wrench<E>(c[q[2]]),
                                planar_wrench<E>(c[q[3]]));
}
}  // namespace

namespace fcv::ex {
bool naive_exactly(const ContactSet& cs, const Quad& q) { return exactly<false>(cs, q); }
bool naive_corrected_exactly(const ContactSet& cs, const Quad& q) { return exactly<true>(cs, q); }
void naive_exactly_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  SignTable(exact_wrench_exprs(cs)).run_all_naive(false, out, progress);
}
void naive_corrected_exactly_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  SignTable(exact_wrench_exprs(cs)).run_all_naive(true, out, progress);
}
void naive_exactly_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress) {
  naive_exact_shard(exact_wrench_exprs(cs), false, shard, out, progress);
}
void naive_corrected_exactly_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress) {
  naive_exact_shard(exact_wrench_exprs(cs), true, shard, out, progress);
}
}  // namespace fcv::ex
