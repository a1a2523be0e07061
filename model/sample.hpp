// model/sample.hpp — deterministic pseudo-random numbers (SplitMix64) and random quadruples, identical on every
// machine and compiler (no <random> distributions, whose outputs are implementation-defined).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>(next() % n); }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)

 private:
  std::uint64_t s_;
};

// Four distinct indices below n (n >= 4), sorted.
inline Quad random_quad(SplitMix64& rng, std::uint32_t n) {
  Quad q;
  for (int i = 0; i < 4; ++i) {
    bool dup;
    do {
      q[i] = rng.below(n);
      dup = false;
      for (int k = 0; k < i; ++k) dup = dup || q[k] == q[i];
    } while (dup);
  }
  std::sort(q.begin(), q.end());
  return q;
}

// A fixed-seed sub-sample of n contacts (all of them when n ≥ their number), in their original order: a
// Fisher–Yates shuffle of the indices by SplitMix64(seed), the first n kept and sorted. The benchmarks' n = 100
// sets and the report's Table 1 sets.
inline ContactSet subsample(const ContactSet& cs, std::size_t n, std::uint64_t seed) {
  if (n >= cs.size()) return cs;
  std::vector<std::size_t> idx(cs.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  SplitMix64 rng(seed);
  for (std::size_t i = 0; i + 1 < idx.size(); ++i)
    std::swap(idx[i], idx[i + rng.below(static_cast<std::uint32_t>(idx.size() - i))]);
  idx.resize(n);
  std::sort(idx.begin(), idx.end());
  ContactSet s = cs;
  s.contacts.clear();
  for (auto i : idx) s.contacts.push_back(cs.contacts[i]);
  return s;
}

}  // namespace fcv
