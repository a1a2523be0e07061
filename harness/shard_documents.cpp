// harness/shard_documents.cpp — see shard_documents.hpp. nlohmann/json reads and writes the documents.
#include "harness/shard_documents.hpp"

#include <fstream>
#include <iterator>

#include "model/contacts_io.hpp"

namespace fcv {

using nlohmann::json;

std::string shard_document(const ShardDocumentKind& kind, Shard shard, const json& items) {
  const json doc = {{"format", kind.format}, {"version", 1}, {"inputs", kind.digest},
                    {"shard", {{"k", shard.k}, {"count", shard.count}}}, {kind.list, items}};
  return doc.dump() + "\n";
}

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

std::map<std::string, ShardItems> read_shard_documents(const ShardDocumentKind& kind,
                                                       const std::vector<std::string>& paths) {
  std::map<std::string, ShardItems> by_key;
  std::vector<std::string> shard_file;
  const std::string not_one = "not a partial result of " + kind.what + " (format " + kind.format + ", version 1";
  for (const auto& path : paths) {
    try {
      const json j = json::parse(file_text(path));
      if (!j.is_object() || j.value("format", "") != kind.format || j.at("version") != 1)
        throw InputError(path, 0, not_one + ")");
      if (j.at("inputs") != kind.digest)
        throw InputError(path, 0, "a partial result of " + kind.other + ": the digest of its inputs (" + kind.inputs + ") differs");
      const std::uint32_t k = j.at("shard").at("k"), count = j.at("shard").at("count");
      if (shard_file.empty()) shard_file.resize(count);
      if (count != shard_file.size() || k >= count)
        throw InputError(path, 0, "shard " + std::to_string(k) + "/" + std::to_string(count) + " does not fit " +
                                      paths[0] + "'s " + std::to_string(shard_file.size()) + " shards");
      if (!shard_file[k].empty())
        throw InputError(path, 0, "shard " + std::to_string(k) + "/" + std::to_string(count) + " is also in " + shard_file[k]);
      shard_file[k] = path;
      for (const auto& item : j.at(kind.list)) {
        ShardItems& s = by_key[item.at(kind.key).get<std::string>()];
        if (kind.compares) s.parts.push_back(partial_from_json(item.at("compare"), path));
        s.where.push_back(path);
        s.items.push_back(item);
      }
    } catch (const json::exception& e) {
      throw InputError(path, 0, not_one + ": " + e.what() + ")");
    } catch (const std::invalid_argument& e) {
      throw InputError(path, 0, e.what());
    }
  }
  for (std::size_t k = 0; k < shard_file.size(); ++k)
    if (shard_file[k].empty())
      throw InputError(paths[0], 0, "shard " + std::to_string(k) + "/" + std::to_string(shard_file.size()) + " is missing");
  return by_key;
}

CompareResult merge_items(const ShardItems& items, const std::string& key) {
  try {
    return merge_partial_results(items.parts, items.where);
  } catch (const std::invalid_argument& e) {
    throw InputError(items.where.at(0), 0, key + ": " + e.what());
  }
}

}  // namespace fcv
