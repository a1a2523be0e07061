// tests/python_checker.hpp — certificates judged by the independent checker: the contact set is written to a file,
// `compare` (the spatial judge, complete) writes its certificates and compare JSON for the given quadruples, and
// scripts/check_certificates.py (exact rationals in Python, no code shared with the C++) re-verifies every one of
// them, with --compare-json (the certificates cover exactly the compared queries) and --max-undecided equal to the
// undecided count the compare reported. A test asserting CompleteOracle::valid on a certificate that decide() already
// validated could not fail; this can.
#pragma once
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "harness/compare.hpp"
#include "harness/compare_render.hpp"
#include "model/contacts_io.hpp"

namespace fcv::testing_support {

struct PythonCheck {
  int status = -1;              // the checker's exit status (0: every certificate valid)
  std::string output;           // its summary and `invalid:` lines
  std::uint64_t fc = 0, not_fc = 0, undecided = 0;
};

inline PythonCheck python_check_certificates(const ContactSet& set, const std::vector<Quad>& qs) {
  static int serial = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fcv-pycheck-" + std::to_string(::getpid()) + "-" + std::to_string(serial++));
  std::filesystem::create_directories(dir);
  ContactSet cs = set;
  cs.file = (dir / "set.contacts").string();
  if (cs.object.empty()) cs.object = "test";
  write_contacts_file(cs.file, cs, "written by tests/python_checker.hpp");
  CompareOptions so;
  so.progress = false;
  so.quads = &qs;
  so.certificates = (dir / "certs.json").string();
  const CompareResult r = compare(cs, {}, so);
  Json j;
  compare_json(j, r, false);
  std::ofstream((dir / "compare.json").string()) << j.str() << "\n";
  const std::string src = FCV_SOURCE_DIR;
  const std::string cmd = src + "/.venv/bin/python " + src + "/scripts/check_certificates.py " + so.certificates +
                          " --contacts " + cs.file + " --compare-json " + (dir / "compare.json").string() +
                          " --max-undecided " + std::to_string(r.oracle_undecided) + " --quiet > " +
                          (dir / "out.txt").string() + " 2>&1";
  PythonCheck pc;
  const int rc = std::system(cmd.c_str());
  pc.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in((dir / "out.txt").string());
  pc.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  pc.fc = r.oracle_fc, pc.not_fc = r.oracle_not_fc, pc.undecided = r.oracle_undecided;
  std::filesystem::remove_all(dir);
  return pc;
}

}  // namespace fcv::testing_support
