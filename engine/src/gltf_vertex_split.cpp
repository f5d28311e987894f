#include "engine/export/gltf_vertex_split.h"

#include <algorithm>
#include <cassert>
#include <cstdint>

namespace engine {

GltfVertexSplit gltfVertexSplit(const Mesh& mesh) {
  assert(mesh.FUV.rows() == mesh.F.rows() && "every face needs UV indices");
  const Eigen::Index faces = mesh.F.rows();
  // One 64-bit key per corner, (position << 32 | uv): sorting the keys orders the vertices by position, then UV.
  std::vector<std::uint64_t> keys(static_cast<size_t>(faces) * 3);
  for (Eigen::Index f = 0; f < faces; ++f)
    for (int c = 0; c < 3; ++c) {
      assert(mesh.F(f, c) >= 0 && mesh.F(f, c) < mesh.V.rows() && "position index out of range");
      assert(mesh.FUV(f, c) >= 0 && mesh.FUV(f, c) < mesh.UV.rows() && "UV index out of range");
      keys[static_cast<size_t>(f * 3 + c)] =
          (static_cast<std::uint64_t>(mesh.F(f, c)) << 32) | static_cast<std::uint32_t>(mesh.FUV(f, c));
    }
  std::vector<std::uint64_t> unique = keys;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());

  GltfVertexSplit split;
  split.position.resize(unique.size());
  split.uv.resize(unique.size());
  for (size_t g = 0; g < unique.size(); ++g) {
    split.position[g] = static_cast<int>(unique[g] >> 32);
    split.uv[g] = static_cast<int>(unique[g] & 0xffffffffu);
  }
  // each corner's vertex is the rank of its key among the unique keys
  split.F.resize(faces, 3);
  for (Eigen::Index f = 0; f < faces; ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t key = keys[static_cast<size_t>(f * 3 + c)];
      split.F(f, c) = static_cast<int>(std::lower_bound(unique.begin(), unique.end(), key) - unique.begin());
    }
  return split;
}

} // namespace engine
