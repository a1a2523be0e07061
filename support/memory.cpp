// support/memory.cpp — see memory.hpp.
#include "support/memory.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fcv {

namespace {
std::uint64_t g_limit = 0;

std::uint64_t physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{16} << 30;  // unknown: 16 GiB
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}
}  // namespace

void set_memory_limit(std::uint64_t bytes) { g_limit = bytes; }

std::uint64_t memory_limit() { return g_limit ? g_limit : physical_memory(); }

std::optional<std::uint64_t> parse_size(const std::string& text) {
  if (text.empty() || text.size() > 40) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || v <= 0) return std::nullopt;
  std::string unit(end);
  if (unit.size() == 3 && unit.substr(1) == "iB") unit = unit.substr(0, 1);
  else if (unit.size() == 2 && unit[1] == 'B') unit = unit.substr(0, 1);
  else if (unit == "B") unit.clear();
  double scale = 1;
  if (unit == "K" || unit == "k") scale = 0x1p10;
  else if (unit == "M") scale = 0x1p20;
  else if (unit == "G") scale = 0x1p30;
  else if (unit == "T") scale = 0x1p40;
  else if (!unit.empty()) return std::nullopt;
  const double b = std::floor(v * scale);
  if (b < 1 || b >= 0x1p63) return std::nullopt;
  return static_cast<std::uint64_t>(b);
}

std::string size_text(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024 && u < 5) v /= 1024, ++u;
  char b[32];
  if (u == 0) std::snprintf(b, sizeof b, "%llu B", static_cast<unsigned long long>(bytes));
  else std::snprintf(b, sizeof b, "%.1f %s", v, units[u]);
  return b;
}

}  // namespace fcv
