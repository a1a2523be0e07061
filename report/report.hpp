// report/report.hpp — `fcv report` (library fcv_report, the room above fuzz/: it runs fuzz campaigns): the default
// campaign (docs/cli.md §report) → report.md and report.json, tables in the thesis' Table 4.1/4.2/4.3 column layout
// with the thesis' published numbers beside ours. Computed into a result (report/report_result.hpp) that separate
// renderers write; the prose is report/templates/report.md.in.
#pragma once
#include <string>
#include <vector>

#include "harness/embedded_corpus.hpp"
#include "model/quad.hpp"
#include "model/contacts.hpp"

namespace fcv {

struct ReportOptions {
  std::string out_dir = ".";
  std::string corpus_label = "embedded corpus (corpus/2d)";
  bool timing = true;      // false: no times in the outputs, so two runs give the same bytes
  bool progress = true;
  unsigned oracle_sample = 20000;  // --check-oracles on the report's run: quadruples per object for the per-quadruple paths (0: off)
  unsigned peer_sample = 20000;    // quadruples per object for the hull-based peers (0: no peer table)
  unsigned fuzz_count = 256;       // contact sets per degeneracy class in the fuzzing section (0: none)
  unsigned fuzz_count_3d = 16;     // the same for the spatial classes (with 3D objects; 0: none)
  unsigned table1_n = 30;          // 3D: contacts per object for seed 000's Table 1 (--full: 100, the paper's)
  unsigned spatial_sample = 1000;  // 3D: grasps per object for the complete-vs-linearized table (0: none)
  std::vector<std::string> external;  // external methods (registered by the caller) run on every corpus object
  unsigned sweep_sample = 2000;    // the precision sweep: quadruples per planar object (a tenth per solid; 0: none)
  bool pictures = true;            // OUT/plots.json and the pictures of scripts/fcv_plots.py beside report.md
  unsigned ponce_sample = 200;     // seed 004: grasps per object for Lemma 1, the concurrent tests, Def. 6 (0: none)
  unsigned ponce_m_max = 0;        // seed 004: fcv regions on the tetrahedron for m = 3 … this, and on polyhedron-18
                                   // for m = 3 … min(5, this) (0 or < 3: none; polyhedron-18 at m = 5 takes minutes)
  bool sharded = false;            // --shard given
  Shard shard;                     // --shard K/N: only the all-quadruple compares, on shard K (docs/sharding.md)
  std::string partial;             // with shard: the partial result's file (instead of the report)
  std::vector<std::string> merge;  // --merge: the report from every shard's partial result
};

// Writes OUT/report.md and OUT/report.json; returns the report.md text (with opt.shard: writes opt.partial only and
// returns ""). objects: planar frictionless sets (the
// thesis' tables); objects3d: spatial frictional sets (the 3D sections; none when empty); exact2d: exact-geometry
// variants (docs/exact-geometry.md) with their unit-normal twins, for the third reference (none when empty);
// exact3d: the same for the solids (with objects3d only).
std::string run_report(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d,
                       const ReportOptions& opt, const std::vector<ExactVariant>& exact2d = {},
                       const std::vector<ExactVariant>& exact3d = {});



}  // namespace fcv
