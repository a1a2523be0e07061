// peers/python_peer.hpp — what the drivers of the Python peers (scipy_peer, socp_peer) share: which Python runs
// them (FCV_PYTHON, default the source tree's .venv/bin/python, compile-time FCV_DEFAULT_PYTHON), where the scripts
// are (FCV_SCRIPTS, default the source tree's scripts/, compile-time FCV_DEFAULT_SCRIPTS), shell quoting, an import
// probe, and a temporary directory for the files handed to a script.
#pragma once
#include <initializer_list>
#include <string>
#include <vector>

namespace fcv {

std::string peer_python();                  // $FCV_PYTHON if set and non-empty, else FCV_DEFAULT_PYTHON
std::string peer_script(const char* name);  // ($FCV_SCRIPTS or FCV_DEFAULT_SCRIPTS) + "/" + name
std::string python_package_dir();           // the source tree's python/ (the `fcv` package), compile-time
std::string shell_quote(const std::string& s);  // one POSIX-shell word: '...' with ' written as '\''

// True when peer_python() is executable and `import MODULES` (e.g. "cvxpy, clarabel") exits 0 in it.
bool python_can_import(const char* modules);

// Runs `peer_python() peer_script(script) ARGS...` through the shell (the script's stdout and stderr pass through).
// Returns the script's exit status, or -1 when it did not exit normally.
int run_peer_script(const char* script, std::initializer_list<std::string> args);
int run_peer_script(const char* script, const std::vector<std::string>& args);

// The same answer as run_peer_script for a script with a `--serve` mode (peer_socp.py, peer_scipy_hull.py), from a
// long-lived `peer_python() peer_script(script) --serve`: one request per line on its stdin (the arguments,
// tab-separated), one status line back ("0", or "1 MESSAGE" after the message on its stderr). Each request runs the
// script's main() afresh, so the answers are those of one process per call; only the interpreter's start and its
// imports (about 0.8 s for cvxpy) are paid once. A pool per script: a call while every server of the script is busy
// starts another. The servers end when fcv closes their stdin (at exit). -1 when no server could run the request
// (then the caller fails as for a failed script).
int run_served_peer_script(const char* script, const std::vector<std::string>& args);
// True when a server of the script has started and answered an empty request (its imports loaded): the peers'
// availability probe, which leaves the server in the pool for the calls that follow.
bool served_peer_ready(const char* script);

// A fresh directory /tmp/fcv-TAG-XXXXXX; file(name) names a file in it, and the destructor removes every file so
// named and then the directory. Throws std::runtime_error when the directory cannot be made.
class PeerTempDir {
 public:
  explicit PeerTempDir(const char* tag);
  ~PeerTempDir();
  PeerTempDir(const PeerTempDir&) = delete;
  PeerTempDir& operator=(const PeerTempDir&) = delete;
  const std::string& path() const { return dir_; }
  std::string file(const char* name);

 private:
  std::string dir_;
  std::vector<std::string> files_;
};

}  // namespace fcv
