// report/report_text.hpp — the number formatting the report's 2D and 3D parts share (report/report.cpp,
// report/report3d.cpp): printf formats, thousands separators, percentages. Deterministic: the same numbers give
// the same bytes (snprintf in the "C" locale the programs run in).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace fcv::report_text {

inline std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

inline std::string num(std::uint64_t x) {  // 1234567 -> 1,234,567
  std::string s = std::to_string(x), o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i && (s.size() - i) % 3 == 0) o += ',';
    o += s[i];
  }
  return o;
}

// 100·a/q with the given printf format ("-" when q is 0)
inline std::string pct(std::uint64_t a, std::uint64_t q, const char* f) {
  return q ? fmt(f, 100.0 * double(a) / double(q)) : "-";
}

}  // namespace fcv::report_text
