// harness/embedded_corpus.cpp — the compiled-in corpus files, parsed (see embedded_corpus.hpp).
#include "harness/embedded_corpus.hpp"

#include <string_view>

#include "model/contacts_io.hpp"

namespace fcv {

namespace {
std::vector<ContactSet> objects_under(std::string_view dir) {
  std::vector<ContactSet> v;
  for (const auto& f : embedded_corpus())
    if (std::string_view(f.name).rfind(dir, 0) == 0) v.push_back(parse_contacts(std::string_view(f.data, f.size), f.name));
  return v;
}
}  // namespace

std::vector<ContactSet> embedded_objects() { return objects_under("corpus/2d/"); }
std::vector<ContactSet> embedded_objects_3d() { return objects_under("corpus/3d/"); }

std::vector<std::pair<std::string, std::string>> embedded_regressions() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& f : embedded_corpus())
    if (std::string_view(f.name).rfind("corpus/regressions/", 0) == 0) v.emplace_back(f.name, std::string(f.data, f.size));
  return v;
}

}  // namespace fcv
