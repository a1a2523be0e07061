// model/off_mesh.cpp — see off_mesh.hpp. Comments start with '#'; the header "OFF", then "V F E", V vertex lines of
// three numbers, F face lines "k i_1 … i_k" (k ≥ 3, indices in range, no index twice).
#include "model/off_mesh.hpp"

#include <fstream>
#include <sstream>

#include "model/contacts_io.hpp"

namespace fcv {

namespace {
struct Lines {
  std::string_view text;
  std::size_t pos = 0;
  long line = 0;
  // the next line with tokens (comments and blank lines skipped); false at the end
  bool next(std::vector<std::string>& tok) {
    while (pos < text.size()) {
      const std::size_t e = text.find('\n', pos);
      std::string_view l = text.substr(pos, e == std::string_view::npos ? std::string_view::npos : e - pos);
      pos = e == std::string_view::npos ? text.size() : e + 1;
      ++line;
      const std::size_t h = l.find('#');
      if (h != std::string_view::npos) l = l.substr(0, h);
      tok.clear();
      std::istringstream in{std::string(l)};
      std::string t;
      while (in >> t) tok.push_back(t);
      if (!tok.empty()) return true;
    }
    return false;
  }
};
long count_of(const std::string& t, const std::string& file, long line, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (!end || *end || v < 0 || v > 1000000) throw InputError(file, line, std::string("bad ") + what + " '" + t + "'");
  return v;
}
}  // namespace

OffMesh parse_off(std::string_view text, const std::string& filename) {
  if (text.find('\0') != std::string_view::npos) throw InputError(filename, 0, "NUL byte in text");
  Lines ls{text};
  std::vector<std::string> tok;
  if (!ls.next(tok) || tok[0] != "OFF") throw InputError(filename, ls.line, "expected the header 'OFF'");
  if (tok.size() != 1) throw InputError(filename, ls.line, "'OFF' takes no values on its line");
  if (!ls.next(tok)) throw InputError(filename, ls.line, "unexpected end of file: missing 'V F E'");
  if (tok.size() != 3) throw InputError(filename, ls.line, "expected 'V F E' (three counts)");
  const long nv = count_of(tok[0], filename, ls.line, "vertex count");
  const long nf = count_of(tok[1], filename, ls.line, "face count");
  OffMesh m;
  m.file = filename;
  for (long i = 0; i < nv; ++i) {
    if (!ls.next(tok)) throw InputError(filename, ls.line, "unexpected end of file: missing vertex lines");
    if (tok.size() != 3) throw InputError(filename, ls.line, "a vertex line has 3 numbers");
    std::array<double, 3> v{};
    for (int d = 0; d < 3; ++d) {
      std::string why;
      if (!parse_double(tok[static_cast<std::size_t>(d)], v[static_cast<std::size_t>(d)], why))
        throw InputError(filename, ls.line, why);
    }
    m.vertices.push_back(v);
  }
  for (long f = 0; f < nf; ++f) {
    if (!ls.next(tok)) throw InputError(filename, ls.line, "unexpected end of file: missing face lines");
    const long k = count_of(tok[0], filename, ls.line, "face size");
    if (k < 3) throw InputError(filename, ls.line, "a face has at least 3 vertices");
    if (static_cast<long>(tok.size()) != k + 1)
      throw InputError(filename, ls.line, "face line has " + std::to_string(tok.size() - 1) + " indices, says " +
                                              std::to_string(k));
    std::vector<int> face;
    for (long j = 1; j <= k; ++j) {
      const long idx = count_of(tok[static_cast<std::size_t>(j)], filename, ls.line, "vertex index");
      if (idx >= nv) throw InputError(filename, ls.line, "vertex index " + std::to_string(idx) + " out of range");
      for (int x : face)
        if (x == idx) throw InputError(filename, ls.line, "vertex index " + std::to_string(idx) + " twice in a face");
      face.push_back(static_cast<int>(idx));
    }
    m.faces.push_back(face);
  }
  if (ls.next(tok)) throw InputError(filename, ls.line, "more lines than the counts say");
  return m;
}

OffMesh read_off_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "read error");
  return parse_off(s.str(), path);
}

}  // namespace fcv
