// fcv/client.hpp — the C++ reference client of fcv's subprocess protocol (docs/external-methods.md §Subprocess
// protocol): run your force-closure predicate as a separate program, `fcv compare --method cmd:NAME=./your-client`.
// Header only, C++17, the standard library and POSIX read/write; installed as <fcv/client.hpp>.
//
//   #include <fcv/client.hpp>
//   int main() {
//     fcv::client::Options o;
//     o.planar = [](const fcv::client::SetView& set, const uint32_t* quads, size_t count, uint8_t* verdicts) {
//       for (size_t q = 0; q < count; ++q) verdicts[q] = my_fc(set, quads + 4 * q) ? fcv::client::kFc
//                                                                                  : fcv::client::kNotFc;
//     };
//     return fcv::client::serve(o);
//   }
//
// serve() says hello (FCVH: the domains of the callbacks given, flags bit 0 when `wrenches` is given), then answers
// fcv until FCVE (returns 0). Per contact set (FCVS): begin_set (optional, precompute here), then for a planar set
// wrenches (optional: fill n × 3 doubles fx fy torque, return false to report none for this set), answered FCVA.
// Per batch (FCVB): one call of planar (dim 2) or spatial (dim 3) on `count` quadruples of ascending contact
// indices (checked < n before the call), filling `count` verdict bytes kNotFc / kFc / kFailed; answered FCVR with
// one write(). A callback that throws, a verdict byte other than 0, 1, 2 (every byte starts invalid, so a verdict
// left unfilled is caught), or a malformed request: FCVX with the message, and serve() returns 1. Callbacks run on
// the calling thread, one batch at a time; the SetView and its contacts stay valid until the next set.
// Nothing else may write to standard output while serve() runs (use standard error for diagnostics).
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "fcv/client.hpp: the protocol is little-endian and this header does not byte-swap"
#endif

