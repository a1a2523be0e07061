// model/contacts_io.cpp — see contacts_io.hpp for the format and the error contract.
#include "model/contacts_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace fcv {

InputError::InputError(std::string file, long line, std::string message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      file_(std::move(file)), line_(line), message_(std::move(message)) {}

ContactSet make_planar(std::string object, const std::vector<std::array<double, 4>>& v) {
  ContactSet cs;
  cs.object = std::move(object);
  cs.dim = 2;
  for (const auto& r : v) {
    Contact c;
    c.p = {r[0], r[1], 0.0};
    c.n = {r[2], r[3], 0.0};
    cs.contacts.push_back(c);
  }
  return cs;
}

namespace {

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F') || c == 'x' || c == 'X' ||
         c == 'p' || c == 'P' || c == '.' || c == '+' || c == '-';
}

std::string printable(std::string_view s) {
  std::string out;
  for (unsigned char c : s.substr(0, 40)) {
    if (c >= 0x20 && c < 0x7f) out += static_cast<char>(c);
    else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (s.size() > 40) out += "...";
  return out;
}

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && !(line[j] == ' ' || line[j] == '\t' || line[j] == '\r')) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool valid_name(std::string_view s) {
  if (s.empty() || s.size() > 200) return false;
  for (char c : s)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
          c == '-'))
      return false;
  return true;
}

bool parse_count(std::string_view t, long& out) {
  if (t.empty() || t.size() > 9) return false;
  long v = 0;
  for (char c : t) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  out = v;
  return true;
}

}  // namespace

bool parse_double(std::string_view token, double& out, std::string& why) {
  if (token.empty() || token.size() > 400) {
    why = "bad number '" + printable(token) + "'";
    return false;
  }
  for (char c : token)
    if (!is_number_char(c)) {  // rejects nan, inf, infinity and anything strtod would read partially
      why = "bad number '" + printable(token) + "'";
      return false;
    }
  std::string s(token);
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);  // correctly rounded (glibc); exact for hex floats that fit
  if (end != s.c_str() + s.size() || end == s.c_str()) {
    why = "bad number '" + printable(token) + "'";
    return false;
  }
  if (!std::isfinite(v)) {
    why = "number out of range '" + printable(token) + "'";
    return false;
  }
  out = v;
  return true;
}

