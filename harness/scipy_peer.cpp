// harness/scipy_peer.cpp — see scipy_peer.hpp.
#include "harness/scipy_peer.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "harness/python_peer.hpp"
#include "model/contacts_io.hpp"

namespace fcv {

namespace {
constexpr const char* kScript = "peer_scipy_hull.py";
}  // namespace

bool scipy_available() {
  static const int ok = [] {
    if (access(peer_script(kScript).c_str(), R_OK) != 0) return 0;
    return python_can_import("scipy.spatial") ? 1 : 0;
  }();
  return ok != 0;
}

const char* scipy_why_unavailable() {
  return "needs Python with scipy (FCV_PYTHON, default the source tree's .venv) and scripts/peer_scipy_hull.py";
}

void scipy_hull_status(const ContactSet& cs, const std::vector<Quad>& quads, std::vector<std::uint8_t>& status) {
  PeerTempDir dir("scipy");
  const std::string cf = dir.file("c.contacts"), qf = dir.file("q.quads"), of = dir.file("out.txt");
  write_contacts_file(cf, cs);
  {
    std::ofstream q(qf, std::ios::binary);
    char line[64];
    for (const auto& x : quads) {
      const int n = std::snprintf(line, sizeof line, "%u %u %u %u\n", x[0], x[1], x[2], x[3]);
      q.write(line, n);
    }
  }
  const int rc = run_peer_script(kScript, {cf, qf, of});
  std::ifstream in(of);
  status.clear();
  std::string l;
  while (std::getline(in, l)) status.push_back(static_cast<std::uint8_t>(l == "1" ? 1 : l == "2" ? 2 : 0));
  if (rc != 0 || status.size() != quads.size())
    throw std::runtime_error("scipy-hull: the peer script failed (exit " + std::to_string(rc) + ")");
}

}  // namespace fcv
