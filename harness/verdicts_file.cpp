// harness/verdicts_file.cpp — see verdicts_file.hpp. Layout (little-endian; docs/formats.md §Verdicts):
//   "FCVVERD1"  u32 version (1)  u32 dim  u64 n  u64 queries  u32 columns  u32 flags (bit 0: quadruple list)
//   per column: u32 name length, the name (UTF-8), u8 role (0 oracle, 1 method)
//   flags bit 0: queries × 4 u32 contact indices; otherwise the queries are every quadruple in colex order
//   per column: ceil(queries / 4) bytes, verdict of query i in bits 2(i mod 4)..2(i mod 4)+1 of byte i / 4:
//   0 not FC, 1 FC, 2 failed, 3 undecided (the oracle only)
#include "harness/verdicts_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "model/contacts_io.hpp"

namespace fcv {

namespace {

void u32(std::string& b, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>(v >> (8 * k)));
}
void u64(std::string& b, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) b.push_back(static_cast<char>(v >> (8 * k)));
}
void name(std::string& b, const std::string& s, std::uint8_t role) {
  u32(b, static_cast<std::uint32_t>(s.size()));
  b += s;
  b.push_back(static_cast<char>(role));
}

// 2 bits per verdict.
std::string packed(std::uint64_t q, const std::function<unsigned(std::uint64_t)>& code) {
  std::string out((q + 3) / 4, '\0');
  for (std::uint64_t i = 0; i < q; ++i) out[i / 4] = static_cast<char>(out[i / 4] | (code(i) << (2 * (i % 4))));
  return out;
}

}  // namespace

void write_verdicts_file(const std::string& path, const ContactSet& cs, const CompareResult& r) {
  std::string h = "FCVVERD1";
  u32(h, 1);
  u32(h, static_cast<std::uint32_t>(cs.dim));
  u64(h, cs.size());
  u64(h, r.queries);
  u32(h, static_cast<std::uint32_t>(1 + r.methods.size()));
  const bool list = r.sampled || !r.query_list.empty();
  u32(h, list ? 1u : 0u);
  name(h, r.oracle->name(), 0);
  for (const auto& m : r.methods) name(h, m.method->name(), 1);
  const std::string tmp = path + ".tmp";
  std::ofstream f(tmp, std::ios::binary);
  f << h;
  if (list) {
    std::string q;
    q.reserve(16 * r.query_list.size());
    for (const Quad& x : r.query_list)
      for (std::uint32_t c : x) u32(q, c);
    f << q;
  }
  f << packed(r.queries, [&](std::uint64_t i) { return static_cast<unsigned>(r.oracle_verdicts[i]); });
  for (const auto& m : r.methods)
    f << packed(r.queries, [&](std::uint64_t i) {
      return m.verdict_fc.get(i) ? 1u : m.verdict_failed.get(i) ? (m.method == r.oracle ? 3u : 2u) : 0u;
    });
  f.close();
  if (!f) throw InputError(path, 0, "cannot write file");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path, 0, "cannot write file");
}

}  // namespace fcv
