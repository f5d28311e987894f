#pragma once
// Mesh: a triangulated mesh with a UV layout, as loaded from OBJ. Position and UV indices are separate because
// a UV seam gives one position several UVs (the ICT head has 26,719 positions and 28,911 UVs).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace engine {

struct Mesh {
  using RowsX3f = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
  using RowsX2f = Eigen::Matrix<float, Eigen::Dynamic, 2, Eigen::RowMajor>;
  using RowsX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

  RowsX3f V;                      // #V by 3 positions (model units; the sample and ICT rig use centimetres)
  RowsX2f UV;                     // #UV by 2 texture coordinates, u right, v up, [0,1] for the paintable layout
  RowsX3i F;                      // #F by 3 position indices, counter-clockwise seen from outside
  RowsX3i FUV;                    // #F by 3 UV indices, corner by corner with F
  std::vector<int> face_material; // #F index into `materials` (-1 when the OBJ gave none)
  std::vector<std::string> materials;

  int vertexCount() const { return static_cast<int>(V.rows()); }
  int faceCount() const { return static_cast<int>(F.rows()); }
};

} // namespace engine
