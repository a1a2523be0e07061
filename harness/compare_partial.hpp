// harness/compare_partial.hpp — the partial result of one shard of a compare (docs/formats.md §Partial results):
// every count, tally and example of the shard's CompareResult, with the input's digest and the shard, written by
// `fcv compare --shard K/N --partial FILE` and read back by `fcv merge`, which adds the N shards in order
// (merge_compare) and renders the whole run's table and JSON — byte for byte those of the unsharded run.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "harness/compare.hpp"
#include "model/contacts.hpp"

namespace fcv {

// A digest of a contact set's numbers (FNV-1a over dim, μ and every coordinate's bits), in hex: shards of one input.
std::string contacts_digest(const ContactSet& cs);

struct PartialResult {
  CompareResult result;
  std::string digest;
  std::uint64_t max_examples = 5;
};

// The partial result's text (JSON, one line), and the same document as JSON (a gate's or report's shard holds one per
// compare: harness/shard_documents.hpp).
std::string partial_json(const CompareResult& r, const ContactSet& cs, std::size_t max_examples);
nlohmann::json partial_doc(const CompareResult& r, const ContactSet& cs, std::size_t max_examples);
// Reads one partial result; a method fcv does not know (an external method of the shard's run) is registered from
// its recorded description, as a method that cannot be run. Throws std::invalid_argument "PATH: what is wrong".
PartialResult read_partial(const std::string& path);
// The same from the text of one (where: the name in messages; `fcv gate` keeps one per object in its partials).
PartialResult partial_from_text(const std::string& text, const std::string& where);
PartialResult partial_from_json(const nlohmann::json& doc, const std::string& where);
// The N partial results of one run (any order on input), checked (one input, one set of methods, every shard
// once) and merged in shard order. Throws std::invalid_argument.
CompareResult merge_partials(const std::vector<std::string>& paths);
// The same on partial results already read (paths[i]: where parts[i] came from, for the messages).
CompareResult merge_partial_results(const std::vector<PartialResult>& parts, const std::vector<std::string>& paths);

}  // namespace fcv
