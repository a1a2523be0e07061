// bench/bench_complete.cpp — printed, never asserted. Median time per grasp of the certified oracle `complete`
// against the Han-style float peer `socp-float` (cvxpy + Clarabel) on the same grasps of the 3D corpus, measured in
// the same run. complete is timed per grasp, single-threaded, certificate checks included; socp-float reports its
// Python wall time per grasp (parameter update, solve, rank test) and Clarabel's own solve time.
// Goal (3D oracle issue): median complete ≤ 1× median socp-float.
//   usage: fcv_bench_complete [--grasps K] [--objects a,b,...]     (K grasps in all, split evenly; default 10000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "support/clock.hpp"
#include "harness/compare.hpp"
#include "harness/embedded_corpus.hpp"
#include "peers/socp.hpp"
#include "oracle/complete.hpp"

using namespace fcv;

namespace {
double now() { return now_s(); }  // support/clock.hpp
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::uint64_t total = 10000;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--grasps") && i + 1 < argc) total = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--objects") && i + 1 < argc) {
      const std::string list(argv[++i]);
      only.reserve(list.size() + 2);
      only.push_back(',');
      only.append(list);
      only.push_back(',');
    }
    else {
      std::fprintf(stderr, "usage: fcv_bench_complete [--grasps K] [--objects a,b,...]\n");
      return 2;
    }
  }
  std::vector<ContactSet> objs;
  for (auto& cs : embedded_objects_3d())
    if (only.empty() || only.find("," + cs.object + ",") != std::string::npos) objs.push_back(cs);
  if (objs.empty()) {
    std::fprintf(stderr, "fcv_bench_complete: no such object\n");
    return 2;
  }
  const bool socp = socp_available();
  const std::uint64_t per = (total + objs.size() - 1) / objs.size();
  std::printf("complete vs socp-float: median time per grasp, the same %llu grasps per object (fixed seed), same run\n",
              static_cast<unsigned long long>(per));
  std::printf("%-14s %8s %12s %14s %16s %12s %12s %8s %7s\n", "object", "grasps", "complete us", "socp wall us",
              "socp solver us", "ratio/wall", "ratio/solver", "undec.", "socp≠");
  std::vector<double> all_c, all_w, all_s;
  for (const auto& cs : objs) {
    const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), per, 2026);
    const orc::CompleteOracle o(cs);
    std::vector<double> tc;
    std::vector<std::uint8_t> verdict;
    std::uint64_t undecided = 0;
    for (const auto& q : qs) {
      const double t0 = now();
      const auto c = o.decide({q[0], q[1], q[2], q[3]});
      tc.push_back(now() - t0);
      verdict.push_back(static_cast<std::uint8_t>(c.verdict));
      undecided += c.verdict == Verdict::Undecided;
    }
    std::vector<double> tw, ts;
    std::uint64_t differ = 0;
    if (socp) {
      std::vector<std::vector<std::uint32_t>> g;
      for (const auto& q : qs) g.push_back({q[0], q[1], q[2], q[3]});
      std::vector<SocpAnswer> a;
      socp_float_status(cs, g, a);
      for (std::size_t i = 0; i < a.size(); ++i) {
        tw.push_back(a[i].wall_seconds);
        ts.push_back(a[i].solver_seconds);
        if (verdict[i] != 2 && (a[i].status == 1) != (verdict[i] == 1)) ++differ;
      }
    }
    const double mc = median(tc) * 1e6, mw = median(tw) * 1e6, ms = median(ts) * 1e6;
    if (socp)
      std::printf("%-14s %8zu %12.1f %14.1f %16.1f %12.3f %12.3f %8llu %7llu\n", cs.object.c_str(), qs.size(), mc, mw,
                  ms, mc / mw, mc / ms, static_cast<unsigned long long>(undecided), static_cast<unsigned long long>(differ));
    else
      std::printf("%-14s %8zu %12.1f %14s %16s %12s %12s %8llu %7s\n", cs.object.c_str(), qs.size(), mc, "-", "-", "-",
                  "-", static_cast<unsigned long long>(undecided), "-");
    all_c.insert(all_c.end(), tc.begin(), tc.end());
    all_w.insert(all_w.end(), tw.begin(), tw.end());
    all_s.insert(all_s.end(), ts.begin(), ts.end());
  }
  const double mc = median(all_c) * 1e6;
  if (socp) {
    const double mw = median(all_w) * 1e6, ms = median(all_s) * 1e6;
    std::printf("%-14s %8zu %12.1f %14.1f %16.1f %12.3f %12.3f\n", "all", all_c.size(), mc, mw, ms, mc / mw, mc / ms);
    std::printf("goal: complete <= 1x socp-float. complete/socp-float = %.3f against its wall time, %.3f against "
                "Clarabel's solve time alone\n", mc / mw, mc / ms);
  } else {
    std::printf("%-14s %8zu %12.1f\nsocp-float is unavailable here: %s\n", "all", all_c.size(), mc, socp_why_unavailable());
  }
  return 0;
}
