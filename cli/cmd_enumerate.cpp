// cli/cmd_enumerate.cpp — `fcv enumerate FILE --method NAME --out OUT [--format text|bin]` (the FC quadruples as a
// quadruple list, docs/formats.md §Quadruple lists) and `fcv classify FILE --method NAME --quads QFILE` (one verdict
// per listed quadruple; either form of list).
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "cli/commands.hpp"
#include "harness/compare.hpp"
#include "harness/progress.hpp"
#include "model/contacts_io.hpp"
#include "model/quad_list_io.hpp"

namespace fcv::cli {

namespace {

struct EnumerateArgs {
  std::string file, method, out, quads, format = "text", shard;
  ExternalArgs external;
};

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

// Streamed: quadruples arrive grouped by anchor (i, j) in lexicographic order; each group's (k, l) pairs are sorted
// and written.
template <class Write>
void enumerate_stream(const Method& m, const ContactSet& cs, bool progress, Shard shard, Write& write) {
  (void)run_method_check(m, cs, false);
  struct Ctx {
    std::uint32_t i = 0, j = 0, n = 0;
    std::vector<std::uint64_t> kl, tmp;
    std::vector<std::uint32_t> cnt;
    Write* w;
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

// Methods without a whole-set run (and every method on a shard) answer in batches: lexicographic order, FC ones
// written; the failed or undecided ones are counted on stderr, never listed as FC or silently dropped.
template <class Write>
void enumerate_batches(const Method& m, const ContactSet& cs, bool progress, Shard shard, Write& write) {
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
  if (undecided)
    std::fprintf(stderr, "fcv: %s: %llu quadruples undecided (%s), not listed\n", m.name().c_str(),
                 static_cast<unsigned long long>(undecided),
                 m.can_fail && m.failure == Failure::HullFailed ? "hull failed" : "no certified answer");
}

int run_enumerate(const EnumerateArgs& a, const Common& common) {
  const ContactSet cs = read_contacts_file(a.file);
  const Method& m = method_or_spec(a.method, a.external);
  if (a.format != "text" && a.format != "bin") throw UsageError("--format is text or bin, not '" + a.format + "'");
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  QuadListWriter out(a.out, n, a.format == "bin" ? QuadListFormat::Binary : QuadListFormat::Text);
  auto write = [&out](const Quad& q) { out.put(q); };
  const Shard shard = parse_shard(a.shard);
  if (m.enumerate) {
    enumerate_stream(m, cs, !common.quiet, shard, write);
  } else if (!m.decide_all || !shard.all()) {
    enumerate_batches(m, cs, !common.quiet, shard, write);
  } else {
    const BitVec v = run_method(m, cs, !common.quiet);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          for (std::uint32_t l = k + 1; l < n; ++l)
            if (v.get(quad_rank(Quad{i, j, k, l}))) write(Quad{i, j, k, l});
  }
  out.close();
  std::fprintf(stderr, "fcv: %s: %llu FC quadruples of %llu%s written to %s\n", m.name().c_str(),
               static_cast<unsigned long long>(out.count()), static_cast<unsigned long long>(quad_count(n)),
               shard.all() ? "" : (" (shard " + a.shard + ")").c_str(), a.out.c_str());
  return 0;
}

int run_classify(const EnumerateArgs& a) {
  const ContactSet cs = read_contacts_file(a.file);
  const Method& m = method_or_spec(a.method, a.external);
  if (!m.is_available()) throw UsageError("method '" + m.name() + "' is not available: " + m.why_unavailable);
  if (!domain_accepts(m.info.domain, cs))
    throw UsageError("method '" + m.name() + "' takes " +
                     (m.spatial() ? "spatial contacts (dim 3)" : "planar frictionless contacts"));
  const auto qs = read_quad_list(a.quads, static_cast<std::uint32_t>(cs.size()));
  std::vector<Verdict> v;
  m.decide(cs, qs, v);
  std::string out;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%u %u %u %u %d\n", qs[i][0], qs[i][1], qs[i][2], qs[i][3], v[i] == Verdict::FC ? 1 : 0);
    out += b;
  }
  if (!a.out.empty()) write_text(a.out, out);
  else std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace

void add_enumerate(CLI::App& app, Commands& c) {
  static EnumerateArgs args;
  EnumerateArgs* a = &args;
  CLI::App* s = app.add_subcommand("enumerate", "the FC quadruples of FILE as a quadruple list");
  s->add_option("FILE", a->file, "a contacts file")->required();
  s->add_option("--method", a->method, "the method that decides: a name, or plugin:NAME=PATH / cmd:NAME=COMMAND")->required();
  add_declare(s, a->external);
  s->add_option("--out", a->out, "the quadruple list to write")->required();
  s->add_option("--format", a->format, "text (i j k l per line) or bin (docs/formats.md §Quadruple lists)")
      ->capture_default_str();
  s->add_option("--shard", a->shard, "K/N: only shard K of N (anchor ranges; the N outputs in order K = 0…N−1 "
                                     "concatenate to the whole list)");
  Common& common = c.common_for("enumerate");
  add_common(s, common, false);
  c.runners["enumerate"] = [a, &common] { return run_enumerate(*a, common); };
}

void add_classify(CLI::App& app, Commands& c) {
  static EnumerateArgs args;
  EnumerateArgs* a = &args;
  CLI::App* s = app.add_subcommand("classify", "one verdict (1 FC, 0 not) per quadruple of QFILE");
  s->add_option("FILE", a->file, "a contacts file")->required();
  s->add_option("--method", a->method, "the method that decides: a name, or plugin:NAME=PATH / cmd:NAME=COMMAND")->required();
  add_declare(s, a->external);
  s->add_option("--quads", a->quads, "a quadruple list (text, i j k l per line, or binary)")->required();
  s->add_option("--out", a->out, "write here instead of stdout");
  Common& common = c.common_for("classify");
  add_common(s, common, false);
  c.runners["classify"] = [a] { return run_classify(*a); };
}

}  // namespace fcv::cli
