// cli/cmd_enumerate.cpp — `fcv enumerate FILE --method NAME --out OUT [--format text|bin]` (the FC quadruples as a
// quadruple list, docs/formats.md §Quadruple lists) and `fcv classify FILE --method NAME --quads QFILE` (one verdict
// per listed quadruple; either form of list).
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "cli/commands.hpp"
#include "harness/compare.hpp"
#include "harness/enumerate.hpp"
#include "model/contacts_io.hpp"
#include "model/quad_list_io.hpp"

namespace fcv::cli {

namespace {

struct EnumerateArgs {
  std::string file, method, out, quads, format = "text", shard;
  ExternalArgs external;
};

int run_enumerate(const EnumerateArgs& a, const Common& common) {
  const ContactSet cs = read_contacts_file(a.file);
  const Method& m = method_or_spec(a.method, a.external);
  if (a.format != "text" && a.format != "bin") throw UsageError("--format is text or bin, not '" + a.format + "'");
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  QuadListWriter out(a.out, n, a.format == "bin" ? QuadListFormat::Binary : QuadListFormat::Text);
  const Shard shard = parse_shard(a.shard);
  const EnumerateCounts c = enumerate_fc(m, cs, shard, !common.quiet, [&out](const Quad& q) { out.put(q); });
  if (c.undecided) std::fprintf(stderr, "fcv: %s\n", undecided_message(m, c.undecided).c_str());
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
