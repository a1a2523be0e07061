// float/findints.cpp — method `findints`: thesis ch. IV Algorithm 1 with FINDINTS (§4.2–§4.3), IEEE double,
// -ffp-contract=off. Contract: decides FC (enumerates all FC quadruples). See findints_algorithm.hpp for the
// algorithm and our reading of the chapter.
#include <cmath>
#include <vector>

#include "float/planar_float_method.hpp"
#include "model/range_tree_2d.hpp"

namespace {
#include "float/findints_algorithm.hpp"
constexpr bool kCorrected = false;

struct BitSink {
  fcv::BitVec& out;
  fcv::ColexRanker rank;
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { out.set(rank(i, j, k, l), true); }
};

struct StreamSink {
  const fcv::QuadSink& sink;
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { sink(fcv::Quad{i, j, k, l}); }
};

void run_all(const fcv::ContactSet& cs, fcv::BitVec& out, const fcv::Progress& progress) {
  std::fill(out.words().begin(), out.words().end(), 0);
  BitSink s{out, fcv::ColexRanker(static_cast<std::uint32_t>(cs.size()))};
  algorithm1<double, kCorrected>(cs, s, progress);
}

void enumerate(const fcv::ContactSet& cs, const fcv::QuadSink& sink, const fcv::Progress& progress) {
  StreamSink s{sink};
  algorithm1<double, kCorrected>(cs, s, progress);
}

bool decide(const fcv::ContactSet& cs, const fcv::Quad& q) {
  fcv::ContactSet four;
  for (auto i : q) four.contacts.push_back(cs.contacts[i]);
  bool found = false;
  auto s = [&](std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t) { found = true; };
  algorithm1<double, kCorrected>(four, s, fcv::Progress{});
  return found;
}

std::vector<fcv::FloatWrench> float_wrenches(const fcv::ContactSet& cs) {
  std::vector<fcv::FloatWrench> out;
  for (const auto& c : cs.contacts) {
    const FV3<double> v = findints_wrench<double>(c);
    out.push_back({v.x, v.y, v.z});
  }
  return out;
}

bool available() { return true; }
}  // namespace

namespace fcv::flt {
const PlanarFloatMethod findints{run_all, decide, float_wrenches, nullptr, available, "", enumerate};
}  // namespace fcv::flt
