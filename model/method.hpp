// model/method.hpp — what every method of fcv is, at the bottom of the house (docs/architecture.md §Methods): the
// verdict a method gives a grasp, the input domain it takes, its tier and contract, and the one descriptor the
// harness runs. Each method file exports a make_…() that fills a Method; harness/registry.cpp lists them.
// The harness never asks for a method by name: it uses what the descriptor offers (an exact evaluation, rounded
// wrenches, an enumerator, an explanation, certificates) and the tags (which tables of the report show it).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/contacts.hpp"
#include "model/quad.hpp"
#include "model/wrench.hpp"

namespace fcv {

// A method's answer on one grasp. Failed: the method's own machinery failed (qhull error, solver error) and the
// method answered by its rule for failures (every method here: "not FC"); Undecided: an oracle that could not
// certify either answer (judged by no one).
enum class Verdict : std::uint8_t { NotFC = 0, FC = 1, Failed = 2, Undecided = 3 };
const char* verdict_name(Verdict v);  // "not-fc", "fc", "failed", "undecided"

// The input a method takes: four planar frictionless contacts (dim 2, μ = 0) or four spatial frictional contacts
// (dim 3, any μ ≥ 0).
enum class Domain { PlanarFrictionless, SpatialFrictional };
const char* domain_name(Domain d);  // "planar-frictionless-4", "spatial-frictional-4"
bool domain_accepts(Domain d, const ContactSet& cs);

enum class Tier { Float, Exact, Oracle };
enum class Contract { DecidesFC, Necessary, Sufficient };
const char* tier_name(Tier t);
const char* contract_name(Contract c);
// What a method answers on boundary grasps (equilibrium without force closure, docs/external-methods.md §Boundary
// grasps). Undeclared (every built-in method): judged like any grasp. Declared (external methods): boundary grasps
// are judged against the convention and their faults counted apart.
enum class Boundary { Undeclared, NotFC, FC, Either };
const char* boundary_name(Boundary b);  // "undeclared", "not-fc", "fc", "either"

// What a Failed verdict is called in tables and JSON.
enum class Failure { HullFailed, SolverFailed };
const char* failure_name(Failure f);  // "hull_failed", "solver_failed"

struct MethodInfo {
  std::string name;
  Tier tier = Tier::Float;
  Contract contract = Contract::DecidesFC;
  Domain domain = Domain::PlanarFrictionless;
  std::string source;             // paper + section
  // What the report and the default campaigns choose a method by (docs/architecture.md §Tags): "judge" (the
  // domain's default oracle), "report" (a column of the report's tables), "family:F" (its place among the thesis'
  // method families), "thesis" (the paper's own method, not a variant), "corrected" (fcv's correction of one),
  // "fma", "wrench-reference", "peer", "hull-peer", "linearized", "filter", "table1", "python", ...
  std::vector<std::string> tags;
  Boundary boundary = Boundary::Undeclared;  // external methods declare one
  // What a verdict is about: "force-closure" (every method judged by the FC oracles), or a property of its own that
  // only an oracle of the same property judges ("theta-span:round", …: seed 004's Def. 6, docs/ponce.md).
  std::string property = "force-closure";
  bool has_tag(const std::string& t) const;
};

using Quads = std::vector<Quad>;
// Verdicts of a batch of quadruples (out is resized to qs.size()).
using BatchDecide = std::function<void(const ContactSet&, const Quads&, std::vector<Verdict>&)>;
// Every C(n,4) quadruple in colex order, one bit each (FC), out sized by the caller; methods without failures only.
using WholeSetRun = std::function<void(const ContactSet&, BitVec&, const Progress&)>;
using OneQuad = std::function<bool(const ContactSet&, const Quad&)>;
using Explain = std::function<std::string(const ContactSet&, const Quad&)>;
using Enumerate = std::function<void(const ContactSet&, const QuadSink&, const Progress&, Shard)>;
// The verdicts of one shard (shard.count > 1) of the quadruples, one bit each (FC) by lexicographic position within
// the shard (model/quad.hpp shard_span), out sized by the caller; methods without failures only.
using ShardRun = std::function<void(const ContactSet&, Shard, BitVec&, const Progress&)>;

// A certifying oracle's run: verdicts, and per grasp the stage that produced its certificate and (when asked) the
// certificate as a JSON object (docs/formats.md §Certificates).
struct CertifiedBatch {
  std::vector<Verdict> verdicts;
  std::vector<std::string> stages;
  std::vector<std::string> certificates;  // filled only when asked
};
using Certify = std::function<void(const ContactSet&, const Quads&, int max_bits, bool with_certificates,
                                   CertifiedBatch&)>;

struct Method {
  MethodInfo info;
  BatchDecide decide;       // required
  WholeSetRun decide_all;   // optional: the fast whole-set run (planar methods that never fail)
  std::size_t batch = 4096; // quadruples per decide() call (a Python peer starts one process per call)
  bool concurrent = false;  // decide() may run on several batches at once (the harness then runs them so)
  // Optional: the same algorithm evaluated exactly (attribution: a fault that persists there is algorithmic). One
  // quadruple, or a whole-set run (enumerators: the same exact decisions on every quadruple at once).
  OneQuad exactly;
  WholeSetRun exactly_all;
  // Optional: the shard forms of decide_all and exactly_all (a sharded compare, docs/sharding.md). Without them a
  // shard is decided by `enumerate` when the method has one, else in batches (and evaluated exactly per quadruple).
  ShardRun decide_shard, exactly_shard;
  // Optional (planar): the wrenches as this code rounds them (the float-wrench reference, docs/faults.md).
  std::function<std::vector<FloatWrench>(const ContactSet&)> rounded_wrenches;
  Enumerate enumerate;      // optional: stream the FC quadruples (of one shard) without storing O(n⁴) anything
  Explain explain;          // optional: which test and branch decided a grasp
  Explain explain_exactly;  // optional: the same for the exact evaluation
  Certify certify;          // optional: a certifying oracle (verdicts with certificates)
  // Optional (sufficient exact methods): their verdicts with a certificate for every claim of FC, in the format of
  // docs/formats.md §Certificates (fc entries only; scripts/check_certificates.py checks them). `fcv compare
  // --claim-certificates DIR` writes them.
  Certify certify_claims;
  Failure failure = Failure::SolverFailed;  // what its Failed verdicts are called
  bool can_fail = false;                    // it answers Failed on some inputs (hull or solver errors)
  // What a fault that persists in the exact evaluation is called: "algorithmic", or "linearization" for the
  // polyhedral peers (the pyramid, not the arithmetic, is what disagrees).
  std::string persists_label = "algorithmic";
  std::function<bool()> available;  // empty: always available
  std::string why_unavailable;

