// float/findints_variant.inc — the driver shared by the FINDINTS variants' translation units (like
// naive_variant.inc). Expects findints_algorithm.hpp included in an unnamed namespace and kCorrected defined;
// defines the functions the variant's descriptor (model/method.hpp) holds.

struct StreamSink {
  const fcv::QuadSink& sink;
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { sink(fcv::Quad{i, j, k, l}); }
};

void run_all(const fcv::ContactSet& cs, fcv::BitVec& out, const fcv::Progress& progress) {
  std::fill(out.words().begin(), out.words().end(), 0);
  fcv::ColexBitSink s(out, static_cast<std::uint32_t>(cs.size()));
  algorithm1<double, kCorrected>(cs, s, progress, /*colex=*/true);
}

void enumerate(const fcv::ContactSet& cs, const fcv::QuadSink& sink, const fcv::Progress& progress, fcv::Shard shard) {
  StreamSink s{sink};
  algorithm1<double, kCorrected>(cs, s, progress, false, shard);
}

// One shard into its bit vector (lexicographic positions within the shard): the stream's anchors and calls, the
// answers written by fcv::ShardBitSink without a call through fcv::QuadSink per quadruple.
void run_shard(const fcv::ContactSet& cs, fcv::Shard shard, fcv::BitVec& out, const fcv::Progress& progress) {
  std::fill(out.words().begin(), out.words().end(), 0);
  const auto n = static_cast<std::uint32_t>(cs.size());
  fcv::ShardBitSink s(out, n, fcv::shard_span(n, shard).start);
  algorithm1<double, kCorrected>(cs, s, progress, false, shard);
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


// The variant's descriptor: its exact evaluation (exact/findints_exact.hpp, every comparison an exact predicate) is
// joined in the registry.
fcv::Method make_variant(const char* name, const char* source) {
  fcv::Method m = fcv::planar_method({name, fcv::Tier::Float, fcv::Contract::DecidesFC,
                                      fcv::Domain::PlanarFrictionless, source, {"planar-float", "enumerator"}},
                                     decide, run_all);
  m.rounded_wrenches = float_wrenches;
  m.enumerate = enumerate;
  m.decide_shard = run_shard;
  return m;
}
