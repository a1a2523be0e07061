// peers/python_peer.cpp — see python_peer.hpp.
#include "peers/python_peer.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace fcv {

std::string peer_python() {
  const char* p = std::getenv("FCV_PYTHON");
  return p && *p ? p : FCV_DEFAULT_PYTHON;
}

std::string peer_script(const char* name) {
  const char* s = std::getenv("FCV_SCRIPTS");
  return std::string(s && *s ? s : FCV_DEFAULT_SCRIPTS) + "/" + name;
}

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
