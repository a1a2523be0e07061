// peers/subprocess.cpp — `--method cmd:NAME='COMMAND ARGS'`: a user's predicate in any language, one long-lived
// process per run speaking the binary protocol of docs/external-methods.md §Subprocess protocol on its standard
// input and output (its standard error passes through).
// Contract: the one the user declares. Every answer is checked (tag, echoed batch number and count, verdict bytes);
// a crash, an exit, an FCVX message, a malformed answer or a silence past the timeout is an ExternalFailure naming
// the method and the batch — never a verdict.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>

#include "peers/external_method.hpp"

extern char** environ;

namespace fcv {

namespace {

using namespace external_detail;
using Clock = std::chrono::steady_clock;

// Splits a command line on blanks, with '…' (literal) and "…" (\" and \\ escapes) quoting; no shell.
std::vector<std::string> split_command(const std::string& s, const std::string& who) {
  std::vector<std::string> out;
  std::string cur;
  bool in_word = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' || c == '\t') {
      if (in_word) out.push_back(cur), cur.clear(), in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\'') {
      const auto e = s.find('\'', i + 1);
      if (e == std::string::npos) throw std::invalid_argument(who + "unterminated ' in the command");
      cur += s.substr(i + 1, e - i - 1);
      i = e;
    } else if (c == '"') {
      std::size_t j = i + 1;
      for (; j < s.size() && s[j] != '"'; ++j) {
        if (s[j] == '\\' && j + 1 < s.size() && (s[j + 1] == '"' || s[j + 1] == '\\')) ++j;
        cur += s[j];
      }
      if (j >= s.size()) throw std::invalid_argument(who + "unterminated \" in the command");
      i = j;
    } else if (c == '\\' && i + 1 < s.size()) {
      cur += s[++i];
    } else {
      cur += c;
    }
  }
  if (in_word) out.push_back(cur);
  if (out.empty()) throw std::invalid_argument(who + "the command is empty");
  return out;
}

void put_u32(std::vector<uint8_t>& b, uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<uint8_t>(v >> (8 * k)));
}
void put_u64(std::vector<uint8_t>& b, uint64_t v) {
  for (int k = 0; k < 8; ++k) b.push_back(static_cast<uint8_t>(v >> (8 * k)));
}
void put_f64(std::vector<uint8_t>& b, double x) {
  uint64_t v;
  std::memcpy(&v, &x, 8);
  put_u64(b, v);
}
uint32_t get_u32(const uint8_t* p) {
  uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | p[k];
  return v;
}
uint64_t get_u64(const uint8_t* p) {
  uint64_t v = 0;
  for (int k = 7; k >= 0; --k) v = (v << 8) | p[k];
  return v;
}
double get_f64(const uint8_t* p) {
  const uint64_t v = get_u64(p);
  double x;
  std::memcpy(&x, &v, 8);
  return x;
}

struct Child {
  std::string name;  // the method's
  std::vector<std::string> argv;
  std::string cwd;
  double timeout = 60;
  pid_t pid = -1;
  int to = -1, from = -1;  // our ends: its stdin, its stdout
  bool planar = false, spatial = false, reports_wrenches = false;
  std::mutex mutex;
  HeldSet held;
  std::vector<FloatWrench> wrenches;
  std::uint64_t batches = 0;
  bool dead = false, done = false;

  std::string who() const { return "method '" + name + "': "; }

