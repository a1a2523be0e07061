// model/quad_list_io.hpp — quadruple lists (docs/formats.md §Quadruple lists): the text form (`i j k l` per line)
// and the binary form (`FCVQUAD1`: a 32-byte header, then four little-endian indices of 2 or 4 bytes per
// quadruple), written by `fcv enumerate --format text|bin` and read by `fcv classify --quads` (either form, told
// apart by the magic) and scripts/fcv_verdicts.py.
// The writer buffers whole quadruples and writes in large blocks: the binary form runs at the enumerator's speed,
// the text form at the speed of its decimal formatting. Every defect of a read file raises InputError (FILE:LINE).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "model/quad.hpp"

namespace fcv {

enum class QuadListFormat { Text, Binary };

inline constexpr char kQuadListMagic[9] = "FCVQUAD1";
inline constexpr std::uint64_t kQuadListIncomplete = ~std::uint64_t{0};  // the count of a file not yet closed

class QuadListWriter {
 public:
  // Throws InputError(path, 0, "cannot write file") when the file cannot be created.
  QuadListWriter(const std::string& path, std::uint64_t n, QuadListFormat format);
  ~QuadListWriter();
  QuadListWriter(const QuadListWriter&) = delete;
  QuadListWriter& operator=(const QuadListWriter&) = delete;

  void put(const Quad& q) {
    if (used_ + kMaxRecord > buf_.size()) flush();
    if (format_ == QuadListFormat::Binary) put_binary(q);
    else put_text(q);
    ++count_;
  }
  // Writes what is buffered and, for the binary form, the count into the header. Throws InputError when the disk
  // refused a write (full, or gone).
  void close();
  std::uint64_t count() const { return count_; }

 private:
  static constexpr std::size_t kMaxRecord = 64;
  void flush();
  void put_binary(const Quad& q);
  void put_text(const Quad& q);

  std::string path_;
  std::FILE* f_ = nullptr;
  QuadListFormat format_;
  unsigned width_ = 2;  // bytes per index in the binary form
  std::vector<unsigned char> buf_;
  std::size_t used_ = 0;
  std::uint64_t count_ = 0;
  bool failed_ = false;
};

// A quadruple list of either form, for a contacts file of n contacts (indices checked against n).
std::vector<Quad> read_quad_list(const std::string& path, std::uint32_t n);

}  // namespace fcv
