// tests/test_shards.cpp — shards and chunks of an all-quadruple run (docs/sharding.md): the lexicographic ranks,
// the shards' spans (a partition in order; shard K of N is the union of shards K·S … K·S + S − 1 of N·S), every
// shard run (the lexicographic sign table, naive's, the enumerators', findints' exact evaluation) against the
// whole-set run bit for bit, and the comparison merged from 1, 2, 7 and 64 shards — through the partial-result
// file — against the unsharded comparison, byte for byte, on every object of the corpus (n = 200).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "exact/planar_fc_memo.hpp"
#include "harness/compare.hpp"
#include "harness/compare_partial.hpp"
#include "harness/compare_render.hpp"
#include "harness/embedded_corpus.hpp"
#include "harness/oracle_check.hpp"
#include "harness/queries.hpp"
#include "harness/registry.hpp"
#include "model/quad.hpp"
#include "model/sample.hpp"

using namespace fcv;

namespace {

// The bits of shard `sh` of a whole-set (colex) vector, in the shard's lexicographic order.
BitVec shard_of(const BitVec& whole, std::uint32_t n, Shard sh) {
  BitVec out(shard_span(n, sh).count);
  const ColexRanker colex(n);
  std::uint64_t i = 0;
  for_each_anchor(n, false, {}, [&](std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t k = b + 1; k < n; ++k)
      for (std::uint32_t l = k + 1; l < n; ++l) out.set(i++, whole.get(colex(a, b, k, l)));
  }, sh);
  EXPECT_EQ(i, out.size());
  return out;
}

// The queries of one shard.
Queries shard_queries(std::uint32_t n, Shard sh, const LexRanker& lex) {
  const ShardSpan sp = shard_span(n, sh);
  Queries qs;
  qs.shard = sh, qs.n = n, qs.lex = &lex, qs.start = sp.start, qs.count = sp.count;
  return qs;
}

std::string json_of(const CompareResult& r) {
  Json j;
  compare_json(j, r, false);
  return j.str();
}

}  // namespace

TEST(Shards, LexicographicRanksAndUnranks) {
  for (std::uint32_t n : {4u, 5u, 9u, 13u}) {
    const LexRanker lex(n);
    const auto all = sample_quads(n, quad_count(n), 1);  // every quadruple, lexicographic
    ASSERT_EQ(all.size(), quad_count(n));
    for (std::uint64_t p = 0; p < all.size(); ++p) {
      const Quad& q = all[p];
      ASSERT_EQ(lex(q[0], q[1], q[2], q[3]), p) << n;
      ASSERT_EQ(lex.unrank(p), q) << n;
      ASSERT_EQ(quad_unrank(quad_rank(q)), q) << n;  // and the colex ranks
    }
  }
  SplitMix64 rng(5);
  for (std::uint32_t n : {200u, 1000u, 2000u, 40000u}) {
    const LexRanker lex(n);
    for (int t = 0; t < 20000; ++t) {
      const Quad q = random_quad(rng, n);
      ASSERT_EQ(quad_unrank(quad_rank(q)), q) << n;
      ASSERT_EQ(lex.unrank(lex(q[0], q[1], q[2], q[3])), q) << n;
    }
    const Quad last{n - 4, n - 3, n - 2, n - 1};
    EXPECT_EQ(lex(last[0], last[1], last[2], last[3]), quad_count(n) - 1);
    EXPECT_EQ(quad_unrank(quad_count(n) - 1), last);
  }
}

TEST(Shards, SpansPartitionInOrderAndNest) {
  for (std::uint32_t n : {4u, 7u, 30u, 200u}) {
    for (std::uint32_t N : {1u, 2u, 7u, 64u}) {
      std::uint64_t next = 0;
      for (std::uint32_t k = 0; k < N; ++k) {
        const ShardSpan s = shard_span(n, Shard{k, N});
        if (s.count) EXPECT_EQ(s.start, next) << n << " " << k << "/" << N;
        next += s.count;
        // shard k of N = shards k·3 … k·3 + 2 of 3N, in order
        std::uint64_t sub = 0, at = s.start;
        for (std::uint32_t t = 0; t < 3; ++t) {
          const ShardSpan u = shard_span(n, Shard{k * 3 + t, N * 3});
          if (u.count) EXPECT_EQ(u.start, at);
          at += u.count, sub += u.count;
        }
        EXPECT_EQ(sub, s.count) << n << " " << k << "/" << N;
      }
      EXPECT_EQ(next, quad_count(n)) << n << " " << N;
    }
  }
}

