// harness/shard_documents.hpp — the partial result of one shard of a run made of several compares (`fcv gate
// --shard`, `fcv report --shard`; docs/formats.md §Gate and report partial results): one JSON document with its
// format and version, the digest of the run's inputs, the shard K/N, and a list of items, each a compare's partial
// result (harness/compare_partial.hpp) under a key. Reading N of them checks that they are one run's (format,
// digest) and that every shard is there once, then gives each key's partial results in shard order, ready for
// merge_partial_results.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/compare_partial.hpp"
#include "model/quad.hpp"

namespace fcv {

struct ShardDocumentKind {
  std::string format;     // e.g. "fcv-report-partial" (version 1)
  std::string what;       // for messages: "fcv report"
  std::string list, key;  // the items' array and each item's key field: "compares", "key"
  std::string digest;     // the inputs' digest the documents must carry
  std::string other;      // for messages, when the digest differs: "another config"
  std::string inputs;     // and what the digest covers: "the config's text"
  bool compares = true;   // each item holds a compare's partial result under "compare" (fuzz units do not)
};

// One key's partial results, one per shard in shard order, with the files they came from and each item's JSON
// (for the caller's own fields).
struct ShardItems {
  std::vector<PartialResult> parts;
  std::vector<std::string> where;
  std::vector<nlohmann::json> items;
};

// The document of one shard: items is an array of objects, each with the key field and "compare" (a compare's
// partial result as JSON) beside the caller's own fields.
std::string shard_document(const ShardDocumentKind& kind, Shard shard, const nlohmann::json& items);
// Reads and checks the documents (any order); a defect throws InputError naming the file.
std::map<std::string, ShardItems> read_shard_documents(const ShardDocumentKind& kind,
                                                       const std::vector<std::string>& paths);
// One key's merged compare (merge_partial_results); a defect throws InputError naming the first file.
CompareResult merge_items(const ShardItems& items, const std::string& key);

}  // namespace fcv
