// peers/scipy_hull.cpp — see scipy_peer.hpp.
#include "peers/scipy_hull.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "exact/facet_rule_exactly.hpp"
#include "peers/python_peer.hpp"
#include "peers/qhull_peer.hpp"
#include "model/contacts_io.hpp"

namespace fcv {

namespace {
constexpr const char* kScript = "peer_scipy_hull.py";
}  // namespace

bool scipy_available() {
  static const int ok = [] {
    if (access(peer_script(kScript).c_str(), R_OK) != 0) return 0;
    return served_peer_ready(kScript) || python_can_import("scipy.spatial") ? 1 : 0;  // the server, else a plain probe
  }();
  return ok != 0;
}

const char* scipy_why_unavailable() {
  return "needs Python with scipy (FCV_PYTHON, default the source tree's .venv) and scripts/peer_scipy_hull.py";
}

void scipy_hull_status(const ContactSet& cs, const std::vector<Quad>& quads, std::vector<Verdict>& status) {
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
  const int rc = run_served_peer_script(kScript, {cf, qf, of});
  std::ifstream in(of);
  status.clear();
  std::string l;
  while (std::getline(in, l)) status.push_back(l == "1" ? Verdict::FC : l == "2" ? Verdict::Failed : Verdict::NotFC);
  if (rc != 0 || status.size() != quads.size())
    throw std::runtime_error("scipy-hull: the peer script failed (exit " + std::to_string(rc) + ")");
}

Method make_scipy_hull() {
  Method m;
  m.info = {"scipy-hull", Tier::Float, Contract::DecidesFC, Domain::PlanarFrictionless,
            "scipy.spatial.ConvexHull defaults (Python), offsets < 0", {"planar-float", "peer", "hull-peer", "python"}};
  m.decide = scipy_hull_status;
  m.batch = 200000;  // one Python process per batch
  m.decide_all = [](const ContactSet& cs, BitVec& out, const Progress& p) {  // one batch per top index, colex order
    const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
    BitWriter bits(out);
    std::vector<Quad> chunk;
    std::vector<Verdict> st;
    for (std::uint32_t l = 3; l < n; ++l) {
      chunk.clear();
      for (std::uint32_t k = 2; k < l; ++k)
        for (std::uint32_t j = 1; j < k; ++j)
          for (std::uint32_t i = 0; i < j; ++i) chunk.push_back(Quad{i, j, k, l});
      scipy_hull_status(cs, chunk, st);
      for (auto x : st) bits.push(x == Verdict::FC);
      p(quad_count(l + 1), quad_count(n));
    }
  };
  // the rule exactly: origin strictly inside
  m.exactly = [](const ContactSet& cs, const Quad& q) { return ex::facet_rule_exactly(cs, q, ex::FacetRule::StrictAtLeast, 0.0); };
  m.rounded_wrenches = flt::peer_wrenches;
  m.can_fail = true;
  m.failure = Failure::HullFailed;
  m.available = scipy_available;
  m.why_unavailable = scipy_why_unavailable();
  return m;
}

}  // namespace fcv
