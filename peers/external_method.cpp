// peers/external_method.cpp — what the plugin and the subprocess method share (see external_method.hpp).
#include "peers/external_method.hpp"

#include <cstdlib>
#include <mutex>

namespace fcv {

namespace external_detail {

namespace {
std::mutex& shutdown_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::function<void()>>& shutdown_steps() {
  static std::vector<std::function<void()>> s;
  return s;
}
}  // namespace

std::vector<double> flat_contacts(const ContactSet& cs) {
  std::vector<double> out;
  out.reserve(cs.size() * 2 * static_cast<std::size_t>(cs.dim));
  for (const auto& c : cs.contacts) {
    for (int k = 0; k < cs.dim; ++k) out.push_back(c.p[k]);
    for (int k = 0; k < cs.dim; ++k) out.push_back(c.n[k]);
  }
  return out;
}

std::string batch_where(std::uint64_t batch, const Quads& qs, const ContactSet& cs) {
  std::string s = "batch " + std::to_string(batch) + " (" + std::to_string(qs.size()) + " quadruples";
  if (!qs.empty())
    s += " from " + std::to_string(qs[0][0]) + " " + std::to_string(qs[0][1]) + " " + std::to_string(qs[0][2]) + " " +
         std::to_string(qs[0][3]);
  s += " of " + (cs.file.empty() ? std::string("the contact set") : cs.file) + ")";
  return s;
}

void on_shutdown(std::function<void()> f) {
  std::lock_guard<std::mutex> lock(shutdown_mutex());
  shutdown_steps();  // constructed before the exit handler is registered, so destroyed after it ran
  static const bool registered = [] { return std::atexit([] { shutdown_external_methods(); }) == 0; }();
  (void)registered;
  shutdown_steps().push_back(std::move(f));
}

MethodInfo external_info(const ExternalDecl& d, Domain domain, const std::string& source) {
  MethodInfo info;
  info.name = d.name;
  info.tier = Tier::Float;
  info.contract = d.contract;
  info.domain = domain;
  info.source = source;
  info.boundary = d.boundary;
  info.tags = {"external", domain == Domain::PlanarFrictionless ? "planar-float" : "spatial-float"};
  return info;
}

Domain choose_domain(const ExternalDecl& d, bool planar, bool spatial) {
  const std::string who = "method '" + d.name + "': ";
  if (!planar && !spatial) throw std::invalid_argument(who + "it decides neither planar nor spatial grasps");
  if (d.dim == 2 && !planar) throw std::invalid_argument(who + "declared dim=2 but it does not decide planar grasps");
  if (d.dim == 3 && !spatial) throw std::invalid_argument(who + "declared dim=3 but it does not decide spatial grasps");
  if (d.dim == 0 && planar && spatial)
    throw std::invalid_argument(who + "it decides planar and spatial grasps: declare dim=2 or dim=3");
  if (d.dim == 2) return Domain::PlanarFrictionless;
  if (d.dim == 3) return Domain::SpatialFrictional;
  return planar ? Domain::PlanarFrictionless : Domain::SpatialFrictional;
}

bool HeldSet::same(const ContactSet& cs) const {
  if (!held || dim != cs.dim || mu != cs.mu || data.size() != cs.size() * 2 * static_cast<std::size_t>(cs.dim))
    return false;
  std::size_t i = 0;
  for (const auto& c : cs.contacts) {
    for (int k = 0; k < cs.dim; ++k)
      if (data[i++] != c.p[k]) return false;
    for (int k = 0; k < cs.dim; ++k)
      if (data[i++] != c.n[k]) return false;
  }
  return true;
}

void HeldSet::take(const ContactSet& cs) {
  held = true;
  dim = cs.dim;
  mu = cs.mu;
  data = flat_contacts(cs);
}

}  // namespace external_detail

void shutdown_external_methods() {
  using namespace external_detail;
  std::vector<std::function<void()>> steps;
  {
    std::lock_guard<std::mutex> lock(shutdown_mutex());
    steps.swap(shutdown_steps());
  }
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) (*it)();
}

}  // namespace fcv
