// harness/verdicts_file.hpp — per-grasp answers (`fcv compare --verdicts OUT`, `fcv gate` per object): every
// query's verdict of the oracle and of each method, in the binary format of docs/formats.md §Verdicts
// (scripts/fcv_verdicts.py reads it into numpy arrays).
#pragma once
#include <string>

#include "harness/compare.hpp"

namespace fcv {

// r must come from compare() with CompareOptions::keep_verdicts and keep_oracle. Throws InputError(path, 0) when
// the file cannot be written.
void write_verdicts_file(const std::string& path, const ContactSet& cs, const CompareResult& r);

}  // namespace fcv