  // What became of the process (after EOF or an error): its exit status or signal.
  std::string fate() {
    if (pid < 0) return "the command is not running";
    int st = 0;
    pid_t r = -1;
    for (int i = 0; i < 200 && (r = waitpid(pid, &st, WNOHANG)) == 0; ++i) usleep(5000);
    if (r == 0) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
    }
    pid = -1;
    dead = true;
    if (WIFEXITED(st)) return "the command exited with status " + std::to_string(WEXITSTATUS(st));
    if (WIFSIGNALED(st)) return "the command was killed by signal " + std::to_string(WTERMSIG(st)) + " (" + strsignal(WTERMSIG(st)) + ")";
    return "the command stopped";
  }
  void kill_now() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      int st;
      waitpid(pid, &st, 0);
      pid = -1;
    }
    dead = true;
  }

  void start() {
    int in[2], out[2];
    if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0)
      throw std::invalid_argument(who() + "cannot create pipes: " + std::strerror(errno));
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(in[0]);
    close(out[1]);
    to = in[1];
    from = out[0];
    if (rc != 0) {
      close(to), close(from);
      pid = -1;
      throw std::invalid_argument(who() + "cannot start '" + argv[0] + "': " + std::strerror(rc));
    }
    fcntl(to, F_SETFL, fcntl(to, F_GETFL) | O_NONBLOCK);
    fcntl(from, F_SETFL, fcntl(from, F_GETFL) | O_NONBLOCK);
  }

  // Writes `out` while reading exactly `want` bytes into `in` (both at once: a client may answer while fcv still
  // writes). Returns "" or what went wrong.
  std::string exchange(const std::vector<uint8_t>& out, uint8_t* in, std::size_t want) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
    std::size_t sent = 0, got = 0;
    while (sent < out.size() || got < want) {
      pollfd fds[2];
      int k = 0;
      if (sent < out.size()) fds[k++] = {to, POLLOUT, 0};
      if (got < want) fds[k++] = {from, POLLIN, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) return "no answer within " + std::to_string(static_cast<long long>(timeout)) + " s (--timeout)";
      const int r = poll(fds, static_cast<nfds_t>(k), static_cast<int>(std::min<long long>(left, 1000000)));
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) return std::string("poll: ") + std::strerror(errno);
      for (int i = 0; i < k; ++i) {
        if (fds[i].fd == to && (fds[i].revents & (POLLOUT | POLLERR | POLLHUP))) {
          const ssize_t w = write(to, out.data() + sent, out.size() - sent);
          if (w > 0) sent += static_cast<std::size_t>(w);
          else if (w < 0 && errno != EAGAIN && errno != EINTR) return fate();  // EPIPE: it is gone
        }
        if (fds[i].fd == from && (fds[i].revents & (POLLIN | POLLERR | POLLHUP))) {
          const ssize_t n = read(from, in + got, want - got);
          if (n > 0) got += static_cast<std::size_t>(n);
          else if (n == 0) return (got ? "a truncated answer, then " : "") + fate();
          else if (errno != EAGAIN && errno != EINTR) return std::string("read: ") + std::strerror(errno);
        }
      }
    }
    return "";
  }
  void hello() {
    uint8_t tag[4], b[16];
    std::string e = exchange({}, tag, 4);
    if (e.empty() && std::memcmp(tag, "FCVH", 4) != 0) e = read_tag_after(tag, "FCVH");
    if (e.empty()) e = exchange({}, b, 16);
    if (!e.empty()) {
      kill_now();
      throw std::invalid_argument(who() + "no hello from '" + argv[0] + "': " + e);
    }
    if (get_u32(b) != 1) {
      kill_now();
      throw std::invalid_argument(who() + "the command speaks protocol version " + std::to_string(get_u32(b)) +
                                  "; this fcv speaks 1");
    }
    const uint32_t domains = get_u32(b + 4), flags = get_u32(b + 8);
    planar = domains & 1u;
    spatial = domains & 2u;
    reports_wrenches = flags & 1u;
  }

  [[noreturn]] void fail(const std::string& where, const std::string& what) {
    kill_now();
    throw ExternalFailure(who() + where + ": " + what);
  }

  void ensure(const ContactSet& cs, const std::string& where) {
    if (dead) throw ExternalFailure(who() + where + ": the command is not running any more");
    if (held.same(cs)) return;
    held.take(cs);
    std::vector<uint8_t> m = {'F', 'C', 'V', 'S'};
    put_u32(m, static_cast<uint32_t>(cs.dim));
    put_u32(m, 0);
    put_u64(m, cs.size());
    put_f64(m, cs.mu);
    for (double x : held.data) put_f64(m, x);
    uint8_t a[4 + 16];
    std::string e = exchange(m, a, 4);
    if (e.empty() && std::memcmp(a, "FCVA", 4) != 0) e = read_tag_after(a, "FCVA");
    if (e.empty()) e = exchange({}, a + 4, 16);
    if (!e.empty()) held.held = false, fail("the set of " + cs.file, e);
    const uint64_t n = get_u64(a + 4), w = get_u64(a + 12);
    if (n != cs.size() || (w != 0 && w != n))
      held.held = false, fail("the set of " + cs.file, "FCVA says n " + std::to_string(n) + ", w " + std::to_string(w) +
                                                       " for a set of " + std::to_string(cs.size()) + " contacts");
    wrenches.clear();
    if (w) {
      std::vector<uint8_t> wb(w * 24);
      if (!(e = exchange({}, wb.data(), wb.size())).empty()) held.held = false, fail("the set of " + cs.file, e);
      for (uint64_t i = 0; i < w; ++i)
        wrenches.push_back({get_f64(&wb[24 * i]), get_f64(&wb[24 * i + 8]), get_f64(&wb[24 * i + 16])});
    }
  }
  // The tag already read was not `expected`: an FCVX message, or a wrong tag.
  std::string read_tag_after(const uint8_t* tag, const char* expected) {
    if (std::memcmp(tag, "FCVX", 4) == 0) {
      uint8_t len[4];
      std::string e = exchange({}, len, 4);
      if (!e.empty()) return "FCVX, then " + e;
      std::string msg(std::min<uint32_t>(get_u32(len), 1 << 16), '\0');
      e = exchange({}, reinterpret_cast<uint8_t*>(msg.data()), msg.size());
      kill_now();
      return e.empty() ? "the command reported an error: " + msg : "FCVX, then " + e;
    }
    std::string shown;
    for (int k = 0; k < 4; ++k) shown += (tag[k] >= 32 && tag[k] < 127) ? static_cast<char>(tag[k]) : '?';
    return "expected " + std::string(expected) + ", got '" + shown + "' (is something printing to standard output?)";
  }

  void decide(const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    std::lock_guard<std::mutex> lock(mutex);
    const std::uint64_t batch = batches++;
    const std::string where = batch_where(batch, qs, cs);
    ensure(cs, where);
    std::vector<uint8_t> m = {'F', 'C', 'V', 'B'};
    m.reserve(20 + 16 * qs.size());
    put_u64(m, batch);
    put_u64(m, qs.size());
    const std::size_t off = m.size();
    m.resize(off + 16 * qs.size());
    std::memcpy(m.data() + off, qs.data(), 16 * qs.size());  // little-endian host (x86-64, aarch64)
    std::vector<uint8_t> a(20 + qs.size());
    std::string e = exchange(m, a.data(), 4);
    if (e.empty() && std::memcmp(a.data(), "FCVR", 4) != 0) e = read_tag_after(a.data(), "FCVR");
    if (e.empty()) e = exchange({}, a.data() + 4, 16);
    if (!e.empty()) fail(where, e);
    if (get_u64(&a[4]) != batch || get_u64(&a[12]) != qs.size())
      fail(where, "FCVR echoes batch " + std::to_string(get_u64(&a[4])) + ", count " + std::to_string(get_u64(&a[12])) +
                      " (expected " + std::to_string(batch) + ", " + std::to_string(qs.size()) + ")");
    if (!(e = exchange({}, a.data() + 20, qs.size())).empty()) fail(where, e);
    out.resize(qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const uint8_t v = a[20 + i];
      if (v > 2)
        fail(where, "verdict byte " + std::to_string(v) + " for quadruple " + std::to_string(qs[i][0]) + " " +
                        std::to_string(qs[i][1]) + " " + std::to_string(qs[i][2]) + " " + std::to_string(qs[i][3]) +
                        " (expected 0, 1 or 2)");
      out[i] = static_cast<Verdict>(v);
    }
  }

  void shutdown() {
    if (done) return;
    done = true;
    if (pid > 0 && !dead) {
      const std::vector<uint8_t> end = {'F', 'C', 'V', 'E'};
      const double t = timeout;
      timeout = std::min(timeout, 10.0);
      (void)exchange(end, nullptr, 0);
      timeout = t;
      close(to);
      to = -1;
      const auto deadline = Clock::now() + std::chrono::seconds(10);
      int st = 0;
      while (waitpid(pid, &st, WNOHANG) == 0) {
        if (Clock::now() > deadline) {
          kill(pid, SIGKILL);
          waitpid(pid, &st, 0);
          break;
        }
        usleep(2000);
      }
      pid = -1;
    }
    if (to >= 0) close(to);
    if (from >= 0) close(from);
    to = from = -1;
  }
};

}  // namespace

