// cli/fcv.cpp — the `fcv` executable (DESIGN.md §5).
//   fcv compare FILE --methods a,b,c [--oracle NAME] [--json OUT] [--sample K [--seed S]] [--certificates OUT] [--check-oracles] [--geometry EXACT] [--quiet]
//   fcv enumerate FILE --method NAME --out OUT [--quiet]
//   fcv classify FILE --method NAME --quads QFILE [--out OUT]
//   fcv report [--corpus DIR] [--out DIR] [--no-timing] [--sample K] [--peer-sample K] [--fuzz-count K] [--fuzz-count-3d K] [--full] [--table1-n N] [--spatial-sample K] [--exact-corpus DIR] [--quiet]
//   fcv fuzz [--dim 2|3] [--seconds S | --count K] [--seed N] [--methods a,b] [--whole-sets K [--whole-max-contacts N] [--whole-oracle-quads Q]] [--json OUT] [--reproducers DIR] [--quiet]
//   fcv shrink FILE --method NAME [--out DIR]
//   fcv methods
// Bad input: one line `fcv: FILE:LINE: what is wrong`, exit status 2. Usage errors: `fcv: ...`, exit status 2.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/campaign.hpp"
#include "fuzz/generators.hpp"
#include "fuzz/shrink.hpp"
#include "harness/compare.hpp"
#include "harness/compare3d.hpp"
#include "harness/progress.hpp"
#include "harness/python_peer.hpp"
#include "harness/registry.hpp"
#include "harness/report.hpp"
#include "model/contacts_io.hpp"

