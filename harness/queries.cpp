// harness/queries.cpp — see queries.hpp.
#include "harness/queries.hpp"

#include <algorithm>
#include <set>

#include "model/sample.hpp"

namespace fcv {

Quad quad_unrank(std::uint64_t r) {
  Quad q{};
  for (int m = 4; m >= 1; --m) {
    std::uint64_t x = static_cast<std::uint64_t>(m) - 1;
    // largest x with C(x, m) <= r
    std::uint64_t lo = x, hi = x + 1;
    while (binom(hi, static_cast<unsigned>(m)) <= r) hi *= 2;
    while (hi - lo > 1) {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      if (binom(mid, static_cast<unsigned>(m)) <= r) lo = mid;
      else hi = mid;
    }
    q[static_cast<std::size_t>(m - 1)] = static_cast<std::uint32_t>(lo);
    r -= binom(lo, static_cast<unsigned>(m));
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

void Queries::slice(std::uint64_t i0, std::uint64_t i1, std::vector<Quad>& out) const {
  out.clear();
  if (list) {
    out.assign(list->begin() + static_cast<std::ptrdiff_t>(i0), list->begin() + static_cast<std::ptrdiff_t>(i1));
    return;
  }
  if (i0 >= i1) return;
  out.reserve(i1 - i0);
  Quad q = quad_unrank(i0);  // then the colex successor: the lowest entry that can grow grows, those below reset
  out.push_back(q);
  for (std::uint64_t i = i0 + 1; i < i1; ++i) {
    for (std::size_t t = 0; t < 4; ++t)
      if (t == 3 || q[t] + 1 < q[t + 1]) {
        ++q[t];
        for (std::size_t u = 0; u < t; ++u) q[u] = static_cast<std::uint32_t>(u);
        break;
      }
    out.push_back(q);
  }
}

}  // namespace fcv
