// fuzz/record_file.hpp — the libFuzzer differential targets' disagreement log: the file named by $FCV_FUZZ_RECORD,
// opened once for appending (nullptr when the variable is unset or empty).
#pragma once
#include <cstdio>
#include <cstdlib>

namespace fcv::fuzz {
inline std::FILE* record_file() {
  static std::FILE* f = [] {
    const char* path = std::getenv("FCV_FUZZ_RECORD");
    return path && *path ? std::fopen(path, "a") : nullptr;
  }();
  return f;
}
}  // namespace fcv::fuzz
