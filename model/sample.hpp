// model/sample.hpp — deterministic pseudo-random numbers (SplitMix64) and random quadruples, identical on every
// machine and compiler (no <random> distributions, whose outputs are implementation-defined).
#pragma once
#include <algorithm>
#include <cstdint>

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

}  // namespace fcv