namespace fcv::client {

inline constexpr uint32_t kProtocolVersion = 1;
inline constexpr uint8_t kNotFc = 0, kFc = 1, kFailed = 2;  // verdict bytes

// One contact set as fcv sent it (FCVS). Contact i is contacts[i*2*dim .. i*2*dim + 2*dim - 1]: its point then its
// inward normal, px py nx ny (dim 2) or px py pz nx ny nz (dim 3), exactly fcv's doubles.
struct SetView {
  uint32_t dim = 0;                  // 2: planar frictionless; 3: spatial with Coulomb friction mu
  uint64_t n = 0;                    // number of contacts
  double mu = 0;                     // friction coefficient (0 in dim 2)
  const double* contacts = nullptr;  // n * 2 * dim doubles
  uint64_t index = 0;                // 0, 1, 2, ... the sets of the run (a key for per-set state)
  const double* contact(uint64_t i) const { return contacts + i * 2 * dim; }
};

// quads: count × 4 contact indices (uint32, ascending in each quadruple, each < set.n); verdicts: count bytes.
using DecideFn = std::function<void(const SetView& set, const uint32_t* quads, size_t count, uint8_t* verdicts)>;
// wrenches: set.n × 3 doubles to fill (fx fy torque of contact i at 3i); return false to report none for this set.
using WrenchesFn = std::function<bool(const SetView& set, double* wrenches)>;
using BeginSetFn = std::function<void(const SetView& set)>;

struct Options {
  DecideFn planar;       // dim-2 batches (hello domains bit 0)
  DecideFn spatial;      // dim-3 batches (hello domains bit 1)
  WrenchesFn wrenches;   // optional: planar wrenches per set (hello flags bit 0)
  BeginSetFn begin_set;  // optional: called once per set, before wrenches and its batches
};

namespace detail {

struct ProtocolError {
  std::string message;
};

inline bool write_all(int fd, const void* data, size_t len) {
  const char* p = static_cast<const char*>(data);
  while (len > 0) {
    ssize_t k = ::write(fd, p, len);
    if (k < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += k;
    len -= static_cast<size_t>(k);
  }
  return true;
}

// Buffered reads: small headers come out of one large read(); a large payload (a batch's quadruples) is read
// straight into its destination once the buffered bytes are used up.
class Reader {
 public:
  explicit Reader(int fd, size_t capacity = size_t(1) << 20) : fd_(fd), buf_(capacity) {}

  // Exactly `len` bytes into dst. false: the stream ended before the first byte of a message (`first`: dst is a
  // message's tag), the clean end; a stream ending anywhere else, or a failing read(), throws ProtocolError.
  bool read(void* dst, size_t len, bool first = false) {
    char* out = static_cast<char*>(dst);
    size_t take = tail_ - head_ < len ? tail_ - head_ : len;
    std::memcpy(out, buf_.data() + head_, take);
    head_ += take;
    if (take == len) return true;
    out += take;
    len -= take;
    head_ = tail_ = 0;
    bool clean = first && take == 0;
    if (len >= buf_.size() / 2) {  // a large payload: straight into its destination
      for (size_t got = 0; got < len;) {
        size_t k = fill(out + got, len - got);
        if (k == 0) return end(clean && got == 0);
        got += k;
      }
      return true;
    }
    while (tail_ < len) {
      size_t k = fill(buf_.data() + tail_, buf_.size() - tail_);
      if (k == 0) return end(clean && tail_ == 0);
      tail_ += k;
    }
    std::memcpy(out, buf_.data(), len);
    head_ = len;
    return true;
  }

 private:
  // One read() of at most `cap` bytes; 0 at the end of the stream.
  size_t fill(char* dst, size_t cap) {
    for (;;) {
      ssize_t k = ::read(fd_, dst, cap);
      if (k >= 0) return static_cast<size_t>(k);
      if (errno != EINTR) throw ProtocolError{std::string("reading from fcv failed: ") + std::strerror(errno)};
    }
  }

  static bool end(bool clean) {
    if (clean) return false;
    throw ProtocolError{"fcv closed the pipe in the middle of a message"};
  }

  int fd_;
  std::vector<char> buf_;
  size_t head_ = 0, tail_ = 0;
};

template <class T>
inline T load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class T>
inline void store(std::vector<char>& out, size_t at, T v) {
  std::memcpy(out.data() + at, &v, sizeof v);
}

class Server {
 public:
  Server(const Options& o, int in_fd, int out_fd) : o_(o), in_(in_fd), out_fd_(out_fd) {}

  int run() {
    char hello[20];
    std::memcpy(hello, "FCVH", 4);
    uint32_t domains = (o_.planar ? 1u : 0u) | (o_.spatial ? 2u : 0u), flags = o_.wrenches ? 1u : 0u, zero = 0;
    std::memcpy(hello + 4, &kProtocolVersion, 4);
    std::memcpy(hello + 8, &domains, 4);
    std::memcpy(hello + 12, &flags, 4);
    std::memcpy(hello + 16, &zero, 4);
    if (!write_all(out_fd_, hello, sizeof hello)) return closed();
    for (;;) {
      char tag[4];
      if (!in_.read(tag, 4, true)) {
        std::fprintf(stderr, "fcv client: fcv closed the pipe without FCVE\n");
        return 1;
      }
      if (std::memcmp(tag, "FCVS", 4) == 0) {
        if (!on_set()) return closed();
      } else if (std::memcmp(tag, "FCVB", 4) == 0) {
        if (!on_batch()) return closed();
      } else if (std::memcmp(tag, "FCVE", 4) == 0) {
        return 0;
      } else {
        char hex[16];
        std::snprintf(hex, sizeof hex, "%02x %02x %02x %02x", static_cast<unsigned char>(tag[0]),
                      static_cast<unsigned char>(tag[1]), static_cast<unsigned char>(tag[2]),
                      static_cast<unsigned char>(tag[3]));
        throw ProtocolError{std::string("unknown request tag (bytes ") + hex + ")"};
      }
    }
  }

  // FCVX with the message, then exit status 1.
  int fail(const std::string& message) {
    std::vector<char> msg(8 + message.size());
    std::memcpy(msg.data(), "FCVX", 4);
    store<uint32_t>(msg, 4, static_cast<uint32_t>(message.size()));
    std::memcpy(msg.data() + 8, message.data(), message.size());
    if (!write_all(out_fd_, msg.data(), msg.size())) std::fprintf(stderr, "fcv client: %s\n", message.c_str());
    return 1;
  }

 private:
  static int closed() {
    std::fprintf(stderr, "fcv client: writing to fcv failed: %s\n", std::strerror(errno));
    return 1;
  }

  bool on_set() {
    char h[24];
    in_.read(h, sizeof h);
    uint32_t dim = load<uint32_t>(h);
    uint64_t n = load<uint64_t>(h + 8);
    double mu = load<double>(h + 16);
    if (dim != 2 && dim != 3) throw ProtocolError{"set of dim " + std::to_string(dim) + " (want 2 or 3)"};
    if (!(dim == 2 ? o_.planar : o_.spatial))
      throw ProtocolError{std::string("this client serves no ") + (dim == 2 ? "planar" : "spatial") + " sets (dim " +
                          std::to_string(dim) + ")"};
    if (n > std::numeric_limits<size_t>::max() / (8 * 2 * dim) / 2)
      throw ProtocolError{"set of " + std::to_string(n) + " contacts: too large"};
    contacts_.resize(n * 2 * dim);
    in_.read(contacts_.data(), contacts_.size() * sizeof(double));
    set_.dim = dim;
    set_.n = n;
    set_.mu = mu;
    set_.contacts = contacts_.data();
    set_.index = sets_++;
    have_set_ = true;
    if (o_.begin_set) o_.begin_set(set_);
    bool report = false;
    if (dim == 2 && o_.wrenches) {
      wrenches_.assign(n * 3, 0.0);
      report = o_.wrenches(set_, wrenches_.data());
    }
    uint64_t w = report ? n : 0;
    out_.resize(20 + w * 3 * sizeof(double));
    std::memcpy(out_.data(), "FCVA", 4);
    store<uint64_t>(out_, 4, n);
    store<uint64_t>(out_, 12, w);
    if (report) std::memcpy(out_.data() + 20, wrenches_.data(), w * 3 * sizeof(double));
    return write_all(out_fd_, out_.data(), out_.size());
  }

  bool on_batch() {
    char h[16];
    in_.read(h, sizeof h);
    uint64_t number = load<uint64_t>(h), count = load<uint64_t>(h + 8);
    if (!have_set_) throw ProtocolError{"batch " + std::to_string(number) + " before any set"};
    if (count > std::numeric_limits<size_t>::max() / 32)
      throw ProtocolError{"batch " + std::to_string(number) + " of " + std::to_string(count) +
                          " quadruples: too large"};
    quads_.resize(count * 4);
    in_.read(quads_.data(), quads_.size() * sizeof(uint32_t));
    uint32_t top = 0;
    for (uint32_t q : quads_) top = q > top ? q : top;
    if (count > 0 && top >= set_.n)
      throw ProtocolError{"batch " + std::to_string(number) + ": contact index " + std::to_string(top) +
                          " >= n = " + std::to_string(set_.n)};
    out_.resize(20 + count);
    std::memcpy(out_.data(), "FCVR", 4);
    store<uint64_t>(out_, 4, number);
    store<uint64_t>(out_, 12, count);
    uint8_t* verdicts = reinterpret_cast<uint8_t*>(out_.data() + 20);
    std::memset(verdicts, 0xff, count);  // invalid until the callback fills it
    (set_.dim == 2 ? o_.planar : o_.spatial)(set_, quads_.data(), static_cast<size_t>(count), verdicts);
    uint8_t bad = 0;
    for (size_t q = 0; q < count; ++q) bad |= static_cast<uint8_t>(verdicts[q] > kFailed);
    if (bad) {
      size_t q = 0;
      while (verdicts[q] <= kFailed) ++q;
      throw ProtocolError{"batch " + std::to_string(number) + ": verdict " + std::to_string(verdicts[q]) +
                          " of quadruple " + std::to_string(q) + " is not 0, 1 or 2" +
                          (verdicts[q] == 0xff ? " (left unfilled?)" : "")};
    }
    return write_all(out_fd_, out_.data(), out_.size());
  }

  const Options& o_;
  Reader in_;
  int out_fd_;
  SetView set_;
  bool have_set_ = false;
  uint64_t sets_ = 0;
  std::vector<double> contacts_, wrenches_;
  std::vector<uint32_t> quads_;
  std::vector<char> out_;  // the answer being built, one write()
};

}  // namespace detail

// Serve fcv's subprocess protocol on in_fd/out_fd (standard input and output) until FCVE. Returns the exit status:
// 0 after FCVE, 1 after an error (a throwing callback, a malformed verdict or request: FCVX sent; or fcv closing
// the pipes), 2 when Options has neither planar nor spatial.
inline int serve(const Options& options, int in_fd = 0, int out_fd = 1) {
  if (!options.planar && !options.spatial) {
    std::fprintf(stderr, "fcv client: Options has neither a planar nor a spatial callback\n");
    return 2;
  }
  detail::Server server(options, in_fd, out_fd);
  try {
    return server.run();
  } catch (const detail::ProtocolError& e) {
    return server.fail(e.message);
  } catch (const std::exception& e) {
    return server.fail(e.what());
  } catch (...) {
    return server.fail("a callback threw an exception that is not a std::exception");
  }
}

}  // namespace fcv::client
