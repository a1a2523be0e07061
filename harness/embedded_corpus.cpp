// harness/embedded_corpus.cpp — the compiled-in corpus files, parsed (see embedded_corpus.hpp).
#include "harness/embedded_corpus.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "model/contacts_io.hpp"

namespace fcv {

namespace {
std::vector<ContactSet> objects_under(std::string_view dir) {
  std::vector<ContactSet> v;
  for (const auto& f : embedded_corpus())
    if (std::string_view(f.name).rfind(dir, 0) == 0 && std::string_view(f.name).ends_with(".contacts"))
      v.push_back(parse_contacts(std::string_view(f.data, f.size), f.name));
  return v;
}
}  // namespace

std::vector<ContactSet> embedded_objects() { return objects_under("corpus/2d/"); }
std::vector<ContactSet> embedded_objects_3d() { return objects_under("corpus/3d/"); }

namespace {
std::vector<ExactVariant> exact_pairs_under(const std::string& dir) {
  std::vector<ExactVariant> v;
  for (auto& e : objects_under(dir)) {
    if (e.file.rfind(dir + "unit/", 0) == 0) continue;
    const std::string twin = dir + "unit/" + e.file.substr(dir.size());
    auto u = objects_under(twin);
    if (u.size() != 1) throw std::logic_error("embedded corpus: no twin " + twin);
    v.push_back({std::move(e), std::move(u[0])});
  }
  return v;
}
}  // namespace

std::vector<ExactVariant> embedded_exact_objects() { return exact_pairs_under("corpus/2d-exact/"); }
std::vector<ExactVariant> embedded_exact_objects_3d() { return exact_pairs_under("corpus/3d-exact/"); }

std::vector<ExactVariant> exact_objects_in(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".contacts") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  std::vector<ExactVariant> v;
  for (const auto& f : files) v.push_back({read_contacts_file(dir + "/" + f), read_contacts_file(dir + "/unit/" + f)});
  return v;
}

std::vector<std::pair<std::string, std::string>> embedded_regressions() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& f : embedded_corpus())
    if (std::string_view(f.name).rfind("corpus/regressions/", 0) == 0) v.emplace_back(f.name, std::string(f.data, f.size));
  return v;
}

}  // namespace fcv
