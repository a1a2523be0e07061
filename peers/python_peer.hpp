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
std::string shell_quote(const std::string& s);  // one POSIX-shell word: '...' with ' written as '\''

// True when peer_python() is executable and `import MODULES` (e.g. "cvxpy, clarabel") exits 0 in it.
bool python_can_import(const char* modules);

// Runs `peer_python() peer_script(script) ARGS...` through the shell (the script's stdout and stderr pass through).
// Returns the script's exit status, or -1 when it did not exit normally.
int run_peer_script(const char* script, std::initializer_list<std::string> args);
int run_peer_script(const char* script, const std::vector<std::string>& args);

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
