// fuzz/generators.hpp — degeneracy-making decoders: a stream of random words becomes a small planar contact set
// (4 to 7 contacts) of one degeneracy class. The same decoders serve `fcv fuzz` (words from SplitMix64) and the
// libFuzzer targets (words from the fuzzer's bytes), so a class means the same thing in both.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/contacts.hpp"
#include "model/sample.hpp"

namespace fcv::fuzz {

// Where the decoders take their randomness from.
class WordSource {
 public:
  virtual ~WordSource() = default;
  virtual std::uint64_t next() = 0;
  std::uint32_t below(std::uint32_t n) { return n ? static_cast<std::uint32_t>(next() % n) : 0; }
  int range(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo + 1))); }
};

// Bytes as words (libFuzzer): 8 bytes a word, zeros once they run out.
class ByteWords : public WordSource {
 public:
  ByteWords(const std::uint8_t* data, std::size_t size) : d_(data), n_(size) {}
  std::uint64_t next() override;

 private:
  const std::uint8_t* d_;
  std::size_t n_, pos_ = 0;
};

// The words of SplitMix64(seed) (model/sample.hpp): the randomness of `fcv fuzz`, one seed per batch
// (fuzz/campaign.cpp), of the Python module's generators and of the tests.
class SeededWords : public WordSource {
 public:
  explicit SeededWords(std::uint64_t seed) : r_(seed) {}
  std::uint64_t next() override { return r_.next(); }

 private:
  SplitMix64 r_;
};

struct GeneratorClass {
  const char* name;
  const char* what;
  ContactSet (*make)(WordSource&);
};

// The classes, in a fixed order: nudged-exact, concurrent, parallel-sides, mirrored-repeated, opposite-normals,
// exponents, rational-rotation, then exact-geometry (contacts of a corpus/2d-exact object, docs/exact-geometry.md)
// and exact-geometry-Kulp for K = 1…4 (one coordinate nudged by K ulps: how fast verdicts fall apart next to true
// degeneracy).
const std::vector<GeneratorClass>& generator_classes();

// First word picks the class (libFuzzer), the rest decode the set.
ContactSet decode_any(WordSource& src, std::string* class_name = nullptr);

// Whole contact sets of 5–40 contacts (sides, pencils, parallel lines, bit-identical repeats; positions and normals
// rescaled to subnormal, tiny, huge and mixed exponents), for the batch exact paths: whole-exact,
// whole-scaled-positions, whole-scaled-normals, whole-mixed-exponents, whole-all.
const std::vector<GeneratorClass>& whole_set_classes();
ContactSet decode_whole(WordSource& src, std::string* class_name = nullptr);
// The largest whole set the decoders make (5…40, default 40): `fcv fuzz --whole-max-contacts` (long campaigns of
// many small whole sets). Not thread-safe: set it before decoding.
void set_whole_set_max_contacts(int n);
int whole_set_max_contacts();

}  // namespace fcv::fuzz
