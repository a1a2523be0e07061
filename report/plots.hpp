// report/plots.hpp — the plots JSON that scripts/fcv_plots.py draws (docs/cli.md §Pictures), one writer for both
// of its producers: `fcv report` (report/plots.cpp fills it from the report's runs) and `fcv gate --plots`
// (gate/outputs.cpp fills it from the test cases).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "harness/json.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::report {

// The precision sweep: one method family at growing mantissas, faults summed over the objects.
struct SweepPoint {
  std::string precision;
  std::uint64_t bits = 0, queries = 0, faults = 0, rounding = 0, algorithmic = 0;
};
struct SweepLine {
  std::string method, what;
  std::vector<SweepPoint> points;
};

struct PlotExample {
  Quad quad{};
  bool oracle_fc = false;  // the method said the opposite
  std::string reproducer;  // a contacts file, or ""
};
struct PlotMethod {
  std::string name;
  std::uint64_t false_positive = 0, false_negative = 0, boundary_faults = 0;
  std::vector<std::uint64_t> fp_per_contact, fn_per_contact;  // faulting quadruples per contact
  std::vector<PlotExample> examples;
};
struct PlotObject {
  std::string object, file;
  int dim = 2;
  double mu = 0;
  std::vector<Contact> contacts;
  std::uint64_t queries = 0;
  std::vector<PlotMethod> methods;
};
struct PlotFuzzMethod {
  std::string name;
  std::uint64_t false_positive = 0, false_negative = 0, failed = 0;
};
struct PlotFuzzClass {
  std::string name;
  std::uint64_t queries = 0;
  std::vector<PlotFuzzMethod> methods;
};
struct PlotTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
struct Plots {
  std::string title;
  std::vector<PlotObject> objects;
  std::vector<PlotFuzzClass> fuzz;
  std::vector<SweepLine> sweep;
  std::vector<PlotTable> tables;
};

std::string plots_json(const Plots& p);
// The sweep as a JSON array (the plots JSON's and report.json's "sweep").
void sweep_json(Json& j, const std::vector<SweepLine>& sweep);

}  // namespace fcv::report
