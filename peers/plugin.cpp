// peers/plugin.cpp — `--method plugin:NAME=path/libx.so`: a user's predicate as a shared library implementing the
// C ABI of include/fcv/predicate.h (docs/external-methods.md §Plugin ABI), loaded with dlopen.
// Contract: the one the user declares; the plugin's verdict bytes are checked (0, 1, 2), never guessed.
// Batches of up to 65536 quadruples are split into sub-batches decided on the parallel loop (support/parallel.hpp)
// unless the plugin asks for FCV_FLAG_SERIAL; the contact set is handed over once (fcv_begin_set) per set.
#include <dlfcn.h>

#include <filesystem>
#include <memory>
#include <mutex>

#include "fcv/predicate.h"
#include "peers/external_method.hpp"
#include "support/parallel.hpp"

namespace fcv {

namespace {

using namespace external_detail;

using AbiFn = uint32_t (*)(void);
using InitFn = int (*)(const char*);
using FiniFn = void (*)(void);
using FlagsFn = uint32_t (*)(void);
using BeginFn = int (*)(fcv_contact_set*);
using EndFn = void (*)(fcv_contact_set*);
using DecideFn = int (*)(const fcv_contact_set*, uint64_t, const uint32_t*, uint8_t*);
using WrenchFn = int (*)(const fcv_contact_set*, double*);
using ErrorFn = const char* (*)(void);

constexpr std::size_t kSubBatch = 8192;

struct Plugin {
  std::string name;
  void* handle = nullptr;
  FiniFn fini = nullptr;
  BeginFn begin = nullptr;
  EndFn end = nullptr;
  DecideFn decide = nullptr;
  WrenchFn wrenches = nullptr;
  ErrorFn last_error = nullptr;
  bool serial = false;
  std::mutex mutex;  // the held set; every decide call when serial
  HeldSet held;
  fcv_contact_set set{};
  std::string object;
  std::vector<FloatWrench> held_wrenches;
  bool set_open = false;
  std::uint64_t batches = 0;
  bool done = false;

