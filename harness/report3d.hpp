// harness/report3d.hpp — the 3D sections of `fcv report`: the certified oracle `complete` against the field's
// linearized tests and the float conic solver (on a fixed sample of grasps per object), and seed 000's Table 1
// (filter → complete pipeline against complete alone, all C(n,4) grasps of a fixed-seed n-contact subsample per
// object; n = 100 with `fcv report --full`), with the paper's numbers beside ours.
#pragma once
#include <string>
#include <vector>

#include "harness/embedded_corpus.hpp"
#include "harness/json.hpp"
#include "model/contacts.hpp"

namespace fcv {

struct Report3DOptions {
  bool timing = true;
  bool progress = true;
  unsigned table1_n = 30;          // contacts per object for Table 1 (100: the paper's, all contacts)
  unsigned spatial_sample = 1000;  // grasps per object for the linearized / socp table (0: none)
  // exact-geometry solids with their unit-normal twins (docs/exact-geometry.md): the third reference, on the same
  // number of grasps per object as the linearized table (none when empty or spatial_sample is 0)
  std::vector<ExactVariant> exact;
};

// Appends the sections to md and writes the "spatial" value (an object) into j.
void report_3d(const std::vector<ContactSet>& objects, const Report3DOptions& opt, std::string& md, Json& j);

}  // namespace fcv
