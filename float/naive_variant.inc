// float/naive_variant.inc — the batch driver shared by the naive variants' translation units.
// Expects: naive_algorithm.hpp included in an unnamed namespace, and the macros FCV_SCALAR (double or long double)
// and FCV_CORRECTED (0 or 1). Defines, in the same unnamed namespace, the functions the variant's descriptor (model/method.hpp) holds.
// Included (not compiled on its own) so each variant is one code text compiled under its own flags.

using Scalar = FCV_SCALAR;
constexpr bool kCorrected = FCV_CORRECTED;

std::vector<Vec3<Scalar>> all_wrenches(const fcv::ContactSet& cs) {
  std::vector<Vec3<Scalar>> w;
  w.reserve(cs.size());
  for (const auto& c : cs.contacts) w.push_back(planar_wrench<Scalar>(c));
  return w;
}

void run_all(const fcv::ContactSet& cs, fcv::BitVec& out, const fcv::Progress& progress) {
  const auto w = all_wrenches(cs);
  fcv::for_each_quad_colex(static_cast<std::uint32_t>(w.size()), out, progress,
                           [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                             return naive_fc<Scalar, kCorrected>(w[i], w[j], w[k], w[l]);
                           });
}

void run_shard(const fcv::ContactSet& cs, fcv::Shard shard, fcv::BitVec& out, const fcv::Progress& progress) {
  const auto w = all_wrenches(cs);
  fcv::for_each_quad_lex(static_cast<std::uint32_t>(w.size()), shard, out, progress,
                         [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) {
                           return naive_fc<Scalar, kCorrected>(w[i], w[j], w[k], w[l]);
                         });
}

bool decide(const fcv::ContactSet& cs, const fcv::Quad& q) {
  const auto& c = cs.contacts;
  return naive_fc<Scalar, kCorrected>(planar_wrench<Scalar>(c[q[0]]), planar_wrench<Scalar>(c[q[1]]),
                                      planar_wrench<Scalar>(c[q[2]]), planar_wrench<Scalar>(c[q[3]]));
}

std::vector<fcv::FloatWrench> float_wrenches(const fcv::ContactSet& cs) {
  std::vector<fcv::FloatWrench> out;
  for (const auto& v : all_wrenches(cs))
    out.push_back({static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)});
  return out;
}

// The variant's descriptor: its exact evaluation (CGAL::Mpzf, exact/naive_exactly.cpp) is joined in the registry.
fcv::Method make_variant(const char* name, const char* source) {
  fcv::Method m = fcv::planar_method(
      {name, fcv::Tier::Float, fcv::Contract::DecidesFC, fcv::Domain::PlanarFrictionless, source, {"planar-float"}},
      decide, run_all);
  m.rounded_wrenches = float_wrenches;
  m.decide_shard = run_shard;
  return m;
}
