// python/module.cpp — the compiled module fcv._core (nanobind; docs/python.md §Module): fcv's own code in the Python
// process. Contact sets to and from numpy arrays and files; every method of the registry on numpy batches of
// quadruples (one call into C++ per batch, the GIL released); enumerate; compare with its JSON document and the
// per-grasp verdicts; complete's certificates; the degeneracy generators of `fcv fuzz`; and a Python callable
// registered as a method, which the harness then runs like any other (called on numpy batches, in this process).
// The Python layer (python/fcv/_api.py) turns these into dataclasses; nothing here decides anything itself.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/generators.hpp"
#include "fuzz/generators3d.hpp"
#include "harness/compare.hpp"
#include "harness/enumerate.hpp"
#include "harness/compare_render.hpp"
#include "harness/registry.hpp"
#include "model/contacts_io.hpp"
#include "support/parallel.hpp"

namespace nb = nanobind;

namespace fcv::python {
namespace {

template <class T>
using Array1 = nb::ndarray<nb::numpy, T, nb::ndim<1>>;
template <class T>
using Array2 = nb::ndarray<nb::numpy, T, nb::ndim<2>>;
template <class T>
using Array3 = nb::ndarray<nb::numpy, T, nb::ndim<3>>;
using QuadsIn = nb::ndarray<const std::uint32_t, nb::shape<-1, 4>, nb::c_contig, nb::device::cpu>;
using RowsIn = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using GraspsIn = nb::ndarray<const double, nb::ndim<3>, nb::c_contig, nb::device::cpu>;

// A vector handed to numpy without a copy: the capsule owns it.
template <class T>
nb::capsule owner_of(std::vector<T>* v) {
  return nb::capsule(v, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
}
template <class T>
Array1<T> array1(std::vector<T>&& v) {
  auto* p = new std::vector<T>(std::move(v));
  return Array1<T>(p->data(), {p->size()}, owner_of(p));
}
Array2<std::uint32_t> quads_array(std::vector<Quad>&& qs) {
  auto* p = new std::vector<std::uint32_t>();
  p->reserve(qs.size() * 4);
  for (const Quad& q : qs) p->insert(p->end(), q.begin(), q.end());
  const std::size_t k = qs.size();
  qs.clear();
  return Array2<std::uint32_t>(p->data(), {k, 4}, owner_of(p));
}
Array1<std::uint8_t> verdict_array(const std::vector<Verdict>& v) {
  std::vector<std::uint8_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<std::uint8_t>(v[i]);
  return array1(std::move(out));
}

// The contacts of a set as one row per contact: px py [pz] nx ny [nz].
Array2<double> rows_of(const ContactSet& cs) {
  const std::size_t d = static_cast<std::size_t>(cs.dim);
  auto* p = new std::vector<double>();
  p->reserve(cs.size() * 2 * d);
  for (const Contact& c : cs.contacts) {
    for (std::size_t k = 0; k < d; ++k) p->push_back(c.p[k]);
    for (std::size_t k = 0; k < d; ++k) p->push_back(c.n[k]);
  }
  return Array2<double>(p->data(), {cs.size(), 2 * d}, owner_of(p));
}

// The checks of the contacts file's reader (docs/formats.md §Errors) on an array: its rows are its lines.
ContactSet set_of_rows(const double* x, std::size_t rows, std::size_t cols, double mu, const std::string& object) {
  static const std::regex name("[A-Za-z0-9_.-]{1,200}");
  if (!std::regex_match(object, name)) throw std::invalid_argument("bad object name '" + object + "' (allowed: [A-Za-z0-9_.-]+)");
  if (cols != 4 && cols != 6)
    throw std::invalid_argument("contacts: rows of 4 numbers (px py nx ny) or 6 (px py pz nx ny nz), not " + std::to_string(cols));
  if (!std::isfinite(mu) || mu < 0) throw std::invalid_argument("mu must be finite and >= 0");
  if (rows < 4 || rows > 100000) throw std::invalid_argument("contacts: 4 to 100000 rows, not " + std::to_string(rows));
  ContactSet cs;
  cs.object = object;
  cs.dim = cols == 4 ? 2 : 3;
  cs.mu = mu;
  const std::size_t d = static_cast<std::size_t>(cs.dim);
  for (std::size_t i = 0; i < rows; ++i, x += 2 * d) {
    Contact c;
    bool zero = true;
    for (std::size_t k = 0; k < 2 * d; ++k)
      if (!std::isfinite(x[k])) throw std::invalid_argument("contacts row " + std::to_string(i) + ": a number is not finite");
    for (std::size_t k = 0; k < d; ++k) c.p[k] = x[k], c.n[k] = x[d + k], zero = zero && x[d + k] == 0;
    if (zero) throw std::invalid_argument("contacts row " + std::to_string(i) + ": zero normal");
    cs.contacts.push_back(c);
  }
  return cs;
}

const Method& usable_method(const std::string& name, const ContactSet& cs) {
  const Method* m = find_method(name);
  if (!m) throw std::invalid_argument("unknown method '" + name + "' (fcv.methods() lists them)");
  if (!m->is_available()) throw std::invalid_argument("method '" + name + "' is not available: " + m->why_unavailable);
  if (!domain_accepts(m->info.domain, cs))
    throw std::invalid_argument("method '" + name + "' takes " +
                                (m->spatial() ? "spatial contacts (dim 3)" : "planar frictionless contacts (dim 2, mu 0)"));
  return *m;
}

std::vector<Quad> quads_of(QuadsIn q, std::size_t n) {
  std::vector<Quad> qs(q.shape(0));
  const std::uint32_t* x = q.data();
  for (std::size_t i = 0; i < qs.size(); ++i, x += 4) {
    if (!(x[0] < x[1] && x[1] < x[2] && x[2] < x[3] && x[3] < n))
      throw std::invalid_argument("quads row " + std::to_string(i) + ": indices must be i < j < k < l < " + std::to_string(n));
    qs[i] = Quad{x[0], x[1], x[2], x[3]};
  }
  return qs;
}

Array1<std::uint8_t> decide(const ContactSet& cs, const std::string& method, QuadsIn q) {
  const Method& m = usable_method(method, cs);
  const std::vector<Quad> qs = quads_of(q, cs.size());
  std::vector<Verdict> v;
  {
    nb::gil_scoped_release unlocked;
    m.decide(cs, qs, v);
  }
  return verdict_array(v);
}

// K grasps of four contacts each (K×4×4 planar, K×4×6 spatial): decided in sets of 4096 grasps, each grasp the
// quadruple of its own four contacts.
Array1<std::uint8_t> decide_grasps(GraspsIn g, const std::string& method, double mu) {
  if (g.shape(1) != 4 || (g.shape(2) != 4 && g.shape(2) != 6))
    throw std::invalid_argument("grasps: an array K x 4 x 4 (planar) or K x 4 x 6 (spatial)");
  const std::size_t k = g.shape(0), w = 4 * g.shape(2);
  std::vector<Verdict> all(k), part;
  const Method* m = nullptr;
  for (std::size_t b = 0; b < k; b += 4096) {
    const std::size_t e = std::min(k, b + 4096);
    const ContactSet cs = set_of_rows(g.data() + b * w, 4 * (e - b), g.shape(2), mu, "grasps");
    if (!m) m = &usable_method(method, cs);
    std::vector<Quad> qs(e - b);
    for (std::uint32_t i = 0; i < qs.size(); ++i) qs[i] = Quad{4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3};
    {
      nb::gil_scoped_release unlocked;
      m->decide(cs, qs, part);
    }
    std::copy(part.begin(), part.end(), all.begin() + static_cast<std::ptrdiff_t>(b));
  }
  return verdict_array(all);
}

// The FC quadruples of every C(n,4), lexicographic: `fcv enumerate`'s rows (harness/enumerate.hpp). Quadruples the
// method leaves undecided are not listed, and a RuntimeWarning says how many, as the CLI's stderr line does.
Array2<std::uint32_t> enumerate(const ContactSet& cs, const std::string& method) {
  const Method& m = usable_method(method, cs);
  std::vector<Quad> fc;
  EnumerateCounts c;
  {
    nb::gil_scoped_release unlocked;
    c = enumerate_fc(m, cs, Shard{}, false, [&fc](const Quad& q) { fc.push_back(q); });
  }
  if (c.undecided && PyErr_WarnEx(PyExc_RuntimeWarning, undecided_message(m, c.undecided).c_str(), 1) != 0)
    throw nb::python_error();
  return quads_array(std::move(fc));
}

// One method's per-query codes from its result's bit vectors (0 not FC, 1 FC, 2 failed).
Array1<std::uint8_t> codes_of(const MethodResult& r) {
  std::vector<std::uint8_t> out(r.verdict_fc.size());
  for (std::uint64_t i = 0; i < out.size(); ++i)
    out[i] = r.verdict_failed.size() && r.verdict_failed.get(i) ? 2 : r.verdict_fc.get(i) ? 1 : 0;
  return array1(std::move(out));
}

struct CompareArgs {
  std::vector<std::string> methods;
  std::string oracle;
  std::uint64_t sample = 0, seed = 1;
  bool verdicts = true, check_oracles = false, progress = false, timing = true;
};

// compare(): the JSON document (docs/cli.md §compare JSON) as `fcv compare --json` writes it, the per-query codes of
// the oracle and of each method, and the queries when they are not every quadruple (None: all, colex order).
nb::tuple compare_set(const ContactSet& cs, const CompareArgs& a, nb::object quads) {
  CompareOptions co;
  co.oracle = a.oracle;
  co.sample = a.sample;
  co.seed = a.seed;
  co.progress = a.progress;
  co.check_oracles = a.check_oracles;
  co.keep_verdicts = co.keep_oracle = a.verdicts;
  std::vector<Quad> explicit_quads;
  if (!quads.is_none()) {
    explicit_quads = quads_of(nb::cast<QuadsIn>(quads), cs.size());
    co.quads = &explicit_quads;
  }
  CompareResult r;
  {
    nb::gil_scoped_release unlocked;
    r = compare(cs, a.methods, co);
  }
  Json j;
  compare_json(j, r, a.timing);
  nb::list per_method;
  for (const MethodResult& mr : r.methods) per_method.append(a.verdicts ? nb::cast(codes_of(mr)) : nb::none());
  nb::object oracle = a.verdicts ? nb::cast(verdict_array(r.oracle_verdicts)) : nb::none();
  nb::object queries = nb::none();
  if (!explicit_quads.empty()) queries = nb::cast(quads_array(std::move(explicit_quads)));
  else if (!r.query_list.empty()) queries = nb::cast(quads_array(std::vector<Quad>(r.query_list)));
  return nb::make_tuple(j.str(), per_method, oracle, queries, r.ok());
}

// complete's certificates (docs/formats.md §Certificates): per quadruple (verdict code, stage, certificate JSON).
std::vector<std::tuple<int, std::string, std::string>> certify(const ContactSet& cs, QuadsIn q, const std::string& method,
                                                              int max_bits) {
  const Method& m = usable_method(method, cs);
  if (!m.certify) throw std::invalid_argument("method '" + method + "' gives no certificates");
  const std::vector<Quad> qs = quads_of(q, cs.size());
  CertifiedBatch b;
  {
    nb::gil_scoped_release unlocked;
    m.certify(cs, qs, max_bits, true, b);
  }
  std::vector<std::tuple<int, std::string, std::string>> out;
  for (std::size_t i = 0; i < qs.size(); ++i)
    out.emplace_back(static_cast<int>(b.verdicts[i]), b.stages[i], i < b.certificates.size() ? b.certificates[i] : "");
  return out;
}

// `count` sets of one degeneracy class, decoded from SplitMix64(seed)'s words one after another (the words of one
// batch of `fcv fuzz`: fuzz/campaign.cpp seeds each batch so).

std::vector<ContactSet> generate(const std::string& klass, std::uint64_t seed, std::size_t count, int dim, bool whole) {
  const auto& classes = whole ? fuzz::whole_set_classes() : dim == 3 ? fuzz::spatial_generator_classes() : fuzz::generator_classes();
  if (whole && dim != 2) throw std::invalid_argument("whole sets are planar (dim 2)");
  for (const auto& gc : classes)
    if (klass == gc.name) {
      fuzz::SeededWords words(seed);
      std::vector<ContactSet> out;
      for (std::size_t i = 0; i < count; ++i) out.push_back(gc.make(words));
      return out;
    }
  std::string known;
  for (const auto& gc : classes) known += std::string(known.empty() ? "" : ", ") + gc.name;
  throw std::invalid_argument("unknown class '" + klass + "' (dim " + std::to_string(dim) + ": " + known + ")");
}

std::vector<std::pair<std::string, std::string>> class_list(int dim, bool whole) {
  const auto& classes = whole ? fuzz::whole_set_classes() : dim == 3 ? fuzz::spatial_generator_classes() : fuzz::generator_classes();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& gc : classes) out.emplace_back(gc.name, gc.what);
  return out;
}

// A Python callable as a method. Its adapter (python/fcv/_api.py) takes a K×4×(2·dim) float64 batch and returns K
// verdict codes (uint8). The registry keeps a method forever (results point to it); registering a name again
// rebinds the callable behind it.
struct CallableSlot {
  std::mutex lock;
  nb::object adapter;
};
std::map<std::string, std::shared_ptr<CallableSlot>>& slots() {
  static auto* s = new std::map<std::string, std::shared_ptr<CallableSlot>>();  // never destroyed: no GIL at exit
  return *s;
}

void decide_by_callable(CallableSlot& slot, const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
  const std::size_t d = static_cast<std::size_t>(cs.dim), w = 4 * 2 * d;
  std::lock_guard<std::mutex> one_call_at_a_time(slot.lock);
  nb::gil_scoped_acquire locked;
  auto* buf = new std::vector<double>(qs.size() * w);
  for (std::size_t i = 0; i < qs.size(); ++i)
    for (std::size_t c = 0; c < 4; ++c) {
      const Contact& x = cs.contacts[qs[i][c]];
      double* row = buf->data() + i * w + c * 2 * d;
      for (std::size_t k = 0; k < d; ++k) row[k] = x.p[k], row[d + k] = x.n[k];
    }
  Array3<double> batch(buf->data(), {qs.size(), 4, 2 * d}, owner_of(buf));
  nb::object r = slot.adapter(batch, cs.mu);
  const auto codes = nb::cast<nb::ndarray<const std::uint8_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>>(r);
  if (codes.shape(0) != qs.size()) throw std::runtime_error("a Python method returned a wrong number of verdicts");
  out.resize(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) out[i] = codes.data()[i] == 1 ? Verdict::FC : codes.data()[i] == 2 ? Verdict::Failed : Verdict::NotFC;
}

void register_callable(const std::string& name, nb::object adapter, int dim, const std::string& contract,
                       const std::string& source, bool can_fail) {
  auto& s = slots();
  if (auto it = s.find(name); it != s.end()) {
    std::lock_guard<std::mutex> g(it->second->lock);
    it->second->adapter = std::move(adapter);
    return;
  }
  if (find_method(name)) throw std::invalid_argument("method name '" + name + "' is taken (fcv.methods() lists them)");
  auto slot = std::make_shared<CallableSlot>();
  slot->adapter = std::move(adapter);
  Method m;
  m.info.name = name;
  m.info.tier = Tier::Float;
  m.info.contract = contract == "necessary" ? Contract::Necessary : contract == "sufficient" ? Contract::Sufficient : Contract::DecidesFC;
  m.info.domain = dim == 3 ? Domain::SpatialFrictional : Domain::PlanarFrictionless;
  m.info.source = source;
  m.info.tags = {"python", "callable"};
  m.batch = 65536;
  m.can_fail = can_fail;
  m.decide = [slot](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) { decide_by_callable(*slot, cs, qs, out); };
  register_method(std::move(m));
  s.emplace(name, std::move(slot));
}

nb::list method_list() {
  nb::list out;
  for (const Method& m : registry()) {
    nb::dict d;
    d["name"] = m.name();
    d["tier"] = tier_name(m.info.tier);
    d["contract"] = contract_name(m.info.contract);
    d["domain"] = domain_name(m.info.domain);
    d["source"] = m.info.source;
    d["tags"] = m.info.tags;
    d["property"] = m.info.property;
    d["available"] = m.is_available();
    d["why_unavailable"] = m.why_unavailable;
    d["exact_evaluation"] = m.evaluates_exactly();
    d["certifies"] = static_cast<bool>(m.certify);
    out.append(d);
  }
  return out;
}

void bind_contact_set(nb::module_& m) {
  nb::class_<ContactSet>(m, "ContactSet", "A contact set: points and inward normals (doubles taken as exact rationals), mu, object name.")
      .def(nb::new_([](RowsIn a, double mu, const std::string& object) {
             return set_of_rows(a.data(), a.shape(0), a.shape(1), mu, object);
           }),
           nb::arg("rows"), nb::arg("mu") = 0.0, nb::arg("object") = "array")
      .def_ro("object", &ContactSet::object)
      .def_ro("dim", &ContactSet::dim)
      .def_ro("mu", &ContactSet::mu)
      .def_ro("file", &ContactSet::file)
      .def("__len__", &ContactSet::size)
      .def_prop_ro("rows", &rows_of, nb::rv_policy::automatic, "one row per contact: px py [pz] nx ny [nz] (a copy)")
      .def("format", [](const ContactSet& cs, const std::string& c) { return format_contacts(cs, c); }, nb::arg("comment") = "")
      .def("write", [](const ContactSet& cs, const std::string& p, const std::string& c) { write_contacts_file(p, cs, c); },
           nb::arg("path"), nb::arg("comment") = "");
}

}  // namespace
}  // namespace fcv::python

