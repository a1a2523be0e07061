// harness/scipy_peer.cpp — see scipy_peer.hpp.
#include "harness/scipy_peer.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "model/contacts_io.hpp"

namespace fcv {

namespace {
std::string python() {
  const char* p = std::getenv("FCV_PYTHON");
  return p && *p ? p : FCV_DEFAULT_PYTHON;
}
std::string script() {
  const char* s = std::getenv("FCV_SCRIPTS");
  return std::string(s && *s ? s : FCV_DEFAULT_SCRIPTS) + "/peer_scipy_hull.py";
}
std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}
}  // namespace

bool scipy_available() {
  static const int ok = [] {
    if (access(python().c_str(), X_OK) != 0 || access(script().c_str(), R_OK) != 0) return 0;
    const std::string cmd = quote(python()) + " -c 'import scipy.spatial' >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0 ? 1 : 0;
  }();
  return ok != 0;
}

const char* scipy_why_unavailable() {
  return "needs Python with scipy (FCV_PYTHON, default the source tree's .venv) and scripts/peer_scipy_hull.py";
}

void scipy_hull_status(const ContactSet& cs, const std::vector<Quad>& quads, std::vector<std::uint8_t>& status) {
  char dir[] = "/tmp/fcv-scipy-XXXXXX";
  if (!mkdtemp(dir)) throw std::runtime_error("scipy-hull: cannot make a temporary directory");
  const std::string d = dir, cf = d + "/c.contacts", qf = d + "/q.quads", of = d + "/out.txt";
  write_contacts_file(cf, cs);
  {
    std::ofstream q(qf, std::ios::binary);
    char line[64];
    for (const auto& x : quads) {
      const int n = std::snprintf(line, sizeof line, "%u %u %u %u\n", x[0], x[1], x[2], x[3]);
      q.write(line, n);
    }
  }
  const std::string cmd = quote(python()) + " " + quote(script()) + " " + quote(cf) + " " + quote(qf) + " " + quote(of);
  const int rc = std::system(cmd.c_str());
  std::ifstream in(of);
  status.clear();
  std::string l;
  while (std::getline(in, l)) status.push_back(static_cast<std::uint8_t>(l == "1" ? 1 : l == "2" ? 2 : 0));
  std::remove(cf.c_str());
  std::remove(qf.c_str());
  std::remove(of.c_str());
  rmdir(dir);
  if (rc != 0 || status.size() != quads.size())
    throw std::runtime_error("scipy-hull: the peer script failed (exit " + std::to_string(rc) + ")");
}

}  // namespace fcv
