// report/template.hpp — the report's prose lives in report/templates/report.md.in (embedded at build time), in
// named sections with {{name}} placeholders; this reads the sections and fills them in. An unknown section or a
// placeholder left without a value is a bug in fcv (std::logic_error), never silently printed.
#pragma once
#include <map>
#include <string>

namespace fcv::report {

using Vars = std::map<std::string, std::string>;

class Template {
 public:
  explicit Template(const std::string& source);
  std::string fill(const std::string& section, const Vars& vars = {}) const;

 private:
  std::map<std::string, std::string> sections_;
};

// The embedded report/templates/report.md.in.
const Template& report_template();
// report_template().fill(section, vars)
std::string prose(const std::string& section, const Vars& vars = {});

}  // namespace fcv::report
