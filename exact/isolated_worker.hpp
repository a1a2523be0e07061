// exact/isolated_worker.hpp — a computation that may end its process, run in a child process instead.
// CGAL's CORE library ends the process (std::exit(1), after writing a "Core_Diagnostics" file into the current
// directory) when its precision management fails, e.g. "BigFloat error: possible zero divisor" on coordinates that
// span 2^-1043 … 2^985 (docs: the exact tier never ends the process). Its error handler is an inline function of the
// header-only library and cannot be replaced. So the CORE stage of the filters' exact evaluation runs in a child
// process forked from the calling thread: one long-lived child per thread (so a call costs a pipe round trip, not a
// fork), working in a private temporary directory (so CORE's diagnostics file never lands in the user's directory;
// the directory is removed with the worker). When the child dies on a request — CORE's exit, a signal — `call`
// returns false for that request, the child is reaped and the next call forks a new one.
// The function runs in the child on a copy of the parent's memory as it was at the fork (request and reply are
// plain bytes; pointers to static data, such as string literals, stay valid).
#pragma once
#include <cstddef>
#include <string>

namespace fcv::flt {

class IsolatedWorker {
 public:
  using Fn = void (*)(const unsigned char* request, unsigned char* reply);
  IsolatedWorker(Fn fn, std::size_t request_size, std::size_t reply_size);
  ~IsolatedWorker();
  IsolatedWorker(const IsolatedWorker&) = delete;
  IsolatedWorker& operator=(const IsolatedWorker&) = delete;
  // false: the child ended without answering (the reply is untouched). Throws std::runtime_error when no child can
  // be started at all (fork or pipe failed).
  bool call(const void* request, void* reply);
  int children_lost() const { return lost_; }
  void shut_down();  // stop the child and remove its directory (the destructor, or the reaper at exit)

 private:
  void start();
  void stop();
  Fn fn_;
  std::size_t req_, rep_;
  int to_child_ = -1, from_child_ = -1;
  long pid_ = -1;
  std::string dir_;
  int lost_ = 0;
  bool in_child_ = false;
};

}  // namespace fcv::flt
