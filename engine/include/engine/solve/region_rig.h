#pragma once
// RegionRig: the rig together with the per-vertex region weights r_k(v) of a solve mode - what every exporter of the
// localized result (glTF morph targets, region-split OBJ shapes) needs besides the weights themselves.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "solver/blend_solver.h"

namespace engine {

struct RegionRig {
  Rig rig;
  std::vector<std::string> region_names; // #regions: the project's masks in order, or {"global"}
  Eigen::MatrixXf region_weights;        // #V by #regions, r(v, k) = r_k(v); rows sum to 1 (global: all ones)
  // The project's region influence (localized): #regions by #shapes I(k, i), and the shapes each region solves
  // (#shapes by #regions; empty = every shape, as in the global mode)
  Eigen::MatrixXd influence;
  solver::ShapeMask solved;

  int regionCount() const { return static_cast<int>(region_names.size()); }
  bool solves(int region, int shape) const { return solved.size() == 0 || solved(shape, region) != 0; }
};

// Loads the project's rig and, for the localized mode, its masks sampled at every vertex (vertexRegionWeights()) and
// the region influence with the project's min_influence and include/exclude lists.
// @return ok, or the first problem, naming the file (rig meshes, mask files).
Status loadRegionRig(const Project& project, SolveMode mode, RegionRig& out);

// The region-split delta of shape `shape` in region `region`: r_k(v) * delta_i(v) for every vertex, #V by 3.
// Summing w_k(i) times these over k and i reproduces LocalizedBlend exactly (up to float rounding).
Mesh::RowsX3f regionShapeDelta(const RegionRig& rig, int region, int shape);

} // namespace engine
