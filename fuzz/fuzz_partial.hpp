// fuzz/fuzz_partial.hpp — the partial result of one shard of a fuzzing campaign (`fcv fuzz --shard K/N --partial
// P`, docs/formats.md §Fuzz partial results) and its merge (`fcv fuzz --merge P…`): each unit's tally
// (fuzz/campaign.hpp FuzzUnit) with its reproducers, in the shard documents of harness/shard_documents.hpp, tied
// to the campaign's options by a digest.
#pragma once
#include <string>
#include <vector>

#include "fuzz/campaign.hpp"

namespace fcv::fuzz {

// The digest of what decides a campaign's units and tallies: dim, count, seed, methods, classes, reproducers, the
// whole sets' count, largest size and oracle quadruples.
std::string fuzz_inputs_digest(const FuzzOptions& opt);
std::string fuzz_partial_document(const FuzzOptions& opt, Shard shard, const std::vector<UnitResult>& units);
// Every shard's units, checked (one campaign, every shard once, every unit once and as the options define it),
// in position order; a defect throws InputError naming the file.
std::vector<UnitResult> read_fuzz_partials(const FuzzOptions& opt, const std::vector<std::string>& paths);

}  // namespace fcv::fuzz