namespace {

using namespace fcv;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage:\n"
    "  fcv compare FILE --methods a,b,c [--oracle NAME] [--json OUT] [--sample K [--seed S]] [--certificates OUT] [--check-oracles] [--geometry EXACT] [--quiet]\n"
    "  fcv enumerate FILE --method NAME --out OUT [--quiet]\n"
    "  fcv classify FILE --method NAME --quads QFILE [--out OUT]\n"
    "  fcv report [--corpus DIR] [--out DIR] [--no-timing] [--sample K] [--peer-sample K] [--fuzz-count K] [--fuzz-count-3d K] [--full] [--table1-n N] [--spatial-sample K] [--exact-corpus DIR] [--quiet]\n"
    "  fcv fuzz [--dim 2|3] [--seconds S | --count K] [--seed N] [--methods a,b] [--whole-sets K [--whole-max-contacts N] [--whole-oracle-quads Q]] [--json OUT] [--reproducers DIR] [--quiet]\n"
    "  fcv shrink FILE --method NAME [--out DIR]\n"
    "  fcv methods\n";

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> opts;
  std::vector<std::string> flags;
  bool flag(const std::string& f) const { return std::find(flags.begin(), flags.end(), f) != flags.end(); }
  std::string opt(const std::string& k, const std::string& def = "") const {
    auto it = opts.find(k);
    return it == opts.end() ? def : it->second;
  }
  // A whole-number option, if given (at most 12 digits); usage error otherwise.
  template <class T>
  void whole(const std::string& k, T& out) const {
    auto it = opts.find(k);
    if (it == opts.end()) return;
    const std::string& v = it->second;
    if (v.empty() || v.size() > 12 || v.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError(k + " takes a whole number");
    out = static_cast<T>(std::stoull(v));
  }
  std::string need(const std::string& k) const {
    auto it = opts.find(k);
    if (it == opts.end()) throw UsageError("missing option " + k);
    return it->second;
  }
};

Args parse_args(int argc, char** argv, int start, const std::vector<std::string>& with_value,
                const std::vector<std::string>& bare) {
  Args a;
  for (int i = start; i < argc; ++i) {
    std::string s = argv[i];
    if (s.rfind("--", 0) == 0) {
      if (std::find(with_value.begin(), with_value.end(), s) != with_value.end()) {
        if (i + 1 >= argc) throw UsageError("option " + s + " needs a value");
        a.opts[s] = argv[++i];
      } else if (std::find(bare.begin(), bare.end(), s) != bare.end()) {
        a.flags.push_back(s);
      } else {
        throw UsageError("unknown option " + s);
      }
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw InputError(path, 0, "cannot write file");
}

const Method& method_or_usage(const std::string& name) {
  const Method* m = find_method(name);
  if (!m) throw UsageError("unknown method '" + name + "' (fcv methods lists them)");
  return *m;
}

ContactSet one_file(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("expected one contacts FILE");
  return read_contacts_file(a.positional[0]);
}

int cmd_compare(int argc, char** argv) {
  Args a = parse_args(argc, argv, 2, {"--methods", "--oracle", "--json", "--sample", "--seed", "--certificates", "--geometry"},
                      {"--quiet", "--check-oracles"});
  const bool check = a.flag("--check-oracles");
  ContactSet cs = one_file(a);
  const auto methods = split_commas(a.need("--methods"));
  if (methods.empty()) throw UsageError("--methods needs at least one method");
  ContactSet geometry;
  if (a.opts.count("--geometry")) geometry = read_contacts_file(a.opt("--geometry"));
  const ContactSet* geo = a.opts.count("--geometry") ? &geometry : nullptr;
  if (cs.dim == 3) {
    SpatialOptions so;
    a.whole("--sample", so.sample);
    a.whole("--seed", so.seed);
    so.oracle = a.opt("--oracle", "complete");
    so.progress = !a.flag("--quiet");
    so.certificates = a.opt("--certificates");
    so.check_oracles = check;
    so.geometry = geo;
    SpatialCompareResult r = compare_spatial(cs, methods, so);
    std::fputs(compare_spatial_table(r).c_str(), stdout);
    if (a.opts.count("--json")) {
      Json j;
      compare_spatial_json(j, r);
      write_text(a.opt("--json"), j.str() + "\n");
    }
    int status = 0;
    if (check && !so.certificates.empty()) {
      // the independent checker (Python, exact rationals, no shared code) on every certificate just written
      std::fflush(stdout);
      const int rc = run_peer_script("check_certificates.py",
                                     {so.certificates, "--contacts", cs.file, "--quiet", "--max-undecided",
                                      std::to_string(r.oracle_undecided)});
      if (rc != 0) {
        std::fprintf(stderr, "fcv: BUG: scripts/check_certificates.py rejects the certificates in %s (exit %d)\n",
                     so.certificates.c_str(), rc);
        status = 1;
      }
    }
    for (const auto& b : r.check_bugs) std::fprintf(stderr, "fcv: BUG: %s", b.c_str());
    if (r.check_violations) status = 1;
    return status;
  }
  if (a.opts.count("--certificates"))
    throw UsageError("--certificates is for dim-3 contacts (the certificates of the oracle 'complete')");
  CompareOptions co;
  a.whole("--sample", co.sample);
  a.whole("--seed", co.seed);
  co.oracle = a.opt("--oracle", "exact");
  co.progress = !a.flag("--quiet");
  co.check_oracles = check;
  co.geometry = geo;
  CompareResult r = compare(cs, methods, co);
  std::fputs(compare_table(r).c_str(), stdout);
  if (a.opts.count("--json")) {
    Json j;
    compare_json(j, r);
    write_text(a.opt("--json"), j.str() + "\n");
  }
  if (r.checked && !r.check.ok()) {
    for (const auto& b : r.check.bugs) std::fprintf(stderr, "fcv: BUG: %s", b.c_str());
    std::fprintf(stderr, "fcv: BUG: exact paths disagree on %llu of %llu queries\n",
                 static_cast<unsigned long long>(r.check.disagreements),
                 static_cast<unsigned long long>(r.check.queries));
    return 1;
  }
  return 0;
}

int cmd_enumerate(int argc, char** argv) {
  Args a = parse_args(argc, argv, 2, {"--method", "--out"}, {"--quiet"});
  ContactSet cs = one_file(a);
  const Method& m = method_or_usage(a.need("--method"));
  const std::string out = a.need("--out");
  std::ofstream f(out, std::ios::binary);
  if (!f) throw InputError(out, 0, "cannot write file");
  const std::uint32_t n = static_cast<std::uint32_t>(cs.size());
  std::uint64_t count = 0;
  char line[64];
  auto write = [&](const Quad& q) {
    const int len = std::snprintf(line, sizeof line, "%u %u %u %u\n", q[0], q[1], q[2], q[3]);
    f.write(line, len);
    ++count;
  };
  if (m.enumerate) {
    // Streamed: quadruples arrive grouped by anchor (i, j) in lexicographic order; each group is sorted and written.
    (void)run_method_check(m, cs);
    struct Ctx {
      std::vector<Quad> group;
      decltype(write)* w;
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
    ProgressPrinter pp(m.name, !a.flag("--quiet"));
    m.enumerate(cs, sink, pp.hook());
    ctx.flush();
  } else if (!m.run_all && m.status_batch) {
    // Spatial methods answer per quadruple in batches (status 1 FC, 0 not FC, 2 undecided / failed): lexicographic
    // order, FC ones written; the undecided ones are counted on stderr, never listed as FC or silently dropped.
    (void)run_method_check(m, cs);
    ProgressPrinter pp(m.name, !a.flag("--quiet"));
    const std::uint64_t total = quad_count(n);
    std::vector<Quad> batch;
    std::vector<std::uint8_t> st;
    std::uint64_t undecided = 0, done = 0;
    auto flush = [&] {
      m.status_batch(cs, batch, st);
      for (std::size_t i = 0; i < batch.size(); ++i) {
        if (st[i] == 1) write(batch[i]);
        undecided += st[i] == 2;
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
      std::fprintf(stderr, "fcv: %s: %llu quadruples undecided (%s), not listed\n", m.name.c_str(),
                   static_cast<unsigned long long>(undecided), m.hull_flag ? "hull failed" : "no certified answer");
  } else {
    BitVec v = run_method(m, cs, !a.flag("--quiet"));
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          for (std::uint32_t l = k + 1; l < n; ++l)
            if (v.get(quad_rank(Quad{i, j, k, l}))) write(Quad{i, j, k, l});
  }
  if (!f) throw InputError(out, 0, "cannot write file");
  std::fprintf(stderr, "fcv: %s: %llu FC quadruples of %llu written to %s\n", m.name.c_str(),
               static_cast<unsigned long long>(count), static_cast<unsigned long long>(quad_count(n)), out.c_str());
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

int cmd_classify(int argc, char** argv) {
  Args a = parse_args(argc, argv, 2, {"--method", "--quads", "--out"}, {});
  ContactSet cs = one_file(a);
  const Method& m = method_or_usage(a.need("--method"));
  if (!m.is_available()) throw UsageError("method '" + m.name + "' is not available: " + m.why_unavailable);
  if (cs.dim != 2 || cs.mu != 0.0) throw UsageError("method '" + m.name + "' takes planar frictionless contacts");
  const auto qs = read_quads(a.need("--quads"), static_cast<std::uint32_t>(cs.size()));
  std::string out;
  for (const auto& q : qs) {
    char b[64];
    std::snprintf(b, sizeof b, "%u %u %u %u %d\n", q[0], q[1], q[2], q[3], m.decide(cs, q) ? 1 : 0);
    out += b;
  }
  if (a.opts.count("--out")) write_text(a.opt("--out"), out);
  else std::fputs(out.c_str(), stdout);
  return 0;
}

int cmd_report(int argc, char** argv) {
  Args a = parse_args(argc, argv, 2,
                      {"--corpus", "--out", "--sample", "--peer-sample", "--fuzz-count", "--fuzz-count-3d", "--table1-n",
                       "--spatial-sample", "--exact-corpus"},
                      {"--no-timing", "--quiet", "--full"});
  if (!a.positional.empty()) throw UsageError("report takes no positional arguments");
  ReportOptions ro;
  ro.out_dir = a.opt("--out", ".");
  ro.timing = !a.flag("--no-timing");
  ro.progress = !a.flag("--quiet");
  a.whole("--sample", ro.oracle_sample);
  a.whole("--peer-sample", ro.peer_sample);
  a.whole("--fuzz-count", ro.fuzz_count);
  a.whole("--fuzz-count-3d", ro.fuzz_count_3d);
  if (a.flag("--full")) ro.table1_n = 100;
  a.whole("--table1-n", ro.table1_n);
  a.whole("--spatial-sample", ro.spatial_sample);
  if (ro.table1_n < 4) throw UsageError("--table1-n needs at least 4 contacts");
  std::vector<ContactSet> objects, objects3d;
  std::vector<ExactVariant> exact2d, exact3d;
  if (a.opts.count("--exact-corpus")) {
    const std::string dir = a.opt("--exact-corpus");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir, 0, "cannot read directory");
    for (auto& v : exact_objects_in(dir)) {
      const bool planar = v.exact.dim == 2 && v.exact.mu == 0.0;
      if (v.unit.dim != v.exact.dim || v.unit.mu != v.exact.mu || v.unit.size() != v.exact.size() ||
          (v.exact.dim == 2 && !planar))
        throw InputError(v.unit.file, 0, "must be the twin of " + v.exact.file +
                                             " (same dim, mu and count; planar ones frictionless)");
      (planar ? exact2d : exact3d).push_back(std::move(v));
    }
  } else if (!a.opts.count("--corpus")) {
    exact2d = embedded_exact_objects();
    exact3d = embedded_exact_objects_3d();
  }
  if (a.opts.count("--corpus")) {
    const std::string dir = a.opt("--corpus");
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.path().extension() == ".contacts") files.push_back(e.path().string());
    if (ec) throw InputError(dir, 0, "cannot read directory");
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      ContactSet cs = read_contacts_file(f);
      if (cs.dim == 3) {
        objects3d.push_back(std::move(cs));
        continue;
      }
      if (cs.mu != 0.0) {
        std::fprintf(stderr, "fcv: %s: planar with friction (mu %g): not in this report\n", f.c_str(), cs.mu);
        continue;
      }
      objects.push_back(std::move(cs));
    }
    if (objects.empty() && objects3d.empty()) throw InputError(dir, 0, "no .contacts files for the report");
    ro.corpus_label = dir;
  } else {
    objects = embedded_objects();
    objects3d = embedded_objects_3d();
  }
  std::filesystem::create_directories(ro.out_dir);
  run_report(objects, objects3d, ro, exact2d, exact3d);
  std::fprintf(stderr, "fcv: wrote %s/report.md and %s/report.json\n", ro.out_dir.c_str(), ro.out_dir.c_str());
  return 0;
}

int cmd_fuzz(int argc, char** argv) {
  Args a = parse_args(argc, argv, 2,
                      {"--seconds", "--count", "--seed", "--json", "--methods", "--reproducers", "--dim", "--whole-sets",
                       "--whole-max-contacts", "--whole-oracle-quads"},
                      {"--quiet"});
  if (!a.positional.empty()) throw UsageError("fuzz takes no positional arguments");
  fuzz::FuzzOptions fo;
  std::uint64_t dim = 2;
  a.whole("--dim", dim);
  if (dim != 2 && dim != 3) throw UsageError("--dim is 2 (planar frictionless) or 3 (spatial frictional)");
  fo.dim = static_cast<int>(dim);
  std::uint64_t secs = 0;
  a.whole("--seconds", secs);
  a.whole("--count", fo.count);
  a.whole("--seed", fo.seed);
  // whole contact sets per whole-set class (dim 2): default one per 16 small sets of a class, at least 2
  fo.whole_count = dim == 2 ? std::max<std::uint64_t>(2, (fo.count ? fo.count : 200) / 16) : 0;
  a.whole("--whole-sets", fo.whole_count);
  if (dim == 3 && fo.whole_count) throw UsageError("--whole-sets is for --dim 2");
  std::uint64_t whole_max = 40;
  a.whole("--whole-max-contacts", whole_max);
  if (whole_max < 5 || whole_max > 40) throw UsageError("--whole-max-contacts is 5 to 40");
  fuzz::set_whole_set_max_contacts(static_cast<int>(whole_max));
  a.whole("--whole-oracle-quads", fo.whole_oracle_quads);
  fo.seconds = static_cast<double>(secs);
  fo.progress = !a.flag("--quiet");
  if (a.opts.count("--methods")) fo.methods = split_commas(a.opt("--methods"));
  for (const auto& m : fo.methods) {
    const Method& mm = method_or_usage(m);
    if (mm.tier != Tier::Float) throw UsageError("fuzz compares float methods with the oracle; '" + m + "' is not one");
    if (mm.spatial() != (dim == 3))
      throw UsageError("method '" + m + "' takes " + (mm.spatial() ? "spatial" : "planar") + " contacts; use --dim " +
                       (mm.spatial() ? "3" : "2"));
  }
  fuzz::FuzzResult r;
  try {
    r = fuzz::run_fuzz(fo);
  } catch (const fuzz::FuzzBug& e) {
    std::fprintf(stderr, "fcv: BUG: %s\n", e.what());
    return 1;
  }
  std::fputs(fuzz::fuzz_table(r).c_str(), stdout);
  if (a.opts.count("--json")) {
    Json j;
    fuzz::fuzz_json(j, r);
    write_text(a.opt("--json"), j.str() + "\n");
  }
  if (a.opts.count("--reproducers")) {  // the first reproducer of each method and class, as contacts files
    const std::string dir = a.opt("--reproducers");
    std::filesystem::create_directories(dir);
    for (const auto& c : r.classes)
      for (const auto& m : c.methods) {
        if (m.reproducers.empty()) continue;
        ContactSet s;
        s.object = c.name;
        s.dim = m.reproducers[0].dim;
        s.mu = m.reproducers[0].mu;
        s.contacts = m.reproducers[0].contacts;
        write_contacts_file(dir + "/" + m.name + "--" + c.name + ".contacts", s,
                            "fcv fuzz reproducer: " + m.name + " disagrees with " + (s.dim == 3 ? "complete" : "exact") +
                                " on 0 1 2 3 (class " + c.name + ")");
      }
  }
  return 0;
}

int cmd_shrink(int argc, char** argv) {
  Args a = parse_args(argc, argv, 2, {"--method", "--out"}, {});
  ContactSet cs = one_file(a);
  const Method& m = method_or_usage(a.need("--method"));
  if (m.tier != Tier::Float) throw UsageError("shrink reduces a float method's disagreement; '" + m.name + "' is not one");
  run_method_check(m, cs);
  const fuzz::ShrinkResult r = fuzz::shrink(cs, m);
  const std::string path = fuzz::write_regression(r, m, a.opt("--out", "corpus/regressions"));
  std::printf("%s: %s says %s, %s says %s (%d simplifications)\n", path.c_str(), m.name.c_str(),
              r.said ? "fc" : "not-fc", cs.dim == 3 ? "complete" : "exact", r.exact ? "fc" : "not-fc",
              r.accepted_steps);
  return 0;
}

int cmd_methods() {
  for (const auto& m : registry())
    std::printf("%-16s %-6s %-10s %-22s %s%s\n", m.name.c_str(), tier_name(m.tier), contract_name(m.contract),
                m.input.c_str(), m.source.c_str(), m.is_available() ? "" : "  [unavailable on this machine]");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw UsageError("no command");
    const std::string cmd = argv[1];
    if (cmd == "compare") return cmd_compare(argc, argv);
    if (cmd == "enumerate") return cmd_enumerate(argc, argv);
    if (cmd == "classify") return cmd_classify(argc, argv);
    if (cmd == "report") return cmd_report(argc, argv);
    if (cmd == "methods") return cmd_methods();
    if (cmd == "help" || cmd == "--help" || cmd == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (cmd == "fuzz") return cmd_fuzz(argc, argv);
    if (cmd == "shrink") return cmd_shrink(argc, argv);
    throw UsageError("unknown command '" + cmd + "'");
  } catch (const InputError& e) {
    std::fprintf(stderr, "fcv: %s:%ld: %s\n", e.file().c_str(), e.line(), e.message().c_str());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "fcv: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fcv: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fcv: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcv: %s\n", e.what());
    return 1;
  }
}
