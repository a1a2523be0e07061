// harness/queries.cpp — see queries.hpp.
#include "harness/queries.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "model/sample.hpp"

namespace fcv {

namespace {
// C(x, m) in 64 bits, for x below 2^16 (every product below fits; each division is exact)
std::uint64_t small_binom(std::uint64_t x, int m) {
  if (x < static_cast<std::uint64_t>(m)) return 0;
  std::uint64_t c = 1;
  for (int i = 1; i <= m; ++i) c = c * (x - static_cast<std::uint64_t>(m) + static_cast<std::uint64_t>(i)) / static_cast<std::uint64_t>(i);
  return c;
}
}  // namespace

Quad quad_unrank(std::uint64_t r) {
  Quad q{};
  for (int m = 4; m >= 1; --m) {
    std::uint64_t x;
    if (r < (std::uint64_t{1} << 58)) {  // a floating-point estimate of the largest x with C(x, m) <= r, corrected
      const double fact[] = {1, 1, 2, 6, 24};
      x = static_cast<std::uint64_t>(std::pow(static_cast<double>(r) * fact[m], 1.0 / m)) + static_cast<std::uint64_t>(m) - 1;
      while (x >= static_cast<std::uint64_t>(m) && small_binom(x, m) > r) --x;
      while (small_binom(x + 1, m) <= r) ++x;
      if (x < static_cast<std::uint64_t>(m) - 1) x = static_cast<std::uint64_t>(m) - 1;
    } else {
      // largest x with C(x, m) <= r
      std::uint64_t lo = static_cast<std::uint64_t>(m) - 1, hi = lo + 1;
      while (binom(hi, static_cast<unsigned>(m)) <= r) hi *= 2;
      while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        if (binom(mid, static_cast<unsigned>(m)) <= r) lo = mid;
        else hi = mid;
      }
      x = lo;
    }
    q[static_cast<std::size_t>(m - 1)] = static_cast<std::uint32_t>(x);
    r -= r < (std::uint64_t{1} << 58) ? small_binom(x, m) : binom(x, static_cast<unsigned>(m));
  }
  return q;
}

std::vector<Quad> sample_quads(std::uint32_t n, std::uint64_t k, std::uint64_t seed) {
  const std::uint64_t total = quad_count(n);
  std::vector<Quad> out;
  if (k >= total) {
    for (std::uint64_t r = 0; r < total; ++r) out.push_back(quad_unrank(r));
  } else {
    SplitMix64 rng(seed);
    std::set<Quad> seen;
    while (seen.size() < k) seen.insert(random_quad(rng, n));
    out.assign(seen.begin(), seen.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
// The next quadruple of n in lexicographic order: the highest entry that can grow grows, those above follow it.
void lex_successor(Quad& q, std::uint32_t n) {
  int t = 3;
  while (q[static_cast<std::size_t>(t)] + (3 - static_cast<std::uint32_t>(t)) + 1 >= n) --t;  // q[t] at its largest
  ++q[static_cast<std::size_t>(t)];
  for (int u = t + 1; u < 4; ++u) q[static_cast<std::size_t>(u)] = q[static_cast<std::size_t>(u - 1)] + 1;
}
// The next in colex order: the lowest entry that can grow grows, those below reset.
void colex_successor(Quad& q) {
  for (std::size_t t = 0; t < 4; ++t)
    if (t == 3 || q[t] + 1 < q[t + 1]) {
      ++q[t];
      for (std::size_t u = 0; u < t; ++u) q[u] = static_cast<std::uint32_t>(u);
      return;
    }
}
}  // namespace

void Queries::slice(std::uint64_t i0, std::uint64_t i1, std::vector<Quad>& out) const {
  out.clear();
  if (list) {
    out.assign(list->begin() + static_cast<std::ptrdiff_t>(i0), list->begin() + static_cast<std::ptrdiff_t>(i1));
    return;
  }
  if (i0 >= i1) return;
  out.reserve(i1 - i0);
  if (lex) {  // the lexicographic successor: the highest entry that can grow grows, those above follow it
    Quad q = lex->unrank(start + i0);
    out.push_back(q);
    for (std::uint64_t i = i0 + 1; i < i1; ++i) lex_successor(q, n), out.push_back(q);
    return;
  }
  Quad q = quad_unrank(i0);
  out.push_back(q);
  for (std::uint64_t i = i0 + 1; i < i1; ++i) colex_successor(q), out.push_back(q);
}

void QueryWalker::step() {
  if (qs_.lex) lex_successor(q_, qs_.n);
  else colex_successor(q_);
  ++i_;
}

Quad QueryWalker::at(std::uint64_t i) {
  if (qs_.list) return (*qs_.list)[i];
  if (i_ != ~std::uint64_t{0} && i >= i_ && i - i_ <= 64) {
    while (i_ < i) step();
    return q_;
  }
  q_ = qs_.at(i);
  i_ = i;
  return q_;
}

}  // namespace fcv
