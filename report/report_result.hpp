// report/report_result.hpp — what `fcv report` computes (report/compute.cpp, report/compute3d.cpp), before any of
// it is written: the renderers (report/render_markdown.cpp, report/render_json.cpp) turn this into report.md and
// report.json, and nothing in them runs a method.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>


#include "fuzz/campaign.hpp"
#include "harness/compare.hpp"
#include "harness/regions.hpp"
#include "report/plots.hpp"
#include "report/report.hpp"

namespace fcv::report {

// The kernel checker's agreements on one run: the spread sample and, per path, how many it agreed on.
struct CheckAgreement {
  std::uint64_t sample = 0, qh_agree = 0, gmp_agree = 0, lp_agree = 0, batch_agree = 0;
};
CheckAgreement agreement(const CompareResult& cmp);

// The tier statistics of one object (report/tiers.cpp): (row, which stage decided how many signs).
using TierRows = std::vector<std::pair<std::string, StageCounts>>;
TierRows tier_rows(const ContactSet& cs, std::uint64_t sample);

// One planar corpus object: every report method on all its quadruples; the hull peers on a sample.
struct ObjectRun {
  CompareResult cmp;
  CompareResult peers;
  CheckAgreement check;
  TierRows tiers;
  const MethodResult* m(const Method* method) const;
};

// The third reference: one exact-geometry object, judged on itself and on its unit-normal twin; `rounded` is the
// corpus/2d run of the same object with the same count, when there is one.
struct ExactRun {
  std::string name;  // the corpus object's name
  CompareResult exact, unit;
  CheckAgreement check;  // on the exact file
  TierRows tiers;        // of the exact file
  const ObjectRun* rounded = nullptr;
};

// A shrunk reproducer of corpus/regressions: the judge's verdict and the float methods that disagree.
struct RegressionRow {
  std::string file;
  Verdict truth = Verdict::NotFC;
  std::string wrong;  // "`a`, `b` (failed)", or empty
};

// 3D: a solid and its twin (the third reference).
struct ExactRun3D {
  CompareResult exact, unit;
};

// 3D: seed 000's Table 1 on one object.
struct Table1Row {
  std::string object;
  std::size_t n = 0;
  CompareResult cmp;
  double unfiltered = 0, filter_seconds = 0, complete_on_passes = 0;
  std::uint64_t passes = 0, fc_kept = 0;
};

// The methods of each part, chosen by tier, domain and tags (report/compute.cpp says which).
struct ReportMethods {
  const Method* judge = nullptr;                 // planar judge (tag "judge")
  std::vector<const Method*> planar;             // the planar runs: the judge, then tag "report" by family
  std::vector<const Method*> peers;              // the sample runs: thesis methods that decide per quadruple, peers
  std::vector<const Method*> spatial_peers;      // 3D: complete, then the spatial peers
  std::vector<const Method*> spatial_filters;    // 3D: the report's filters (tag "report")
  const Method* table1_filter = nullptr;         // 3D: the paper's filter (tag "table1")
};

// The seed-004 section (report/ponce.cpp).
struct PonceRuns {
  std::vector<CompareResult> lemma1;      // planar objects: Lemma 1's readings vs exact
  std::vector<CompareResult> lemma1_normals;  // solids: the readings on the contact normals vs lp-normals
  std::vector<CompareResult> concurrent;  // solids: concurrent tests and Prop. 1 vs complete
  std::vector<CompareResult> theta;       // solids × readings: Def. 6 vs its oracle
  std::vector<RegionsResult> regions;     // the tetrahedron, m = 3 … ponce_m_max; polyhedron-18, m = 3 … min(5, it)
};

// `report --shard` / `--merge` (report/shards.cpp, docs/sharding.md §Report shards): the all-quadruple compares of
// the report, by key, as written by a shard or merged from the shards' partial results.
struct ShardedCompares {
  std::vector<std::pair<std::string, std::string>> written;  // --shard: (key, the compare's partial result, JSON)
  std::map<std::string, CompareResult> merged;               // --merge
};

struct ReportResult {
  ReportOptions opt;
  ShardedCompares shards;
  ReportMethods methods;
  std::size_t objects = 0, objects3d = 0;
  std::vector<ObjectRun> runs;
  std::vector<ExactRun> xruns;
  bool fuzz = false, fuzz3 = false;
  fuzz::FuzzResult fz, fz3;
  std::vector<RegressionRow> regressions, regressions3d;
  std::vector<CompareResult> linearized;  // 3D: complete against the peers, per object
  std::vector<ExactRun3D> xruns3d;
  std::vector<Table1Row> table1;
  std::vector<CompareResult> external;  // the user's external methods, per object (report/extras.cpp)
  std::vector<SweepLine> sweep;         // the precision sweep (report/extras.cpp)
  PonceRuns ponce;                      // seed 004 (report/ponce.cpp)
};

// The class-by-method fault table of a fuzz campaign (both dims; report/render_markdown.cpp).
std::string fuzz_class_table(const fuzz::FuzzResult& fz, bool spatial);
std::string exact_geometry_section(const ReportResult& r);

// report/extras.cpp
void external_runs(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d, ReportResult& r);
void sweep_runs(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d, ReportResult& r);
std::string extras_markdown(const ReportResult& r);
// report/ponce.cpp
void ponce_runs(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d, ReportResult& r);
std::string ponce_markdown(const ReportResult& r);
void ponce_json(Json& j, const ReportResult& r);
void extras_json(Json& j, const ReportResult& r);
// report/plots.cpp: the report's pictures' data (written by plots_json, report/plots.hpp)
Plots report_plots(const ReportResult& r, const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d);

// report/shards.cpp. One all-quadruple compare of the report, named by key: run whole, run on --shard (its partial
// result kept in r.shards.written), or taken from the merged partial results (--merge).
CompareResult all_quadruples(ReportResult& r, const std::string& key, const ContactSet& cs,
                             const std::vector<std::string>& methods, CompareOptions co);
// --merge: reads and checks the partial results of every shard (one set of inputs, every shard once) and merges
// each compare; a defect is an InputError naming the file. objects3d: the solids of seed 000's Table 1.
void read_merged(ReportResult& r, const std::vector<ContactSet>& objects, const std::vector<ExactVariant>& exact2d,
                 const std::vector<ContactSet>& objects3d);
// --shard: the partial result of this shard (docs/formats.md §Gate and report partial results).
std::string report_partial_json(const ReportResult& r, const std::vector<ContactSet>& objects,
                                const std::vector<ExactVariant>& exact2d, const std::vector<ContactSet>& objects3d);

// report/compute3d.cpp: the contact sets of seed 000's Table 1 (a fixed-seed subsample of n contacts per solid), and
// its rows (the all-quadruple compares only, on a shard).
std::vector<ContactSet> table1_sets(const std::vector<ContactSet>& objects3d, unsigned n);
void table1_runs(const std::vector<ContactSet>& objects3d, ReportResult& r);

// report/compute.cpp
ReportResult compute_report(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d,
                            const ReportOptions& opt, const std::vector<ExactVariant>& exact2d,
                            const std::vector<ExactVariant>& exact3d);
// report/compute3d.cpp
void compute_spatial(const std::vector<ContactSet>& objects, const std::vector<ExactVariant>& exact3d,
                     ReportResult& r);
// report/render_markdown.cpp, report/render_markdown3d.cpp, report/render_json.cpp
std::string render_markdown(const ReportResult& r);
std::string render_markdown_3d(const ReportResult& r);
std::string render_json(const ReportResult& r);
void render_json_3d(const ReportResult& r, Json& j);

}  // namespace fcv::report
