// harness/report.hpp — `fcv report` (library fcv_report, above fuzz/: it runs a fuzz campaign): the default campaign (DESIGN.md §5) → report.md and report.json, tables in
// the thesis' Table 4.1/4.2/4.3 column layout with the thesis' published numbers beside ours.
#pragma once
#include <string>
#include <vector>

#include "harness/embedded_corpus.hpp"
#include "model/contacts.hpp"

namespace fcv {

struct ReportOptions {
  std::string out_dir = ".";
  std::string corpus_label = "embedded corpus (corpus/2d)";
  bool timing = true;      // false: no times in the outputs, so two runs give the same bytes
  bool progress = true;
  unsigned oracle_sample = 20000;  // quadruples per object on which quickhull and exact-gmp re-check exact
  unsigned peer_sample = 20000;    // quadruples per object for the hull-based peers (0: no peer table)
  unsigned fuzz_count = 256;       // contact sets per degeneracy class in the fuzzing section (0: none)
};

// Writes OUT/report.md and OUT/report.json; returns the report.md text.
std::string run_report(const std::vector<ContactSet>& objects, const ReportOptions& opt);



}  // namespace fcv
