// model/off_mesh.hpp — polyhedral meshes in the OFF format (docs/formats.md §Meshes): the faces seed 004's regions
// are computed on (docs/ponce.md §Projection). Vertices are doubles (decimal or hex tokens, read as contacts files read
// numbers), taken as exact rationals like every input of fcv; faces are convex polygons listed counter-clockwise as
// seen from outside. Errors: fcv::InputError (FILE:LINE: what), never a crash.
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace fcv {

struct OffMesh {
  std::string file;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::vector<int>> faces;  // vertex indices, counter-clockwise seen from outside
};

OffMesh parse_off(std::string_view text, const std::string& filename);
OffMesh read_off_file(const std::string& path);

}  // namespace fcv