TEST(Shards, QueriesSliceIsTheLexicographicRun) {
  const std::uint32_t n = 11;
  const LexRanker lex(n);
  const Queries qs = shard_queries(n, Shard{2, 5}, lex);
  const ShardSpan sp = shard_span(n, Shard{2, 5});
  std::vector<Quad> got;
  qs.slice(3, sp.count, got);
  ASSERT_EQ(got.size(), sp.count - 3);
  for (std::uint64_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], lex.unrank(sp.start + 3 + i));
  EXPECT_EQ(qs.at(0), lex.unrank(sp.start));
}

TEST(Shards, QueryWalkerStepsAndJumps) {
  const std::uint32_t n = 12;
  const LexRanker lex(n);
  const Queries sharded = shard_queries(n, Shard{1, 3}, lex);
  Queries all;
  all.count = quad_count(n);
  for (const Queries* qs : {&sharded, static_cast<const Queries*>(&all)}) {
    QueryWalker w(*qs);
    for (std::uint64_t i = 0; i < qs->count; i += 1 + i % 70) ASSERT_EQ(w.at(i), qs->at(i)) << i;
    EXPECT_EQ(w.at(3), qs->at(3));  // backwards: unranked
  }
}

// Every shard run against its whole-set run, on four corpus objects, 7 shards.
TEST(Shards, ShardRunsEqualTheWholeSetRuns) {
  const Method& exact = *find_method("exact");
  const Method& naive = *find_method("naive");
  const Method& findints = *find_method("findints");
  const Method& fx = *find_method("findints-exact");
  ASSERT_TRUE(exact.decide_shard && naive.decide_shard && findints.exactly_shard && fx.enumerate);
  for (const auto& cs : embedded_objects()) {
    if (cs.object != "hexagon" && cs.object != "circle" && cs.object != "rectangle-tilted" && cs.object != "star")
      continue;  // (every object goes through the sharded compare below)
    const auto n = static_cast<std::uint32_t>(cs.size());
    BitVec we(quad_count(n)), wn(quad_count(n)), wf(quad_count(n)), wff(quad_count(n));
    exact.decide_all(cs, we, {});
    naive.decide_all(cs, wn, {});
    fx.decide_all(cs, wf, {});
    findints.exactly_all(cs, wff, {});
    for (std::uint32_t k = 0; k < 7; ++k) {
      const Shard sh{k, 7};
      const std::uint64_t c = shard_span(n, sh).count;
      BitVec e(c), v(c), f(c), ff(c);
      exact.decide_shard(cs, sh, e, {});
      naive.decide_shard(cs, sh, v, {});
      shard_run_of(fx.enumerate)(cs, sh, f, {});
      findints.exactly_shard(cs, sh, ff, {});
      EXPECT_TRUE(e == shard_of(we, n, sh)) << cs.object << " exact, shard " << k;
      EXPECT_TRUE(v == shard_of(wn, n, sh)) << cs.object << " naive, shard " << k;
      EXPECT_TRUE(f == shard_of(wf, n, sh)) << cs.object << " findints-exact, shard " << k;
      EXPECT_TRUE(ff == shard_of(wff, n, sh)) << cs.object << " findints evaluated exactly, shard " << k;
      ex::force_sign_route(2);  // the O(n²) pencils instead of the sign table (docs/sharding.md §Count mode)
      BitVec p(c);
      exact.decide_shard(cs, sh, p, {});
      ex::force_sign_route(0);
      EXPECT_TRUE(p == shard_of(we, n, sh)) << cs.object << " exact through the pencils, shard " << k;
      // and the shard's FC count is not trivially zero on the whole object
      if (k == 0) EXPECT_GT(we.count(), 0u) << cs.object;
    }
  }
}

