// harness/enumerate.cpp — see enumerate.hpp.
#include "harness/enumerate.hpp"

#include <algorithm>
#include <vector>

#include "harness/compare.hpp"
#include "harness/progress.hpp"

namespace fcv {

namespace {

// The (k, l) pairs of one anchor, each one key k·2³² + l, in increasing order: two counting-sort passes (by l, then
// stably by k: O(size + n)) for a large group, a comparison sort for a small one. FINDINTS' range searches report a
// group's pairs bucket by bucket, in no index order; a comparison sort took half of the enumeration's time.
void sort_pairs(std::vector<std::uint64_t>& kl, std::vector<std::uint64_t>& tmp, std::vector<std::uint32_t>& cnt,
                std::uint32_t n) {
  if (kl.size() * 8 < n || kl.size() < 64) {
    std::sort(kl.begin(), kl.end());
    return;
  }
  tmp.resize(kl.size());
  auto pass = [&](const std::vector<std::uint64_t>& from, std::vector<std::uint64_t>& to, int shift) {
    cnt.assign(n + 1, 0);
    for (const std::uint64_t x : from) ++cnt[static_cast<std::uint32_t>(x >> shift) + 1];
    for (std::uint32_t v = 0; v < n; ++v) cnt[v + 1] += cnt[v];
    for (const std::uint64_t x : from) to[cnt[static_cast<std::uint32_t>(x >> shift)]++] = x;
  };
  pass(kl, tmp, 0);
  pass(tmp, kl, 32);
}

using Write = std::function<void(const Quad&)>;

// Streamed: quadruples arrive grouped by anchor (i, j) in lexicographic order; each group's (k, l) pairs are sorted
// and written.
void enumerate_stream(const Method& m, const ContactSet& cs, bool progress, Shard shard, const Write& write) {
  (void)run_method_check(m, cs, false);
  struct Ctx {
    std::uint32_t i = 0, j = 0, n = 0;
    std::vector<std::uint64_t> kl, tmp;
    std::vector<std::uint32_t> cnt;
    const Write* w;
    void flush() {
      sort_pairs(kl, tmp, cnt, n);
      for (const std::uint64_t x : kl) (*w)(Quad{i, j, static_cast<std::uint32_t>(x >> 32), static_cast<std::uint32_t>(x)});
      kl.clear();
    }
  } ctx{0, 0, static_cast<std::uint32_t>(cs.size()), {}, {}, {}, &write};
  QuadSink sink{[](void* c, const Quad& q) {
                  auto* x = static_cast<Ctx*>(c);
                  if (!x->kl.empty() && (x->i != q[0] || x->j != q[1])) x->flush();
                  x->i = q[0], x->j = q[1];
                  x->kl.push_back(std::uint64_t{q[2]} << 32 | q[3]);
                },
                &ctx};
  ProgressPrinter pp(m.name(), progress);
  m.enumerate(cs, sink, pp.hook(), shard);
  ctx.flush();
}

// In batches of 4096 through `decide`, lexicographic order: the FC ones written, the failed or undecided counted.
std::uint64_t enumerate_batches(const Method& m, const ContactSet& cs, bool progress, Shard shard, const Write& write) {
  (void)run_method_check(m, cs, false);
  ProgressPrinter pp(m.name(), progress);
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  std::uint64_t total = 0;
  for_each_anchor(n, false, Progress{}, [&](std::uint32_t, std::uint32_t j) { total += binom(n - 1 - j, 2); }, shard);
  std::vector<Quad> batch;
  std::vector<Verdict> st;
  std::uint64_t undecided = 0, done = 0;
  auto flush = [&] {
    m.decide(cs, batch, st);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (st[i] == Verdict::FC) write(batch[i]);
      undecided += st[i] == Verdict::Failed || st[i] == Verdict::Undecided;
    }
    done += batch.size();
    pp.hook()(done, total);
    batch.clear();
  };
  auto anchor = [&](std::uint32_t i, std::uint32_t j) {
    for (std::uint32_t k = j + 1; k < n; ++k)
      for (std::uint32_t l = k + 1; l < n; ++l) {
        batch.push_back(Quad{i, j, k, l});
        if (batch.size() == 4096) flush();
      }
  };
  for_each_anchor(n, false, Progress{}, anchor, shard);
  if (!batch.empty()) flush();
  return undecided;
}

}  // namespace

EnumerateCounts enumerate_fc(const Method& m, const ContactSet& cs, Shard shard, bool progress, const Write& write) {
  EnumerateCounts c;
  if (m.enumerate) {
    enumerate_stream(m, cs, progress, shard, write);
  } else if (!m.decide_all || !shard.all()) {
    c.undecided = enumerate_batches(m, cs, progress, shard, write);
  } else {
    const BitVec v = run_method(m, cs, progress);
    const auto n = static_cast<std::uint32_t>(cs.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          for (std::uint32_t l = k + 1; l < n; ++l)
            if (v.get(quad_rank(Quad{i, j, k, l}))) write(Quad{i, j, k, l});
  }
  return c;
}

std::string undecided_message(const Method& m, std::uint64_t undecided) {
  return m.name() + ": " + std::to_string(undecided) + " quadruples undecided (" +
         (m.can_fail && m.failure == Failure::HullFailed ? "hull failed" : "no certified answer") + "), not listed";
}

}  // namespace fcv
