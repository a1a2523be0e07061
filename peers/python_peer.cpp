// peers/python_peer.cpp — see python_peer.hpp.
#include "peers/python_peer.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

extern char** environ;

namespace fcv {

std::string peer_python() {
  const char* p = std::getenv("FCV_PYTHON");
  return p && *p ? p : FCV_DEFAULT_PYTHON;
}

std::string peer_script(const char* name) {
  const char* s = std::getenv("FCV_SCRIPTS");
  return std::string(s && *s ? s : FCV_DEFAULT_SCRIPTS) + "/" + name;
}

std::string python_package_dir() { return FCV_DEFAULT_PYTHON_PACKAGE; }

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

bool python_can_import(const char* modules) {
  const std::string py = peer_python();
  if (access(py.c_str(), X_OK) != 0) return false;
  std::string cmd = shell_quote(py);
  cmd += " -c ";
  cmd += shell_quote(std::string("import ") + modules);
  cmd += " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

int run_peer_script(const char* script, std::initializer_list<std::string> args) {
  return run_peer_script(script, std::vector<std::string>(args));
}

int run_peer_script(const char* script, const std::vector<std::string>& args) {
  std::string cmd = shell_quote(peer_python());
  cmd += ' ';
  cmd += shell_quote(peer_script(script));
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  const int rc = std::system(cmd.c_str());
  if (rc == -1 || !WIFEXITED(rc)) return -1;
  return WEXITSTATUS(rc);
}

namespace {

struct Server {
  pid_t pid = -1;
  int in = -1;          // a socket to its stdin (written with MSG_NOSIGNAL: a dead server is EPIPE, not SIGPIPE)
  FILE* out = nullptr;  // its stdout
  ~Server() {
    if (in >= 0) close(in);  // EOF: the server's loop ends
    if (out) std::fclose(out);
    if (pid > 0) waitpid(pid, nullptr, 0);
  }
};

std::unique_ptr<Server> start_server(const char* script) {
  int to[2], from[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, to) != 0) return nullptr;
  if (pipe2(from, O_CLOEXEC) != 0) {
    close(to[0]), close(to[1]);
    return nullptr;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, to[1], 0);
  posix_spawn_file_actions_adddup2(&fa, from[1], 1);
  std::string py = peer_python(), path = peer_script(script), serve = "--serve";
  char* argv[] = {py.data(), path.data(), serve.data(), nullptr};
  auto srv = std::make_unique<Server>();
  const int rc = posix_spawn(&srv->pid, py.c_str(), &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  close(to[1]), close(from[1]);
  srv->in = to[0];
  srv->out = fdopen(from[0], "r");
  if (rc != 0) {
    srv->pid = -1;
    return nullptr;
  }
  if (!srv->out) return nullptr;
  return srv;
}

// One request: its status, or -1 when the server is gone (it is then dropped, not returned to the pool).
int request(Server& s, const std::vector<std::string>& args) {
  std::string line;
  for (std::size_t i = 0; i < args.size(); ++i) line += (i ? "\t" : "") + args[i];
  line += '\n';
  for (std::size_t at = 0; at < line.size();) {
    const ssize_t k = send(s.in, line.data() + at, line.size() - at, MSG_NOSIGNAL);
    if (k <= 0) return -1;
    at += static_cast<std::size_t>(k);
  }
  char b[4096];
  if (!std::fgets(b, sizeof b, s.out)) return -1;
  return b[0] == '0' && (b[1] == '\n' || b[1] == '\0') ? 0 : 1;
}

struct Pool {
  std::mutex m;
  std::map<std::string, std::vector<std::unique_ptr<Server>>> idle;
  std::map<std::string, bool> cannot_serve;  // a script whose server died on its first request: one call each
  ~Pool() { idle.clear(); }
};
Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

namespace {
// A server of the script from the pool, or a fresh one (*fresh), or none (the script cannot serve).
std::unique_ptr<Server> take_server(const char* script, bool* fresh) {
  {
    std::lock_guard<std::mutex> lock(pool().m);
    if (pool().cannot_serve[script]) return nullptr;
    auto& v = pool().idle[script];
    if (!v.empty()) {
      std::unique_ptr<Server> s = std::move(v.back());
      v.pop_back();
      *fresh = false;
      return s;
    }
  }
  *fresh = true;
  return start_server(script);
}

// After a request: back to the pool, or (a fresh server that died on its first request: a script without --serve)
// the script marked as one that cannot serve.
void give_back(const char* script, std::unique_ptr<Server> s, int rc, bool fresh) {
  std::lock_guard<std::mutex> lock(pool().m);
  if (rc >= 0) pool().idle[script].push_back(std::move(s));
  else if (fresh) pool().cannot_serve[script] = true;
}
}  // namespace

int run_served_peer_script(const char* script, const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a.find_first_of("\t\n") != std::string::npos) return run_peer_script(script, args);
  bool fresh = false;
  std::unique_ptr<Server> s = take_server(script, &fresh);
  if (!s) return run_peer_script(script, args);
  const int rc = request(*s, args);
  give_back(script, std::move(s), rc, fresh);
  // a server that died on its first request: the call as one process instead; one that dies later fails this call,
  // and the next starts a fresh one
  if (rc < 0) return fresh ? run_peer_script(script, args) : -1;
  return rc;
}

bool served_peer_ready(const char* script) {
  bool fresh = false;
  std::unique_ptr<Server> s = take_server(script, &fresh);
  if (!s) return false;
  const int rc = request(*s, {});  // an empty request: "0" once the script and its imports have loaded
  give_back(script, std::move(s), rc, fresh);
  return rc == 0;
}

PeerTempDir::PeerTempDir(const char* tag) {
  std::string templ = std::string("/tmp/fcv-") + tag + "-XXXXXX";
  if (!mkdtemp(templ.data())) throw std::runtime_error(std::string(tag) + ": cannot make a temporary directory");
  dir_ = templ;
}

PeerTempDir::~PeerTempDir() {
  for (const auto& f : files_) std::remove(f.c_str());
  rmdir(dir_.c_str());
}

std::string PeerTempDir::file(const char* name) {
  files_.push_back(dir_ + "/" + name);
  return files_.back();
}

}  // namespace fcv