// The naive variants' exact evaluation from the sign tables (whole set and shards) is their Mpzf evaluation, on
// every quadruple of every fifth contact of each corpus object (flat cones, equal normals and the circle's
// near-degenerate triples included). naive's differs from the exact judge (its flat-cone gap) and naive-corrected's
// from naive's, so both rules are exercised.
TEST(Shards, NaiveEvaluatedExactlyFromTheSignTables) {
  const Method& naive = *find_method("naive");
  const Method& corrected = *find_method("naive-corrected");
  std::uint64_t naive_vs_judge = 0, corrected_vs_naive = 0;
  for (const auto& full : embedded_objects()) {
    ContactSet cs = full;
    cs.contacts.clear();
    for (std::size_t i = 0; i < full.size(); i += 5) cs.contacts.push_back(full.contacts[i]);
    const auto n = static_cast<std::uint32_t>(cs.size());
    BitVec judge(quad_count(n));
    find_method("exact")->decide_all(cs, judge, {});
    std::vector<BitVec> all;
    for (const Method* m : {&naive, &corrected}) {
      ASSERT_TRUE(m->exactly && m->exactly_all && m->exactly_shard) << m->name();
      all.emplace_back(quad_count(n));
      m->exactly_all(cs, all.back(), {});
      std::uint64_t r = 0;  // colex rank
      for (std::uint32_t l = 3; l < n; ++l)
        for (std::uint32_t k = 2; k < l; ++k)
          for (std::uint32_t j = 1; j < k; ++j)
            for (std::uint32_t i = 0; i < j; ++i, ++r)
              ASSERT_EQ(all.back().get(r), m->exactly(cs, Quad{i, j, k, l})) << m->name() << " " << cs.object << " " << r;
      for (std::uint32_t k = 0; k < 3; ++k) {
        const Shard sh{k, 3};
        BitVec part(shard_span(n, sh).count);
        m->exactly_shard(cs, sh, part, {});
        EXPECT_TRUE(part == shard_of(all.back(), n, sh)) << m->name() << " " << cs.object << " shard " << k;
      }
    }
    for (std::uint64_t r = 0; r < quad_count(n); ++r) {
      naive_vs_judge += all[0].get(r) != judge.get(r);
      corrected_vs_naive += all[1].get(r) != all[0].get(r);
    }
  }
  EXPECT_GT(naive_vs_judge, 0u) << "naive's algorithmic faults";
  EXPECT_GT(corrected_vs_naive, 0u) << "the flat cones naive-corrected rejects";
}

