// fuzz/generators3d.hpp — degeneracy-making decoders for spatial frictional input: a stream of words (the same
// WordSource / ByteWords as the planar decoders, fuzz/generators.hpp) becomes a small dim-3 contact set of 4 to 6
// contacts of one degeneracy class, with μ from a short list (0, tan 10°, 1/2, 1, 3/4, 10⁶; now and then a random
// double in (0, 2)). Every set is valid input: finite numbers, nonzero normals, dim 3, μ ≥ 0 finite, ≥ 4 contacts.
// Each class first builds an *exact* degenerate configuration from small integers and dyadic rationals (so the
// degeneracy holds exactly in the doubles); some then perturb it by a few ulps or by a rounded rotation.
//
// Word layout (make_seeds.py encodes corpus quadruples through it, so keep the two in step): the first word picks
// the class (decode_any_spatial), the next one μ (below(8): 0..5 the list, 6 tan 10° again, 7 a random double),
// then the class's own words. `mirrored-repeated` takes its base contacts as raw doubles (a word that is the bit
// pattern of 0 or of a double of magnitude in [2^-64, 2^64] stands for itself; any other word for a small dyadic),
// so any quadruple of the 3D corpus decodes back exactly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/generators.hpp"
#include "model/contacts.hpp"

namespace fcv::fuzz {

inline constexpr double kMuTan10 = 0x1.691e1ebc5cbbcp-3;  // tan 10°, rounded (the 3D corpus' μ)

// The classes, in a fixed order: nudged-exact, concurrent, parallel-faces, mirrored-repeated, opposite-normals,
// exponents, rational-rotation.
const std::vector<GeneratorClass>& spatial_generator_classes();

// First word picks the class (libFuzzer), the rest decode the set.
ContactSet decode_any_spatial(WordSource& src, std::string* class_name = nullptr);

// The raw-double reading of one word described above (exposed for tests and the seed writer's checks).
double word_coordinate(std::uint64_t w);

}  // namespace fcv::fuzz
