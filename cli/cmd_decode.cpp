// cli/cmd_decode.cpp — `fcv decode` (docs/cli.md §decode): bytes through the degeneracy-making decoders of `fcv fuzz`
// and the libFuzzer targets (fuzz/generators.hpp, fuzz/generators3d.hpp) into one grasp with its exact verdict, as
// one JSON line. What fcv.strategies (python/fcv/strategies.py) draws its hypothesis examples from: hypothesis
// shrinks the bytes, the decoders turn shorter and smaller bytes into simpler degenerate sets.
//   planar: the set's quadruple picked by the next word, decided by `exact`;
//   spatial: the same with `complete` capped at double precision (53: the barrier in double and the marginal
//   projection, as the spatial libFuzzer target; a grasp it cannot certify there is "undecided").
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "fuzz/generators.hpp"
#include "fuzz/generators3d.hpp"
#include "harness/json.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "oracle/complete.hpp"

namespace fcv::cli {

namespace {

struct DecodeArgs {
  unsigned dim = 2;
  std::string klass, hex;
  bool lines = false;
};

// The bytes of a hexadecimal string (even length, 0-9a-fA-F); false when it is not one.
bool hex_bytes(const std::string& s, std::string& out, std::string& why) {
  auto nib = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
  if (s.size() % 2) return why = "an odd number of hexadecimal digits", false;
  out.clear();
  for (std::size_t i = 0; i < s.size(); i += 2) {
    const int a = nib(s[i]), b = nib(s[i + 1]);
    if (a < 0 || b < 0) return why = "not a hexadecimal digit: '" + s.substr(a < 0 ? i : i + 1, 1) + "'", false;
    out.push_back(static_cast<char>(a * 16 + b));
  }
  return true;
}

const fuzz::GeneratorClass* class_named(unsigned dim, const std::string& name) {
  for (const auto& g : dim == 3 ? fuzz::spatial_generator_classes() : fuzz::generator_classes())
    if (name == g.name) return &g;
  return nullptr;
}

// One grasp as a JSON line; `error` set (and nothing else) for bad bytes or an unknown class.
std::string decode_line(unsigned dim, const std::string& klass, const std::string& hex) {
  Json j;
  j.begin_object();
  std::string bytes, why;
  const fuzz::GeneratorClass* g = klass.empty() || klass == "-" ? nullptr : class_named(dim, klass);
  if (!hex_bytes(hex, bytes, why) || (!g && !(klass.empty() || klass == "-"))) {
    j.field("error", why.empty() ? "no class '" + klass + "' in dim " + std::to_string(dim) +
                                       " (docs/corpus.md §Fuzz classes)" : why);
    j.end_object();
    return j.str();
  }
  fuzz::ByteWords words(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  std::string cls = g ? g->name : "";
  const ContactSet cs = g ? g->make(words) : dim == 3 ? fuzz::decode_any_spatial(words, &cls)
                                                      : fuzz::decode_any(words, &cls);
  const auto n = static_cast<std::uint32_t>(cs.size());
  const Quad q = lex_quad(n, words.below(static_cast<std::uint32_t>(quad_count(n))));
  std::string exact;
  if (dim == 3) {
    const Verdict v = orc::CompleteOracle(cs).decide({q[0], q[1], q[2], q[3]}, 53).verdict;
    exact = v == Verdict::FC ? "fc" : v == Verdict::NotFC ? "not-fc" : "undecided";
  } else {
    exact = decides_fc(judge_of(Domain::PlanarFrictionless), cs, q) ? "fc" : "not-fc";
  }
  j.field("dim", static_cast<std::uint64_t>(dim));
  j.field("class", cls);
  j.field("mu", hexfloat(cs.mu));
  j.key("quad");
  j.begin_array();
  for (auto x : q) j.value(static_cast<std::uint64_t>(x));
  j.end_array();
  j.key("contacts");
  j.begin_array();
  for (auto x : q) {
    const Contact& c = cs.contacts[x];
    j.begin_array();
    if (dim == 3)
      for (double v : {c.p[0], c.p[1], c.p[2], c.n[0], c.n[1], c.n[2]}) j.value(hexfloat(v));
    else
      for (double v : {c.p[0], c.p[1], c.n[0], c.n[1]}) j.value(hexfloat(v));
    j.end_array();
  }
  j.end_array();
  j.field("exact", exact);
  j.end_object();
  return j.str();
}

int run_decode(const DecodeArgs& a) {
  if (a.dim != 2 && a.dim != 3) throw UsageError("--dim is 2 (planar frictionless) or 3 (spatial frictional)");
  if (!a.lines) {
    const std::string out = decode_line(a.dim, a.klass, a.hex);
    if (out.rfind("{\"error\":", 0) == 0) {  // bad input: one line, exit 2
      std::fprintf(stderr, "fcv: decode: %s\n", out.substr(10, out.size() - 12).c_str());
      return 2;
    }
    std::printf("%s\n", out.c_str());
    return 0;
  }
  // --lines: "CLASS HEX" per line ("-" for any class), one JSON line back each, flushed (a long-lived helper)
  std::string line;
  while (std::getline(std::cin, line)) {
    const auto sp = line.find(' ');
    const std::string klass = sp == std::string::npos ? "-" : line.substr(0, sp);
    const std::string hex = sp == std::string::npos ? line : line.substr(sp + 1);
    std::printf("%s\n", decode_line(a.dim, klass, hex).c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

void add_decode(CLI::App& app, Commands& c) {
  static DecodeArgs args;
  DecodeArgs* a = &args;
  CLI::App* s = app.add_subcommand("decode", "bytes through the fuzz decoders into one grasp with its exact verdict "
                                             "(JSON)");
  s->add_option("HEX", a->hex, "the bytes, in hexadecimal (empty: all words zero)");
  s->add_option("--dim", a->dim, "2: planar frictionless classes; 3: spatial frictional classes")->capture_default_str();
  s->add_option("--class", a->klass, "decode with this class (default: the first word picks it)");
  s->add_flag("--lines", a->lines, "read 'CLASS HEX' lines on stdin ('-': any class), answer one JSON line each");
  c.runners["decode"] = [a] { return run_decode(*a); };
}

}  // namespace fcv::cli
