// exact/isolated_worker.cpp — see isolated_worker.hpp.
#include "exact/isolated_worker.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <stdexcept>
#include <mutex>
#include <set>
#include <vector>

namespace fcv::flt {

namespace {

bool write_all(int fd, const unsigned char* p, std::size_t n) {
  while (n) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, unsigned char* p, std::size_t n) {
  while (n) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r, n -= static_cast<std::size_t>(r);
  }
  return true;
}

void remove_dir(const std::string& dir) {
  if (dir.empty()) return;
  if (DIR* d = ::opendir(dir.c_str())) {
    std::vector<std::string> names;
    while (const dirent* e = ::readdir(d)) {
      const std::string s = e->d_name;
      if (s != "." && s != "..") names.push_back(s);
    }
    ::closedir(d);
    for (const auto& s : names) ::unlink((dir + "/" + s).c_str());
  }
  ::rmdir(dir.c_str());
}

// Every live worker. The workers of the parallel loop's pool threads (support/parallel.hpp) are thread_local to
// threads that are never joined, so their destructors never run: at exit, the reaper stops their children and
// removes their directories. The registry is never destroyed (a pool thread may outlive static destruction).
struct Registry {
  std::mutex mutex;
  std::set<IsolatedWorker*> workers;
};
Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}
struct Reaper {
  ~Reaper() {
    std::lock_guard<std::mutex> lock(registry().mutex);
    for (IsolatedWorker* w : registry().workers) w->shut_down();
  }
};

// The child keeps only its own two pipe ends (and stdio): an inherited end of another worker's pipe would keep that
// worker's child from ever seeing its parent close it.
void close_inherited(int keep_a, int keep_b) {
  std::vector<int> fds;
  if (DIR* d = ::opendir("/proc/self/fd")) {
    const int own = ::dirfd(d);
    while (const dirent* e = ::readdir(d)) {
      const int fd = std::atoi(e->d_name);
      if (e->d_name[0] != '.' && fd > 2 && fd != keep_a && fd != keep_b && fd != own) fds.push_back(fd);
    }
    ::closedir(d);
  }
  for (int fd : fds) ::close(fd);
}

}  // namespace

IsolatedWorker::IsolatedWorker(Fn fn, std::size_t request_size, std::size_t reply_size)
    : fn_(fn), req_(request_size), rep_(reply_size) {
  static Reaper reaper;
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().workers.insert(this);
}

IsolatedWorker::~IsolatedWorker() {
  if (in_child_) return;  // the child's copy: nothing of the parent's is its to stop, remove or unregister
  {
    std::lock_guard<std::mutex> lock(registry().mutex);
    registry().workers.erase(this);
  }
  shut_down();
}

void IsolatedWorker::shut_down() {
  stop();
  remove_dir(dir_);
  dir_.clear();
}

void IsolatedWorker::start() {
  if (dir_.empty()) {
    const char* t = std::getenv("TMPDIR");
    std::string tmpl = std::string(t && *t ? t : "/tmp") + "/fcv-core-XXXXXX";
    std::vector<char> b(tmpl.begin(), tmpl.end());
    b.push_back('\0');
    if (!::mkdtemp(b.data())) throw std::runtime_error("cannot create a temporary directory for the CORE worker");
    dir_ = b.data();
  }
  int down[2], up[2];
  if (::pipe(down) != 0) throw std::runtime_error("cannot create a pipe for the CORE worker");
  if (::pipe(up) != 0) {
    ::close(down[0]), ::close(down[1]);
    throw std::runtime_error("cannot create a pipe for the CORE worker");
  }
  std::fflush(nullptr);  // or the child's exit would write the parent's buffered output a second time
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(down[0]), ::close(down[1]), ::close(up[0]), ::close(up[1]);
    throw std::runtime_error("cannot fork the CORE worker");
  }
  if (pid == 0) {  // the child: serve requests until the parent closes the pipe
    ::close(down[1]);
    ::close(up[0]);
    close_inherited(down[0], up[1]);
    ::signal(SIGPIPE, SIG_IGN);
    if (::chdir(dir_.c_str()) != 0) ::_exit(3);
    // CORE ends the child with std::exit: that runs this thread's thread_local destructors (the child's copy of this
    // worker: it must not remove the directory or reap anybody) and then the exit handlers and static destructors
    // of the parent's copied objects — the handler registered here runs first among those and leaves at once.
    dir_.clear();
    pid_ = -1;
    in_child_ = true;
    std::atexit([] { ::_exit(1); });
    // its stderr to a file beside CORE's diagnostics: CORE's last words are expected and counted by the caller;
    // anything else the parent prints when the child dies (IsolatedWorker::call)
    const int err = ::open("stderr", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (err >= 0) ::dup2(err, 2), ::close(err);
    std::vector<unsigned char> in(req_), out(rep_);
    while (read_all(down[0], in.data(), req_)) {
      fn_(in.data(), out.data());
      if (!write_all(up[1], out.data(), rep_)) break;
    }
    ::_exit(0);  // no atexit handlers, no sanitizer leak report for the copied heap
  }
  ::close(down[0]);
  ::close(up[1]);
  to_child_ = down[1];
  from_child_ = up[0];
  pid_ = pid;
}

void IsolatedWorker::stop() {
  if (pid_ < 0) return;
  ::close(to_child_);
  ::close(from_child_);
  to_child_ = from_child_ = -1;
  int status = 0;
  while (::waitpid(static_cast<pid_t>(pid_), &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

bool IsolatedWorker::call(const void* request, void* reply) {
  if (pid_ < 0) start();
  // a write to a dead child must not raise SIGPIPE in the caller's process
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  const bool sent = write_all(to_child_, static_cast<const unsigned char*>(request), req_);
  std::vector<unsigned char> buf(rep_);
  const bool ok = sent && read_all(from_child_, buf.data(), rep_);
  if (!sent) {  // consume a SIGPIPE raised by this thread's write, if any, before unblocking
    const timespec zero{0, 0};
    sigtimedwait(&block, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (!ok) {
    ++lost_;
    stop();
    std::string said;
    if (std::FILE* f = std::fopen((dir_ + "/stderr").c_str(), "r")) {
      char b[512];
      std::size_t k;
      while ((k = std::fread(b, 1, sizeof b, f)) > 0 && said.size() < 4096) said.append(b, k);
      std::fclose(f);
    }
    if (said.find("CORE ERROR") == std::string::npos)
      std::fprintf(stderr, "fcv: the isolated CORE worker ended without an answer%s%s", said.empty() ? "\n" : ": ",
                   said.c_str());
    remove_dir(dir_);  // CORE's diagnostics file, written in the child's directory
    dir_.clear();
    return false;
  }
  std::copy(buf.begin(), buf.end(), static_cast<unsigned char*>(reply));
  return true;
}

}  // namespace fcv::flt