  std::string error_text(int rc) const {
    std::string s = "returned " + std::to_string(rc);
    if (last_error) {
      const char* e = last_error();
      if (e && *e) s += ": " + std::string(e);
    }
    return s;
  }
  void close_set() {
    if (set_open && end) end(&set);
    set_open = false;
    held.held = false;
  }
  // Hands cs over when it is not the one held (called under the mutex).
  void ensure(const ContactSet& cs) {
    if (held.same(cs)) return;
    close_set();
    held.take(cs);
    object = cs.object;
    set = fcv_contact_set{};
    set.dim = static_cast<uint32_t>(cs.dim);
    set.n = cs.size();
    set.contacts = held.data.data();
    set.mu = cs.mu;
    set.object = object.c_str();
    held_wrenches.clear();
    if (begin) {
      const int rc = begin(&set);
      if (rc != 0) {
        held.held = false;
        throw ExternalFailure("method '" + name + "': fcv_begin_set on " + cs.file + " " + error_text(rc));
      }
    }
    set_open = true;
    if (wrenches && cs.dim == 2) {
      std::vector<double> w(cs.size() * 3);
      if (wrenches(&set, w.data()) == 0)
        for (std::size_t i = 0; i < cs.size(); ++i) held_wrenches.push_back({w[3 * i], w[3 * i + 1], w[3 * i + 2]});
    }
  }
  void shutdown() {
    if (done) return;
    done = true;
    close_set();
    if (fini) fini();
    // the library stays mapped: its code may still be referenced by static destructors of the plugin
  }
};

template <class F>
F symbol(void* h, const char* name) {
  return reinterpret_cast<F>(dlsym(h, name));
}

void decide(Plugin& p, const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
  std::unique_lock<std::mutex> lock(p.mutex);
  p.ensure(cs);
  const std::uint64_t batch = p.batches++;
  if (!p.serial) lock.unlock();  // the set stays: decide calls come from one comparison at a time
  std::vector<uint8_t> v(qs.size(), 0xff);
  const auto* quads = reinterpret_cast<const uint32_t*>(qs.data());
  const std::size_t parts = (qs.size() + kSubBatch - 1) / kSubBatch;
  std::vector<int> rc(parts, 0);
  parallel_for(parts, [&](std::size_t k) {
    const std::size_t b = k * kSubBatch, e = std::min(qs.size(), b + kSubBatch);
    rc[k] = p.decide(&p.set, e - b, quads + 4 * b, v.data() + b);
  }, p.serial ? parts + 1 : 1);
  for (int r : rc)
    if (r != 0) throw ExternalFailure("method '" + p.name + "': " + batch_where(batch, qs, cs) + ": decide " + p.error_text(r));
  out.resize(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) {
    if (v[i] > 2)
      throw ExternalFailure("method '" + p.name + "': " + batch_where(batch, qs, cs) + ": verdict byte " +
                            std::to_string(v[i]) + " for quadruple " + std::to_string(qs[i][0]) + " " +
                            std::to_string(qs[i][1]) + " " + std::to_string(qs[i][2]) + " " +
                            std::to_string(qs[i][3]) + " (expected 0, 1 or 2)");
    out[i] = static_cast<Verdict>(v[i]);  // FCV_NOT_FC, FCV_FC, FCV_FAILED are Verdict's first three values
  }
}

}  // namespace

Method make_plugin_method(const ExternalDecl& d) {
  namespace fs = std::filesystem;
  const std::string who = "method '" + d.name + "': ";
  fs::path path(d.target);
  if (path.is_relative() && !d.base_dir.empty()) path = fs::path(d.base_dir) / path;
  if (!fs::exists(path)) throw std::invalid_argument(who + "plugin " + path.string() + " does not exist");
  // a path with a '/' makes dlopen take it as a file, never a library search
  const std::string file = path.has_parent_path() ? path.string() : ("./" + path.string());
  void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) throw std::invalid_argument(who + "cannot load plugin: " + std::string(dlerror()));
  auto p = std::make_shared<Plugin>();
  p->name = d.name;
  p->handle = h;
  const auto abi = symbol<AbiFn>(h, "fcv_predicate_abi");
  if (!abi) throw std::invalid_argument(who + file + " has no fcv_predicate_abi (is it an fcv plugin? see fcv/predicate.h)");
  if (abi() != FCV_PREDICATE_ABI_VERSION)
    throw std::invalid_argument(who + file + " implements ABI version " + std::to_string(abi()) + "; this fcv takes " +
                                std::to_string(FCV_PREDICATE_ABI_VERSION));
  const auto planar = symbol<DecideFn>(h, "fcv_decide_planar");
  const auto spatial = symbol<DecideFn>(h, "fcv_decide_spatial");
  const Domain domain = choose_domain(d, planar != nullptr, spatial != nullptr);
  p->decide = domain == Domain::PlanarFrictionless ? planar : spatial;
  p->fini = symbol<FiniFn>(h, "fcv_fini");
  p->begin = symbol<BeginFn>(h, "fcv_begin_set");
  p->end = symbol<EndFn>(h, "fcv_end_set");
  p->wrenches = domain == Domain::PlanarFrictionless ? symbol<WrenchFn>(h, "fcv_planar_wrenches") : nullptr;
  p->last_error = symbol<ErrorFn>(h, "fcv_last_error");
  if (const auto flags = symbol<FlagsFn>(h, "fcv_predicate_flags")) p->serial = (flags() & FCV_FLAG_SERIAL) != 0;
  if (const auto init = symbol<InitFn>(h, "fcv_init")) {
    const int rc = init(d.arg.c_str());
    if (rc != 0) throw std::invalid_argument(who + "fcv_init " + p->error_text(rc));
  }
  on_shutdown([p] { p->shutdown(); });

  Method m;
  m.info = external_info(d, domain, "plugin " + file);
  m.decide = [p](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) { decide(*p, cs, qs, out); };
  m.batch = 65536;
  m.concurrent = !p->serial;
  m.can_fail = true;
  m.failure = Failure::SolverFailed;
  if (p->wrenches)
    m.rounded_wrenches = [p](const ContactSet& cs) {
      std::lock_guard<std::mutex> lock(p->mutex);
      p->ensure(cs);
      return p->held_wrenches;
    };
  return m;
}

}  // namespace fcv
