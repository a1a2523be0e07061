// exact/wrench_cache.hpp — the last two objects built from a list of wrenches (exact/planar_fc_memo's lexicographic
// sign tables, exact/pencils' pencils), kept for the next calls with the same wrenches: the chunks and shards of
// one compare alternate between the exact wrenches (the judge, naive's exact evaluation) and one method's rounded
// ones (its float-wrench reference). Safe across threads.
#pragma once
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

#include "model/wrench.hpp"

namespace fcv::ex {

template <class T>
std::shared_ptr<const T> cached_for(const std::vector<PlanarWrenchExpr>& w) {
  struct Entry {
    std::vector<PlanarWrenchExpr> key;
    std::shared_ptr<const T> value;
  };
  static std::mutex mu;
  static Entry entries[2];
  static unsigned newest = 0;
  auto same = [&](const Entry& e) {
    return e.value && e.key.size() == w.size() &&
           (w.empty() || std::memcmp(e.key.data(), w.data(), w.size() * sizeof(PlanarWrenchExpr)) == 0);
  };
  std::lock_guard<std::mutex> lock(mu);
  for (const Entry& e : entries)
    if (same(e)) return e.value;
  Entry& old = entries[newest ^ 1u];
  old.value.reset();  // the old object's memory first
  old.value = std::make_shared<const T>(w);
  old.key = w;
  newest ^= 1u;
  return old.value;
}

}  // namespace fcv::ex