// The comparison of every corpus object, merged from 1, 2 and 7 shards (and 64 on three objects) through their
// partial-result files and cut into chunks in-process, is the unsharded comparison, byte for byte (the JSON without times).
TEST(Shards, MergedShardsEqualTheUnshardedCompare) {
  const auto dir = std::filesystem::temp_directory_path() / ("fcv_test_shards_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::uint64_t faults = 0;
  for (const auto& cs : embedded_objects()) {
    // findints: an enumerator with an exact evaluation and a float-wrench reference; exact: the lexicographic sign
    // table; naive (on the hexagon): a shard run, attributed quadruple by quadruple
    std::vector<std::string> methods{"findints", "exact"};
    if (cs.object == "hexagon") methods.push_back("naive");
    CompareOptions o;
    o.oracle = "findints-exact";
    o.progress = false;
    const CompareResult whole = compare(cs, methods, o);
    ASSERT_FALSE(whole.stages.empty()) << "the unsharded run is the plain whole-set run";
    const std::string want = json_of(whole);
    for (const auto& m : whole.methods) faults += m.false_positive + m.false_negative;
    if (cs.object == "hexagon") EXPECT_GT(whole.methods[2].false_positive, 0u) << "naive on the hexagon";
    for (std::uint32_t N : {1u, 2u, 7u, 64u}) {
      if (N == 64 && cs.object != "hexagon" && cs.object != "circle" && cs.object != "star") continue;  // (time)
      std::vector<std::string> paths;
      for (std::uint32_t k = 0; k < N; ++k) {
        CompareOptions s = o;
        s.shard = Shard{k, N};
        const CompareResult part = compare(cs, methods, s);
        const auto p = dir / (cs.object + "." + std::to_string(k) + "of" + std::to_string(N) + ".json");
        std::ofstream(p) << partial_json(part, cs, s.max_examples);
        paths.push_back(p.string());
      }
      std::reverse(paths.begin(), paths.end());  // any order on input
      EXPECT_EQ(json_of(merge_partials(paths)), want) << cs.object << ", " << N << " shards";
    }
    CompareOptions c = o;
    c.chunk_quads = 1000003;  // about 65 chunks
    EXPECT_EQ(json_of(compare(cs, methods, c)), want) << cs.object << ", in chunks";
  }
  EXPECT_GT(faults, 0u) << "a comparison without faults would merge trivially";
  std::filesystem::remove_all(dir);
}

// Count mode: the chunked compare through the pencils (the route when the C(n,3) table would not fit) is the
// chunked compare through the sign table, byte for byte: the judge `exact`, the float-wrench references (the
// attribution's input class) and the naive variants' exact evaluation (their algorithmic class) all change route.
TEST(Shards, PencilRouteIsTheSignTableRoute) {
  std::uint64_t input_faults = 0, algorithmic = 0;
  for (const auto& cs : embedded_objects()) {
    if (cs.object != "hexagon" && cs.object != "circle") continue;
    const std::vector<std::string> methods{"findints", "naive", "naive-corrected"};
    CompareOptions o;
    o.progress = false;
    o.chunk_quads = 4000037;  // about 16 chunks
    ex::force_sign_route(1);
    const CompareResult table = compare(cs, methods, o);
    ex::force_sign_route(2);
    const CompareResult pencils = compare(cs, methods, o);
    ex::force_sign_route(0);
    EXPECT_EQ(json_of(pencils), json_of(table)) << cs.object;
    for (const auto& m : table.methods)
      input_faults += m.fp_attr.input + m.fn_attr.input, algorithmic += m.fp_attr.algorithmic + m.fn_attr.algorithmic;
  }
  EXPECT_GT(input_faults, 0u) << "the float-wrench references were exercised";
  EXPECT_GT(algorithmic, 0u) << "naive's exact evaluation was exercised";
}

// The kernel checker on shards: each shard checks its part (its batch paths on the shard, the whole set's spread
// subset where it falls in the shard), and the merged check of 1 and 7 shards (through partial files) and of a
// chunked run is the unsharded check: the same paths, decided counts and notes, byte for byte in the JSON.
TEST(Shards, CheckedShardsMergeToTheCheckedWholeSet) {
  const auto dir = std::filesystem::temp_directory_path() / ("fcv_test_check_shards_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& full : embedded_objects()) {
    if (full.object != "hexagon" && full.object != "circle") continue;
    ContactSet cs = full;  // every second contact (100: 3.9·10⁶ quadruples), for time
    cs.contacts.clear();
    for (std::size_t i = 0; i < full.size(); i += 2) cs.contacts.push_back(full.contacts[i]);
    for (const char* oracle : {"exact", "findints-exact"}) {
      CompareOptions o;
      o.oracle = oracle;
      o.progress = false;
      o.check_oracles = true;
      o.check.reference_budget = 3001;
      o.check.per_quad_budget = 97;
      const std::vector<std::string> methods{"findints", "naive"};
      const CompareResult whole = compare(cs, methods, o);
      ASSERT_TRUE(whole.checked && whole.check.ok());
      ASSERT_EQ(whole.check.reference_decided, 3001u);
      const std::string want = json_of(whole);
      ASSERT_NE(want.find("\"paths\""), std::string::npos);
      for (std::uint32_t N : {1u, 7u}) {
        std::vector<std::string> paths;
        for (std::uint32_t k = 0; k < N; ++k) {
          CompareOptions s = o;
          s.shard = Shard{k, N};
          const auto p = dir / (cs.object + oracle + std::to_string(k) + "of" + std::to_string(N));
          std::ofstream(p) << partial_json(compare(cs, methods, s), cs, s.max_examples);
          paths.push_back(p.string());
        }
        EXPECT_EQ(json_of(merge_partials(paths)), want) << cs.object << " " << oracle << ", " << N << " shards";
      }
      CompareOptions c = o;
      c.chunk_quads = 500009;
      EXPECT_EQ(json_of(compare(cs, methods, c)), want) << cs.object << " " << oracle << ", in chunks";
    }
  }
  std::filesystem::remove_all(dir);
}

// The shard checker can fail: one flipped verdict of a shard's judge is caught, with its quadruple.
TEST(Shards, ShardCheckerReportsAFlippedJudge) {
  const ContactSet cs = embedded_objects().at(0);
  const auto n = static_cast<std::uint32_t>(cs.size());
  const LexRanker lex(n);
  const Queries qs = shard_queries(n, Shard{1, 3}, lex);
  BitVec judge(qs.count);
  find_method("exact")->decide_shard(cs, qs.shard, judge, {});
  OracleCheckOptions co;
  co.reference_budget = 2000;
  co.per_quad_budget = 50;
  EXPECT_TRUE(check_planar_oracles_shard(cs, qs, judge, "exact", co).ok());
  const std::uint64_t t = qs.count / 2 + 17;
  judge.set(t, !judge.get(t));
  const OracleCheck c = check_planar_oracles_shard(cs, qs, judge, "flipped", co);
  EXPECT_EQ(c.disagreements, 1u);
  ASSERT_EQ(c.bugs.size(), 1u);
  const Quad f = qs.at(t);
  EXPECT_NE(c.bugs[0].find("quadruple " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                           std::to_string(f[2]) + " " + std::to_string(f[3])),
            std::string::npos)
      << c.bugs[0];
  // (off the reference's subset, the judge is the base: the two batch paths disagree with it)
  ASSERT_GE(c.paths.size(), 3u);
  EXPECT_EQ(c.paths[1].name, "exact (sign table)");
  EXPECT_EQ(c.paths[1].disagreements, 1u);
  EXPECT_EQ(c.paths[2].name, "findints-exact (pencils)");
  EXPECT_EQ(c.paths[2].disagreements, 1u);
}

TEST(Shards, MergeRefusesMissingDuplicateAndForeignShards) {
  const auto objs = embedded_objects();
  const auto dir = std::filesystem::temp_directory_path() / ("fcv_test_shards_bad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto part = [&](const ContactSet& cs, std::uint32_t k, std::uint32_t N, const std::string& name) {
    CompareOptions o;
    o.progress = false;
    o.shard = Shard{k, N};
    const auto p = dir / name;
    std::ofstream(p) << partial_json(compare(cs, {"findints"}, o), cs, 5);
    return p.string();
  };
  const std::string a0 = part(objs[0], 0, 3, "a0"), a1 = part(objs[0], 1, 3, "a1"), a2 = part(objs[0], 2, 3, "a2");
  const std::string b1 = part(objs[1], 1, 3, "b1");
  auto message = [](const std::vector<std::string>& ps) {
    try {
      merge_partials(ps);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("merged");
  };
  EXPECT_NE(message({a0, a2}).find("shard 1/3 is missing"), std::string::npos) << message({a0, a2});
  EXPECT_NE(message({a0, a1, a1, a2}).find("is also in"), std::string::npos);
  EXPECT_NE(message({a0, b1, a2}).find("the input differs"), std::string::npos);
  EXPECT_EQ(message({a2, a0, a1}), "merged");
  std::ofstream(dir / "junk") << "{\"format\":\"something\"}";
  EXPECT_NE(message({(dir / "junk").string()}).find("not a partial result"), std::string::npos);
  std::filesystem::remove_all(dir);
}