Method make_command_method(const ExternalDecl& d) {
  namespace fs = std::filesystem;
  auto c = std::make_shared<Child>();
  c->name = d.name;
  c->argv = split_command(d.target, "method '" + d.name + "': ");
  c->timeout = d.timeout;
  c->cwd = d.base_dir;
  if (c->argv[0].find('/') != std::string::npos && fs::path(c->argv[0]).is_relative() && !d.base_dir.empty())
    c->argv[0] = (fs::path(d.base_dir) / c->argv[0]).string();
  signal(SIGPIPE, SIG_IGN);  // a client that dies while fcv writes: EPIPE, reported, not a signal
  c->start();
  on_shutdown([c] { c->shutdown(); });
  c->hello();
  const Domain domain = choose_domain(d, c->planar, c->spatial);

  Method m;
  m.info = external_info(d, domain, "command " + d.target);
  m.decide = [c](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) { c->decide(cs, qs, out); };
  m.batch = 65536;
  m.can_fail = true;
  m.failure = Failure::SolverFailed;
  if (c->reports_wrenches && domain == Domain::PlanarFrictionless)
    m.rounded_wrenches = [c](const ContactSet& cs) {
      std::lock_guard<std::mutex> lock(c->mutex);
      c->ensure(cs, "the wrenches of " + cs.file);
      return c->wrenches;
    };
  return m;
}

}  // namespace fcv
