// peers/socp.cpp — see socp_peer.hpp.
#include "peers/socp.hpp"

#include "peers/linearized.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "peers/python_peer.hpp"
#include "model/contacts_io.hpp"

namespace fcv {

namespace {
constexpr const char* kScript = "peer_socp.py";

// "STATUS WALL SOLVER": status one of 0 1 2, two numbers, nothing else.
bool parse_answer(const std::string& line, SocpAnswer& a) {
  std::istringstream in(line);
  std::string st, wall, solver, extra;
  if (!(in >> st >> wall >> solver) || (in >> extra)) return false;
  if (st != "0" && st != "1" && st != "2") return false;
  a.status = static_cast<std::uint8_t>(st[0] - '0');
  char* end = nullptr;
  a.wall_seconds = std::strtod(wall.c_str(), &end);
  if (end != wall.c_str() + wall.size()) return false;
  a.solver_seconds = std::strtod(solver.c_str(), &end);
  return end == solver.c_str() + solver.size();
}
}  // namespace

bool socp_available() {
  static const int ok = [] {
    if (access(peer_script(kScript).c_str(), R_OK) != 0) return 0;
    return served_peer_ready(kScript) || python_can_import("cvxpy, clarabel") ? 1 : 0;  // the server, else a plain probe
  }();
  return ok != 0;
}

const char* socp_why_unavailable() {
  return "needs Python with cvxpy and clarabel (FCV_PYTHON, default the source tree's .venv) and scripts/peer_socp.py";
}

void socp_float_status(const ContactSet& cs, const std::vector<std::vector<std::uint32_t>>& grasps,
                       std::vector<SocpAnswer>& out) {
  out.clear();
  if (cs.dim != 3) throw std::runtime_error("socp-float: the contact set must be dim 3");
  if (grasps.empty()) return;
  PeerTempDir dir("socp");
  const std::string cf = dir.file("c.contacts"), qf = dir.file("q.grasps"), of = dir.file("out.txt");
  write_contacts_file(cf, cs);
  {
    std::ofstream q(qf, std::ios::binary);
    std::string line;
    for (const auto& g : grasps) {
      line.clear();
      for (std::size_t i = 0; i < g.size(); ++i) {
        if (i) line += ' ';
        line += std::to_string(g[i]);
      }
      line += '\n';
      q.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
    if (!q) throw std::runtime_error("socp-float: cannot write " + qf);
  }
  const int rc = run_served_peer_script(kScript, {cf, qf, of});
  if (rc != 0) throw std::runtime_error("socp-float: the peer script failed (exit " + std::to_string(rc) + ")");
  std::ifstream in(of);
  std::string l;
  long lineno = 0;
  while (std::getline(in, l)) {
    ++lineno;
    SocpAnswer a{};
    if (!parse_answer(l, a))
      throw std::runtime_error("socp-float: bad answer line " + std::to_string(lineno) + " from the peer script");
    out.push_back(a);
  }
  if (out.size() != grasps.size())
    throw std::runtime_error("socp-float: the peer script answered " + std::to_string(out.size()) + " of " +
                             std::to_string(grasps.size()) + " grasps");
}

Method make_socp_float() {
  Method m;
  m.info = {"socp-float", Tier::Float, Contract::DecidesFC, Domain::SpatialFrictional,
            "seed 000 §7.1, Han, Trinkle & Li 2000 as a float SOCP (cvxpy + Clarabel, default tolerances)",
            {"spatial-float", "peer", "python"}};
  m.decide = [](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    std::vector<std::vector<std::uint32_t>> g;
    for (const auto& q : qs) g.push_back({q[0], q[1], q[2], q[3]});
    std::vector<SocpAnswer> a;
    socp_float_status(cs, g, a);
    out.clear();
    for (const auto& x : a) out.push_back(x.status == 1 ? Verdict::FC : x.status == 2 ? Verdict::Failed : Verdict::NotFC);
  };
  m.can_fail = true;
  m.failure = Failure::SolverFailed;
  m.available = socp_available;
  m.why_unavailable = socp_why_unavailable();
  return m;
}

}  // namespace fcv