NB_MODULE(_core, m) {
  using namespace fcv;
  using namespace fcv::python;
  m.doc() = "fcv's compiled core (docs/python.md); use the package fcv, not this module";
  nb::exception<InputError>(m, "InputError", PyExc_ValueError);
  bind_contact_set(m);
  m.def("read_contacts", [](const std::string& p) { nb::gil_scoped_release u; return read_contacts_file(p); }, nb::arg("path"));
  m.def("parse_contacts", [](const std::string& t, const std::string& n) { return parse_contacts(t, n); }, nb::arg("text"),
        nb::arg("name") = "<text>");
  m.def("methods", &method_list);
  m.def("decide", &decide, nb::arg("contacts"), nb::arg("method"), nb::arg("quads"));
  m.def("decide_grasps", &decide_grasps, nb::arg("grasps"), nb::arg("method"), nb::arg("mu") = 0.0);
  m.def("enumerate", &enumerate, nb::arg("contacts"), nb::arg("method"));
  m.def("compare", [](const ContactSet& cs, const std::vector<std::string>& methods, const std::string& oracle,
                      std::uint64_t sample, std::uint64_t seed, nb::object quads, bool verdicts, bool check, bool progress,
                      bool timing) {
          return compare_set(cs, CompareArgs{methods, oracle, sample, seed, verdicts, check, progress, timing}, quads);
        },
        nb::arg("contacts"), nb::arg("methods"), nb::arg("oracle") = "", nb::arg("sample") = 0, nb::arg("seed") = 1,
        nb::arg("quads").none() = nb::none(), nb::arg("verdicts") = true, nb::arg("check_oracles") = false,
        nb::arg("progress") = false, nb::arg("timing") = true);
  m.def("certify", &certify, nb::arg("contacts"), nb::arg("quads"), nb::arg("method") = "complete", nb::arg("max_bits") = 256);
  m.def("generate", &generate, nb::arg("klass"), nb::arg("seed"), nb::arg("count") = 1, nb::arg("dim") = 2, nb::arg("whole") = false);
  m.def("classes", &class_list, nb::arg("dim") = 2, nb::arg("whole") = false);
  m.def("register_callable", &register_callable, nb::arg("name"), nb::arg("adapter"), nb::arg("dim"), nb::arg("contract"),
        nb::arg("source"), nb::arg("can_fail") = false);
  m.def("set_threads", &set_threads, nb::arg("threads"));
  m.def("threads", &threads);
}
