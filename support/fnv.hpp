// support/fnv.hpp — FNV-1a, 64 bits: the digests that tie a shard's partial result to its input (a contact set's
// numbers, a gate config's text, a report's options). Not cryptographic: it tells runs apart, it does not
// authenticate them. Written here because it is eight lines and no dependency fcv has offers it.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace fcv {

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void mix(const void* p, std::size_t k) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < k; ++i) h = (h ^ b[i]) * 0x100000001b3ULL;
  }
  void mix(const std::string& s) { mix(s.data(), s.size()); }
  std::string hex() const {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
  }
};

}  // namespace fcv
