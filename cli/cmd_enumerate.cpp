// cli/cmd_enumerate.cpp — `fcv enumerate FILE --method NAME --out OUT` (the FC quadruples as a quadruple list,
// docs/formats.md §Quadruple lists) and `fcv classify FILE --method NAME --quads QFILE` (one verdict per listed
// quadruple).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/commands.hpp"
#include "harness/compare.hpp"
#include "harness/progress.hpp"
#include "model/contacts_io.hpp"

namespace fcv::cli {

namespace {

struct EnumerateArgs {
  std::string file, method, out, quads;
  ExternalArgs external;
};

// Streamed: quadruples arrive grouped by anchor (i, j) in lexicographic order; each group is sorted and written.
template <class Write>
void enumerate_stream(const Method& m, const ContactSet& cs, bool progress, Write& write) {
  (void)run_method_check(m, cs);
  struct Ctx {
    std::vector<Quad> group;
    Write* w;
    void flush() {
      std::sort(group.begin(), group.end());
      for (const auto& q : group) (*w)(q);
      group.clear();
    }
  } ctx{{}, &write};
  QuadSink sink{[](void* c, const Quad& q) {
                  auto* x = static_cast<Ctx*>(c);
                  if (!x->group.empty() && (x->group.back()[0] != q[0] || x->group.back()[1] != q[1])) x->flush();
                  x->group.push_back(q);
                },
                &ctx};
  ProgressPrinter pp(m.name(), progress);
  m.enumerate(cs, sink, pp.hook());
  ctx.flush();
}

// Methods without a whole-set run answer in batches: lexicographic order, FC ones written; the failed or undecided
// ones are counted on stderr, never listed as FC or silently dropped.
template <class Write>
void enumerate_batches(const Method& m, const ContactSet& cs, bool progress, Write& write) {
  (void)run_method_check(m, cs);
  ProgressPrinter pp(m.name(), progress);
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  const std::uint64_t total = quad_count(n);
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
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k)
        for (std::uint32_t l = k + 1; l < n; ++l) {
          batch.push_back(Quad{i, j, k, l});
          if (batch.size() == 4096) flush();
        }
  if (!batch.empty()) flush();
  if (undecided)
    std::fprintf(stderr, "fcv: %s: %llu quadruples undecided (%s), not listed\n", m.name().c_str(),
                 static_cast<unsigned long long>(undecided),
                 m.can_fail && m.failure == Failure::HullFailed ? "hull failed" : "no certified answer");
}

int run_enumerate(const EnumerateArgs& a, const Common& common) {
  const ContactSet cs = read_contacts_file(a.file);
  const Method& m = method_or_spec(a.method, a.external);
  std::ofstream f(a.out, std::ios::binary);
  if (!f) throw InputError(a.out, 0, "cannot write file");
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  std::uint64_t count = 0;
  char line[64];
  auto write = [&](const Quad& q) {
    const int len = std::snprintf(line, sizeof line, "%u %u %u %u\n", q[0], q[1], q[2], q[3]);
    f.write(line, len);
    ++count;
  };
  if (m.enumerate) {
    enumerate_stream(m, cs, !common.quiet, write);
  } else if (!m.decide_all) {
    enumerate_batches(m, cs, !common.quiet, write);
  } else {
    const BitVec v = run_method(m, cs, !common.quiet);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          for (std::uint32_t l = k + 1; l < n; ++l)
            if (v.get(quad_rank(Quad{i, j, k, l}))) write(Quad{i, j, k, l});
  }
  if (!f) throw InputError(a.out, 0, "cannot write file");
  std::fprintf(stderr, "fcv: %s: %llu FC quadruples of %llu written to %s\n", m.name().c_str(),
               static_cast<unsigned long long>(count), static_cast<unsigned long long>(quad_count(n)), a.out.c_str());
  return 0;
}

std::vector<Quad> read_quads(const std::string& path, std::uint32_t n) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot open file");
  std::vector<Quad> qs;
  std::string line;
  long ln = 0;
  while (std::getline(f, line)) {
    ++ln;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::vector<long long> v;
    std::string tok;
    while (ss >> tok) {
      if (tok.empty() || tok.size() > 9 || tok.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(path, ln, "bad index '" + tok.substr(0, 20) + "'");
      v.push_back(std::stoll(tok));
    }
    if (v.empty()) continue;
    if (v.size() != 4) throw InputError(path, ln, "a quadruple line has 4 indices, this one " + std::to_string(v.size()));
    for (auto x : v)
      if (x >= n) throw InputError(path, ln, "index " + std::to_string(x) + " out of range (n = " + std::to_string(n) + ")");
    if (!(v[0] < v[1] && v[1] < v[2] && v[2] < v[3])) throw InputError(path, ln, "indices must satisfy i < j < k < l");
    qs.push_back(Quad{static_cast<std::uint32_t>(v[0]), static_cast<std::uint32_t>(v[1]),
                      static_cast<std::uint32_t>(v[2]), static_cast<std::uint32_t>(v[3])});
  }
  return qs;
}

int run_classify(const EnumerateArgs& a) {
  const ContactSet cs = read_contacts_file(a.file);
  const Method& m = method_or_spec(a.method, a.external);
  if (!m.is_available()) throw UsageError("method '" + m.name() + "' is not available: " + m.why_unavailable);
  if (!domain_accepts(m.info.domain, cs))
    throw UsageError("method '" + m.name() + "' takes " +
                     (m.spatial() ? "spatial contacts (dim 3)" : "planar frictionless contacts"));
  const auto qs = read_quads(a.quads, static_cast<std::uint32_t>(cs.size()));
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
  s->add_option("--quads", a->quads, "a quadruple list (i j k l per line)")->required();
  s->add_option("--out", a->out, "write here instead of stdout");
  Common& common = c.common_for("classify");
  add_common(s, common, false);
  c.runners["classify"] = [a] { return run_classify(*a); };
}

}  // namespace fcv::cli
