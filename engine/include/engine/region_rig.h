#pragma once
// RegionRig: the rig together with the per-vertex region weights r_k(v) of a solve mode - what every exporter of the
// localized result (glTF morph targets, region-split OBJ shapes) needs besides the weights themselves.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/mesh.h"
#include "engine/project.h"
#include "engine/rig.h"
#include "engine/status.h"

namespace engine {

struct RegionRig {
  Rig rig;
  std::vector<std::string> region_names;  // #regions: the project's masks in order, or {"global"}
  Eigen::MatrixXf region_weights;         // #V by #regions, r(v, k) = r_k(v); rows sum to 1 (global: all ones)

  int regionCount() const { return static_cast<int>(region_names.size()); }
};

// Loads the project's rig and, for the localized mode, its masks sampled at every vertex (vertexRegionWeights()).
// @return ok, or the first problem, naming the file (rig meshes, mask files).
Status loadRegionRig(const Project& project, SolveMode mode, RegionRig& out);

// The region-split delta of shape `shape` in region `region`: r_k(v) * delta_i(v) for every vertex, #V by 3.
// Summing w_k(i) times these over k and i reproduces LocalizedBlend exactly (up to float rounding).
Mesh::RowsX3f regionShapeDelta(const RegionRig& rig, int region, int shape);

}  // namespace engine
