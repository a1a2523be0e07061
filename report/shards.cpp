// report/shards.cpp — `fcv report --shard K/N --partial FILE` and `fcv report --merge FILE…` (docs/sharding.md
// §Report shards). The report's all-quadruple compares (each planar object's run, each exact-geometry object and its
// unit-normal twin, each solid's run of seed 000's Table 1) are its only parts whose cost grows as n⁴; a shard runs those on shard K of their quadruples,
// with the kernel checker on, and writes their partial results. The merge reads every shard's, merges each compare
// and runs the rest of the report — the sampled tables, fuzzing, the solids, seed 004 — itself, so the merged
// report is the unsharded report byte for byte (--no-timing). The tier statistics are computed apart from the
// compares for that reason (report/tiers.cpp).
#include <nlohmann/json.hpp>

#include "harness/compare_partial.hpp"
#include "harness/shard_documents.hpp"
#include "model/contacts_io.hpp"
#include "report/report_result.hpp"
#include "support/fnv.hpp"

namespace fcv::report {

namespace {

// The keys of the report's all-quadruple compares, in the order compute_report runs them, with their contact sets.
std::vector<std::pair<std::string, const ContactSet*>> keyed_sets(const std::vector<ContactSet>& objects,
                                                                  const std::vector<ExactVariant>& exact2d,
                                                                  const std::vector<ContactSet>& table1) {
  std::vector<std::pair<std::string, const ContactSet*>> keys;
  for (std::size_t i = 0; i < objects.size(); ++i)
    keys.emplace_back("planar " + std::to_string(i) + " " + objects[i].object, &objects[i]);
  for (std::size_t i = 0; i < exact2d.size(); ++i) {
    keys.emplace_back("exact geometry " + std::to_string(i) + " " + exact2d[i].exact.object, &exact2d[i].exact);
    keys.emplace_back("unit twin " + std::to_string(i) + " " + exact2d[i].exact.object, &exact2d[i].unit);
  }
  for (std::size_t i = 0; i < table1.size(); ++i)
    keys.emplace_back("table1 " + std::to_string(i) + " " + table1[i].object, &table1[i]);
  return keys;
}

// What the shards' compares depend on: the methods, the checker's sample, the per-contact tallies (pictures), and
// every keyed contact set's numbers.
ShardDocumentKind partial_kind(const ReportResult& r, const std::vector<ContactSet>& objects,
                               const std::vector<ExactVariant>& exact2d, const std::vector<ContactSet>& table1) {
  Fnv1a f;
  for (const Method* m : r.methods.planar) f.mix(m->name() + ",");
  if (!table1.empty())
    for (const Method* m : r.methods.spatial_filters) f.mix(m->name() + ";");
  f.mix(" sample " + std::to_string(r.opt.oracle_sample) + (r.opt.pictures ? " pictures" : " no pictures"));
  for (const auto& [key, cs] : keyed_sets(objects, exact2d, table1)) f.mix("\n" + key + " " + contacts_digest(*cs));
  return {"fcv-report-partial", "fcv report", "compares", "key", f.hex(),
          "another report",
          "its objects, methods, --sample, --table1-n and --no-pictures"};
}

}  // namespace

CompareResult all_quadruples(ReportResult& r, const std::string& key, const ContactSet& cs,
                             const std::vector<std::string>& methods, CompareOptions co) {
  if (!r.opt.merge.empty()) {
    const auto it = r.shards.merged.find(key);
    if (it == r.shards.merged.end()) throw InputError(r.opt.merge.at(0), 0, "no partial result for " + key);
    return it->second;
  }
  if (!r.opt.sharded) return compare(cs, methods, co);
  co.shard = r.opt.shard;
  CompareResult res = compare(cs, methods, co);
  r.shards.written.emplace_back(key, partial_json(res, cs, co.max_examples));
  return res;
}

void read_merged(ReportResult& r, const std::vector<ContactSet>& objects, const std::vector<ExactVariant>& exact2d,
                 const std::vector<ContactSet>& objects3d) {
  const auto table1 = table1_sets(objects3d, r.opt.table1_n);
  const auto items = read_shard_documents(partial_kind(r, objects, exact2d, table1), r.opt.merge);
  for (const auto& [key, cs] : keyed_sets(objects, exact2d, table1)) {
    const auto it = items.find(key);
    if (it == items.end()) throw InputError(r.opt.merge.at(0), 0, "no partial result for " + key);
    r.shards.merged[key] = merge_items(it->second, key);
  }
}

std::string report_partial_json(const ReportResult& r, const std::vector<ContactSet>& objects,
                                const std::vector<ExactVariant>& exact2d, const std::vector<ContactSet>& objects3d) {
  nlohmann::json items = nlohmann::json::array();
  for (const auto& [key, text] : r.shards.written)
    items.push_back({{"key", key}, {"compare", nlohmann::json::parse(text)}});
  return shard_document(partial_kind(r, objects, exact2d, table1_sets(objects3d, r.opt.table1_n)), r.opt.shard, items);
}

}  // namespace fcv::report