ContactSet parse_contacts(std::string_view text, const std::string& filename) {
  ContactSet cs;
  cs.file = filename;
  auto fail = [&](long line, const std::string& msg) -> void { throw InputError(filename, line, msg); };

  enum Stage { kMagic, kObject, kDim, kMu, kCount, kBody } stage = kMagic;
  long count = -1;
  long count_line = 0;
  long lineno = 0;
  long last_line = 1;  // the last line that has text or a newline
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    ++lineno;
    if (nl < text.size() || !line.empty()) last_line = lineno;
    pos = nl + 1;
    if (line.find('\0') != std::string_view::npos) fail(lineno, "NUL byte in text");
    std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    auto tok = split_ws(line);
    if (tok.empty()) {
      if (nl == text.size()) break;
      continue;
    }
    switch (stage) {
      case kMagic:
        if (tok[0] != "fcv-contacts") fail(lineno, "unknown header '" + printable(tok[0]) + "', expected 'fcv-contacts 1'");
        if (tok.size() != 2 || tok[1] != "1") fail(lineno, "unsupported format version, expected 'fcv-contacts 1'");
        stage = kObject;
        break;
      case kObject:
        if (tok[0] != "object") fail(lineno, "expected 'object NAME', got '" + printable(tok[0]) + "'");
        if (tok.size() != 2) fail(lineno, "'object' takes exactly one name");
        if (!valid_name(tok[1])) fail(lineno, "bad object name '" + printable(tok[1]) + "' (allowed: [A-Za-z0-9_.-]+)");
        cs.object = std::string(tok[1]);
        stage = kDim;
        break;
      case kDim:
        if (tok[0] != "dim") fail(lineno, "expected 'dim 2' or 'dim 3', got '" + printable(tok[0]) + "'");
        if (tok.size() != 2) fail(lineno, "'dim' takes exactly one value");
        if (tok[1] == "2") cs.dim = 2;
        else if (tok[1] == "3") cs.dim = 3;
        else fail(lineno, "dim must be 2 or 3, got '" + printable(tok[1]) + "'");
        stage = kMu;
        break;
      case kMu: {
        if (tok[0] != "mu") fail(lineno, "expected 'mu X', got '" + printable(tok[0]) + "'");
        if (tok.size() != 2) fail(lineno, "'mu' takes exactly one value");
        std::string why;
        if (!parse_double(tok[1], cs.mu, why)) fail(lineno, "mu: " + why);
        if (cs.mu < 0) fail(lineno, "mu must be >= 0");
        stage = kCount;
        break;
      }
      case kCount:
        if (tok[0] != "count") fail(lineno, "expected 'count N', got '" + printable(tok[0]) + "'");
        if (tok.size() != 2) fail(lineno, "'count' takes exactly one value");
        if (!parse_count(tok[1], count)) fail(lineno, "bad count '" + printable(tok[1]) + "'");
        if (count < 4) fail(lineno, "count " + std::to_string(count) + ": at least 4 contacts are needed");
        if (count > 100000) fail(lineno, "count " + std::to_string(count) + " is too large (at most 100000)");
        count_line = lineno;
        cs.contacts.reserve(static_cast<std::size_t>(count));
        stage = kBody;
        break;
      case kBody: {
        const std::size_t arity = cs.dim == 2 ? 4 : 6;
        if (static_cast<long>(cs.contacts.size()) >= count)
          fail(lineno, "more contact lines than count " + std::to_string(count));
        if (tok.size() != arity)
          fail(lineno, "contact line has " + std::to_string(tok.size()) + " numbers, dim " + std::to_string(cs.dim) +
                           " needs " + std::to_string(arity));
        double v[6];
        for (std::size_t i = 0; i < arity; ++i) {
          std::string why;
          if (!parse_double(tok[i], v[i], why)) fail(lineno, why);
        }
        Contact c;
        const std::size_t d = static_cast<std::size_t>(cs.dim);
        for (std::size_t i = 0; i < d; ++i) {
          c.p[i] = v[i];
          c.n[i] = v[d + i];
        }
        bool zero = true;
        for (std::size_t i = 0; i < d; ++i) zero = zero && c.n[i] == 0.0;
        if (zero) fail(lineno, "zero normal");
        cs.contacts.push_back(c);
        break;
      }
    }
    if (nl == text.size()) break;
  }
  if (stage != kBody) {
    const char* what = stage == kMagic ? "'fcv-contacts 1'" : stage == kObject ? "'object NAME'"
                       : stage == kDim ? "'dim'" : stage == kMu ? "'mu'" : "'count'";
    fail(last_line, std::string("unexpected end of file: missing ") + what);
  }
  if (static_cast<long>(cs.contacts.size()) != count)
    fail(count_line, "count says " + std::to_string(count) + " contacts, file has " + std::to_string(cs.contacts.size()));
  return cs;
}

ContactSet read_contacts_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "read error");
  return parse_contacts(ss.str(), path);
}

std::string hexfloat(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string format_contacts(const ContactSet& cs, const std::string& comment) {
  std::string out;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string l;
    while (std::getline(lines, l)) out += "# " + l + "\n";
  }
  out += "fcv-contacts 1\nobject " + cs.object + "\ndim " + std::to_string(cs.dim) + "\nmu " + hexfloat(cs.mu) +
         "\ncount " + std::to_string(cs.contacts.size()) + "\n";
  const std::size_t d = static_cast<std::size_t>(cs.dim);
  for (const auto& c : cs.contacts) {
    for (std::size_t i = 0; i < d; ++i) out += hexfloat(c.p[i]) + " ";
    for (std::size_t i = 0; i < d; ++i) out += hexfloat(c.n[i]) + (i + 1 < d ? " " : "\n");
  }
  return out;
}

void write_contacts_file(const std::string& path, const ContactSet& cs, const std::string& comment) {
  std::ofstream out(path, std::ios::binary);
  out << format_contacts(cs, comment);
  if (!out) throw InputError(path, 0, "cannot write file");
}

}  // namespace fcv
