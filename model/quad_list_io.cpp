// model/quad_list_io.cpp — see quad_list_io.hpp.
#include "model/quad_list_io.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "model/contacts_io.hpp"

namespace fcv {

namespace {

constexpr std::size_t kBuffer = std::size_t{1} << 22;  // 4 MiB per write
constexpr std::size_t kHeader = 32;

void store_le(unsigned char* p, std::uint64_t v, unsigned bytes) {
  for (unsigned b = 0; b < bytes; ++b) p[b] = static_cast<unsigned char>(v >> (8 * b));
}

std::uint64_t load_le(const unsigned char* p, unsigned bytes) {
  std::uint64_t v = 0;
  for (unsigned b = 0; b < bytes; ++b) v |= std::uint64_t{p[b]} << (8 * b);
  return v;
}

// Text: as the writer promises none, the reader accepts comments, blank lines, any order and repeats.
std::vector<Quad> read_text(std::istream& f, const std::string& path, std::uint32_t n) {
  std::vector<Quad> qs;
  std::string line;
  long ln = 0;
  while (std::getline(f, line)) {
    ++ln;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::vector<long long> v;
    std::string tok;
    while (ss >> tok) {
      if (tok.size() > 9 || tok.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(path, ln, "bad index '" + tok.substr(0, 20) + "'");
      v.push_back(std::stoll(tok));
    }
    if (v.empty()) continue;
    if (v.size() != 4) throw InputError(path, ln, "a quadruple line has 4 indices, this one " + std::to_string(v.size()));
    for (auto x : v)
      if (x >= n) throw InputError(path, ln, "index " + std::to_string(x) + " out of range (n = " + std::to_string(n) + ")");
    if (!(v[0] < v[1] && v[1] < v[2] && v[2] < v[3])) throw InputError(path, ln, "indices must satisfy i < j < k < l");
    qs.push_back(Quad{static_cast<std::uint32_t>(v[0]), static_cast<std::uint32_t>(v[1]),
                      static_cast<std::uint32_t>(v[2]), static_cast<std::uint32_t>(v[3])});
  }
  return qs;
}

// Binary: the header (line 0 in messages) and then record K (1-based, reported as the "line").
std::vector<Quad> read_binary(std::istream& f, const std::string& path, std::uint32_t n) {
  unsigned char h[kHeader];
  if (!f.read(reinterpret_cast<char*>(h), kHeader)) throw InputError(path, 0, "binary quadruple list: header cut short");
  const std::uint64_t version = load_le(h + 8, 4), width = load_le(h + 12, 4), fn = load_le(h + 16, 8),
                      count = load_le(h + 24, 8);
  if (version != 1) throw InputError(path, 0, "binary quadruple list: unknown version " + std::to_string(version));
  if (width != 2 && width != 4) throw InputError(path, 0, "binary quadruple list: index width " + std::to_string(width) + " (2 or 4)");
  if (fn != n)
    throw InputError(path, 0, "binary quadruple list written for n = " + std::to_string(fn) + ", the contacts file has " + std::to_string(n));
  if (count == kQuadListIncomplete) throw InputError(path, 0, "binary quadruple list is incomplete (its writer did not finish)");
  std::vector<Quad> qs;
  const unsigned w = static_cast<unsigned>(width);
  std::vector<unsigned char> rec(4 * w);
  for (std::uint64_t k = 0; k < count; ++k) {
    const long ln = static_cast<long>(k + 1);
    if (!f.read(reinterpret_cast<char*>(rec.data()), static_cast<std::streamsize>(rec.size())))
      throw InputError(path, ln, "binary quadruple list: " + std::to_string(count) + " quadruples announced, " + std::to_string(k) + " present");
    Quad q;
    for (unsigned c = 0; c < 4; ++c) {
      const std::uint64_t x = load_le(rec.data() + c * w, w);
      if (x >= n) throw InputError(path, ln, "index " + std::to_string(x) + " out of range (n = " + std::to_string(n) + ")");
      q[c] = static_cast<std::uint32_t>(x);
    }
    if (!(q[0] < q[1] && q[1] < q[2] && q[2] < q[3])) throw InputError(path, ln, "indices must satisfy i < j < k < l");
    qs.push_back(q);
  }
  if (f.peek() != std::char_traits<char>::eof())
    throw InputError(path, static_cast<long>(count + 1), "binary quadruple list: bytes after the announced " + std::to_string(count) + " quadruples");
  return qs;
}

}  // namespace

QuadListWriter::QuadListWriter(const std::string& path, std::uint64_t n, QuadListFormat format)
    : path_(path), format_(format), width_(n <= 65536 ? 2 : 4), buf_(kBuffer) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw InputError(path, 0, "cannot write file");
  if (format_ == QuadListFormat::Binary) {
    std::memcpy(buf_.data(), kQuadListMagic, 8);
    store_le(buf_.data() + 8, 1, 4);
    store_le(buf_.data() + 12, width_, 4);
    store_le(buf_.data() + 16, n, 8);
    store_le(buf_.data() + 24, kQuadListIncomplete, 8);
    used_ = kHeader;
  }
}

QuadListWriter::~QuadListWriter() {
  if (f_) std::fclose(f_);
}

void QuadListWriter::put_binary(const Quad& q) {
  unsigned char* p = buf_.data() + used_;
  if (width_ == 2) {
    for (int c = 0; c < 4; ++c) p[2 * c] = static_cast<unsigned char>(q[c]), p[2 * c + 1] = static_cast<unsigned char>(q[c] >> 8);
    used_ += 8;
  } else {
    for (int c = 0; c < 4; ++c) store_le(p + 4 * c, q[c], 4);
    used_ += 16;
  }
}

void QuadListWriter::put_text(const Quad& q) {
  char* p = reinterpret_cast<char*>(buf_.data() + used_);
  for (int c = 0; c < 4; ++c) {
    char d[12];
    int k = 0;
    std::uint32_t x = q[c];
    do d[k++] = static_cast<char>('0' + x % 10), x /= 10;
    while (x);
    while (k) *p++ = d[--k];
    *p++ = c == 3 ? '\n' : ' ';
  }
  used_ = static_cast<std::size_t>(reinterpret_cast<unsigned char*>(p) - buf_.data());
}

void QuadListWriter::flush() {
  if (used_ && std::fwrite(buf_.data(), 1, used_, f_) != used_) failed_ = true;
  used_ = 0;
}

void QuadListWriter::close() {
  if (!f_) return;
  flush();
  if (format_ == QuadListFormat::Binary) {
    unsigned char c[8];
    store_le(c, count_, 8);
    if (std::fseek(f_, 24, SEEK_SET) != 0 || std::fwrite(c, 1, 8, f_) != 8) failed_ = true;
  }
  if (std::fclose(f_) != 0) failed_ = true;
  f_ = nullptr;
  if (failed_) throw InputError(path_, 0, "cannot write file (the disk refused a write: full?)");
}

std::vector<Quad> read_quad_list(const std::string& path, std::uint32_t n) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot open file");
  char m[8] = {};
  f.read(m, 8);
  const bool binary = f.gcount() == 8 && std::memcmp(m, kQuadListMagic, 8) == 0;
  f.clear();
  f.seekg(0);
  return binary ? read_binary(f, path, n) : read_text(f, path, n);
}

}  // namespace fcv
