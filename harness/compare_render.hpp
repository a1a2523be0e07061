// harness/compare_render.hpp — the compare result as the CLI prints it (a table) and as the JSON contract writes it
// (docs/cli.md §compare JSON). One result type; the planar and the spatial document keep their own field layouts
// (the contracts other tools read), written from shared blocks (the head, attribution, the third reference,
// examples, stage tallies).
#pragma once
#include <string>
#include <vector>

#include "harness/compare.hpp"
#include "harness/json.hpp"

namespace fcv {

void compare_json(Json& j, const CompareResult& r, bool with_timing = true);
std::string compare_table(const CompareResult& r);

// Shared blocks (also written by the fuzz and report documents).
void json_quads(Json& j, const std::vector<Quad>& qs);  // [[i,j,k,l],...]
void stages_json(Json& j, const StageCounts& c);

}  // namespace fcv
