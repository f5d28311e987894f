#pragma once
// The vertices of a glTF mesh: glTF has one index per corner, shared by every attribute, so a position that carries
// several UVs (a UV seam) becomes several glTF vertices.
#include <vector>

#include "engine/project/mesh.h"

namespace engine {

struct GltfVertexSplit {
  // #G glTF vertices, each a distinct (position index, UV index) pair of the mesh's face corners, ordered by position
  // index, then UV index: where a mesh has no seam and every position is in a triangle, glTF vertex g is position g.
  std::vector<int> position; // #G indices into Mesh::V
  std::vector<int> uv;       // #G indices into Mesh::UV
  Mesh::RowsX3i F;           // #F by 3 glTF vertex indices, corner by corner with Mesh::F

  int vertexCount() const { return static_cast<int>(position.size()); }
};

// Splits the mesh's positions at UV seams. Positions that no triangle uses are left out.
// @param[in] mesh  F and FUV (#F by 3 each) index V and UV
// @return the glTF vertices and triangles
// Preconditions: every index in F is in [0, #V) and every index in FUV in [0, #UV).
GltfVertexSplit gltfVertexSplit(const Mesh& mesh);

} // namespace engine
