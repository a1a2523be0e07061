// harness/registry.hpp — the method registry (DESIGN.md §1). A method is a small value: name, tier, source,
// contract, input kind, and functions. The runner knows nothing about any single method.
#pragma once
#include <string>
#include <vector>

#include "float/planar_float_method.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv {

enum class Tier { Float, Exact, Oracle };
enum class Contract { DecidesFC, Necessary, Sufficient };

const char* tier_name(Tier t);
const char* contract_name(Contract c);

struct Method {
  std::string name;
  Tier tier;
  std::string source;    // paper + section
  Contract contract;
  std::string input;     // "planar-frictionless-4", ...
  void (*run_all)(const ContactSet&, BitVec&, const Progress&);
  bool (*decide)(const ContactSet&, const Quad&);
  const flt::PlanarFloatMethod* float_ops = nullptr;  // float methods: wrenches + exact evaluation, for attribution
  bool (*available)() = nullptr;                      // null: always available
  std::string why_unavailable;
  // Enumerators: stream FC quadruples grouped by anchor (fcv enumerate uses it; nothing O(n⁴) is stored).
  void (*enumerate)(const ContactSet&, const QuadSink&, const Progress&) = nullptr;
  // Float methods whose exact evaluation is a whole-set run (enumerators): the same algorithm with every decision
  // made exactly, all quadruples; used for attribution instead of float_ops->decide_exactly.
  void (*exactly_all)(const ContactSet&, BitVec&, const Progress&) = nullptr;
  // Hull-based peers: a status per quadruple (0 not FC, 1 FC, 2 hull failed — answered "not FC", counted apart),
  // one at a time or for a batch (the Python peer).
  std::uint8_t (*status)(const ContactSet&, const Quad&) = nullptr;
  void (*status_batch)(const ContactSet&, const std::vector<Quad>&, std::vector<std::uint8_t>&) = nullptr;
  bool hull_based() const { return status != nullptr || status_batch != nullptr; }
  // Enumerators: the same exact evaluation for one quadruple (Algorithm 1 on its four contacts decides it alone).
  bool (*exact_eval)(const ContactSet&, const Quad&) = nullptr;
  bool is_available() const { return available == nullptr || available(); }
  // Spatial methods: what a fault that persists in the exact evaluation (exact_eval) is called in tables —
  // "linearization" for the polyhedral peers, "algorithmic" otherwise; status 2 is a hull/solver failure.
  const char* algorithmic_label = "algorithmic";
  bool hull_flag = false;  // status 2 means "hull failed" (qhull) rather than "solver failed"
  bool spatial() const { return input.rfind("spatial", 0) == 0; }
  // Filters: which test and sub-case decided a grasp ("test N / branch"), for the method itself and for its exact
  // evaluation (soundness violations are tallied per test and branch).
  std::string (*explain)(const ContactSet&, const Quad&) = nullptr;
  std::string (*explain_exact)(const ContactSet&, const Quad&) = nullptr;
};

const std::vector<Method>& registry();
const Method* find_method(const std::string& name);  // null when unknown

}  // namespace fcv
