#pragma once
// Private to the sample head: the neutral mesh in double precision together with the grid bookkeeping the
// blendshapes need (which ring/column/slit side each skin vertex is on).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/project/mesh.h"
#include "engine/sample/sample_head.h"
#include "sample_head_surface.h"

namespace engine::sample {

using RowsX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct SampleHeadBuild {
  GridLayout layout;
  std::vector<GridVertex> grid; // one per skin vertex; the crown pole has ring == layout.rings
  int skin_vertex_count = 0;
  int eye_vertex_begin = 0, eye_vertex_end = 0;     // both eyeballs
  int mouth_vertex_begin = 0, mouth_vertex_end = 0; // the mouth bag
  Mesh mesh;                                        // float copy of V, with UVs, faces and materials
  RowsX3d V;                                        // #V by 3 neutral positions, double precision
  RowsX3d N;                                        // #V by 3 unit area-weighted vertex normals of the neutral
  std::vector<int> mirror;                          // #V mirrored vertex
};

// Builds the neutral mesh (skin, eyeballs, mouth bag), exactly mirror symmetric.
SampleHeadBuild buildSampleHeadMesh(const SampleHeadOptions& options);

// Skin positions (first skin_vertex_count rows) re-evaluated with other lid states (left, right eye).
RowsX3d skinPositions(const SampleHeadBuild& build, const LidState& left, const LidState& right);

// The blendshapes as per-vertex deltas from build.V (#V by 3 each, cm).
struct SampleShapeDeltas {
  std::vector<std::string> names;
  std::vector<RowsX3d> deltas;
  int symmetric_count = 0; // deltas[0, symmetric_count) are exactly mirror symmetric
};
SampleShapeDeltas buildSampleHeadShapes(const SampleHeadBuild& build, const SampleHeadOptions& options);

// Makes a per-vertex delta field exactly mirror symmetric: rows on the -X side are replaced by the mirrored rows
// of their partners, and midline rows get a zero x component.
void symmetrise(const SampleHeadBuild& build, RowsX3d& delta);

} // namespace engine::sample
