// peers/external_method.hpp — methods fcv does not contain: a user's force-closure predicate loaded as a plugin
// (peers/plugin.cpp, the C ABI of include/fcv/predicate.h) or run as a subprocess (peers/subprocess.cpp, the
// protocol of docs/external-methods.md §Subprocess protocol). Both make an ordinary Method descriptor (tier float,
// tag "external", the contract and boundary convention the user declares); harness/external.cpp parses the
// declarations and registers them.
// Contract: whatever the user declares (docs/external-methods.md §Declaring a method); fcv claims nothing more.
#pragma once
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/method.hpp"

namespace fcv {

struct ExternalDecl {
  std::string name;
  std::string kind;    // "plugin" or "cmd"
  std::string target;  // the library path, or the command line
  Contract contract = Contract::DecidesFC;
  Boundary boundary = Boundary::NotFC;
  int dim = 0;            // 0: the one domain the method serves
  std::string arg;        // plugins: fcv_init's argument
  double timeout = 60;    // cmd: seconds to wait for the hello and for each answer
  std::string base_dir;   // relative paths (and a command's working directory); "": the current directory
  std::string origin;     // where it was declared ("--method", "gate.toml:12"), for messages
};

// A run-time failure of an external method (a crash, a hang, a malformed answer, a nonzero return): the run
// stops with exit status 1; the message names the method and the batch.
struct ExternalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Method make_plugin_method(const ExternalDecl& d);   // peers/plugin.cpp; std::invalid_argument when it cannot load
Method make_command_method(const ExternalDecl& d);  // peers/subprocess.cpp; std::invalid_argument when it cannot start

// Every external method's end: fcv_end_set / fcv_fini, FCVE and the child's exit. Idempotent; also at exit.
void shutdown_external_methods();

namespace external_detail {
// The contact set as the ABI and the protocol carry it: n × 2·dim doubles, point then normal.
std::vector<double> flat_contacts(const ContactSet& cs);
// "batch B (C quadruples from i j k l of FILE)"
std::string batch_where(std::uint64_t batch, const Quads& qs, const ContactSet& cs);
// Registers a shutdown step (run once, in reverse order).
void on_shutdown(std::function<void()> f);
// The descriptor's common part: name, tier float, the declared contract and boundary, the domain, tags.
MethodInfo external_info(const ExternalDecl& d, Domain domain, const std::string& source);
// The domain from what the method serves (planar, spatial) and the declaration's dim.
Domain choose_domain(const ExternalDecl& d, bool planar, bool spatial);
// Remembers which contact set an external method holds (so it is sent once, not per batch).
struct HeldSet {
  bool held = false;
  int dim = 0;
  double mu = 0;
  std::vector<double> data;
  bool same(const ContactSet& cs) const;
  void take(const ContactSet& cs);
};
}  // namespace external_detail

}  // namespace fcv