  const std::string& name() const { return info.name; }
  bool is_available() const { return !available || available(); }
  bool spatial() const { return info.domain == Domain::SpatialFrictional; }
  bool filter() const { return info.contract == Contract::Necessary; }
  bool evaluates_exactly() const { return static_cast<bool>(exactly) || static_cast<bool>(exactly_all); }
};

// A planar method that never fails, from its one-quadruple decision and its whole-set run.
Method planar_method(MethodInfo info, OneQuad one, WholeSetRun all);

// A shard run from an enumerator (its FC quadruples of the shard, set in the shard's bit vector).
ShardRun shard_run_of(Enumerate e);

// One quadruple through a method's batch decider: true when it answers FC.
bool decides_fc(const Method& m, const ContactSet& cs, const Quad& q);

// A batch decider from a one-quadruple decision (methods that never fail).
BatchDecide batch_of(OneQuad one);
// A batch decider from a per-quadruple verdict.
BatchDecide batch_of_verdicts(std::function<Verdict(const ContactSet&, const Quad&)> one);

// A Method::certify_claims from one grasp's decision: true for a claim of FC, with its certificate (when asked:
// certificate non-null) and its stage.
using ClaimOne = std::function<bool(const ContactSet&, const Quad&, std::string* certificate, std::string& stage)>;
Certify claims_certifier(ClaimOne one);

}  // namespace fcv
