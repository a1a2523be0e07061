// model/contacts_io.hpp — reader and writer of the contacts file format (docs/formats.md, fixed).
//
//   fcv-contacts 1
//   object NAME          [A-Za-z0-9_.-]+
//   dim 2|3
//   mu X                 finite, >= 0
//   count N              then exactly N contact lines: px py nx ny (dim 2) or px py pz nx ny nz (dim 3)
//
// '#' starts a comment; blank lines are ignored. Numbers are C99 hex floats or decimals, read with correct rounding
// to the nearest double. The reader never crashes on any bytes: every defect raises InputError carrying FILE, LINE
// and one message; the CLI prints it as `fcv: FILE:LINE: message` and exits with status 2.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

#include "model/contacts.hpp"

namespace fcv {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, std::string message);
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  long line_;
  std::string message_;
};

// Parses a number token: hex float or decimal, the whole token, finite. Returns false (and a reason) otherwise.
bool parse_double(std::string_view token, double& out, std::string& why);

ContactSet parse_contacts(std::string_view text, const std::string& filename);
ContactSet read_contacts_file(const std::string& path);

// Writes the canonical form: header, then one contact per line with every number printed by %a.
std::string format_contacts(const ContactSet& cs, const std::string& comment = "");
void write_contacts_file(const std::string& path, const ContactSet& cs, const std::string& comment = "");

// %a of a double, as C99 printf writes it (glibc form, e.g. 0x1.8p-1, -0x0p+0).
std::string hexfloat(double x);

}  // namespace fcv
