#pragma once
// Region influence: how much of each shape's deformation a region's mask covers, and from it the shapes each region
// solves. A weight on a shape whose deformation the region's mask barely reaches moves nothing on the face (the
// per-vertex blend multiplies it by r_k(v) ~ 0), so the marker motion it "explains" is lost: such shapes are left
// out of the region's solve.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"
#include "solver/blend_solver.h"

namespace engine {

struct MaskSource;

// The magnitudes |delta_i(v)| of every shape at the paintable vertices, computed once per rig, so that the influence
// can be recomputed cheaply whenever the masks change (a #regions by #paintable times #paintable by #shapes product).
class ShapeMotion {
public:
  ShapeMotion() = default;
  // @param[in] rig                 the loaded rig
  // @param[in] paintable_vertices  #V flags (VertexMaskSampling::paintable)
  ShapeMotion(const Rig& rig, const std::vector<bool>& paintable_vertices);

  int shapeCount() const { return static_cast<int>(magnitude_.cols()); }
  int vertexCount() const { return vertex_count_; }

  // I(k, i) = sum_v r_k(v) |delta_i(v)| / sum_v |delta_i(v)| over the paintable vertices v: the share of shape i's
  // deformation that region k's mask covers. Rows of a normalized mask set sum to 1 per shape. A shape that moves no
  // paintable vertex has I = 0 in every region.
  // @param[in] region_weights  #V by #regions r_k(v) (vertexRegionWeights())
  // @return #regions by #shapes
  Eigen::MatrixXd influence(const Eigen::MatrixXf& region_weights) const;

private:
  int vertex_count_ = 0;
  std::vector<int> paintable_; // #P vertex indices
  Eigen::MatrixXf magnitude_;  // #P by #shapes: |delta_i(v)|
  Eigen::RowVectorXd total_;   // #shapes: sum over the paintable vertices
};

// The shapes each region solves: I(k, i) >= min_influence, then the region's own lists: a shape its mask entry
// includes is always solved there, one it excludes never. min_influence <= 0 solves every shape everywhere (the
// behaviour before region influence), apart from the lists.
// @param[in] influence     #regions by #shapes (ShapeMotion::influence)
// @param[in] masks         #regions mask entries with their include/exclude lists (names of rig shapes)
// @param[in] shape_names   #shapes, the rig's order
// @return #shapes by #regions flags, the layout BlendSolver::setup takes
solver::ShapeMask solvedShapes(const Eigen::MatrixXd& influence, double min_influence,
                               const std::vector<MaskSource>& masks, const std::vector<std::string>& shape_names);

// The influence table of a rig and mask set, and the shapes each region solves.
struct RegionInfluence {
  Eigen::MatrixXd influence; // #regions by #shapes I(k, i)
  solver::ShapeMask solved;  // #shapes by #regions (solvedShapes())
};

// @param[in] sampling        vertexMaskSampling() of the rig
// @param[in] region_weights  #V by #regions r_k(v) (vertexRegionWeights())
// @param[in] masks           #regions mask entries (their include/exclude lists)
RegionInfluence regionInfluence(const Rig& rig, const VertexMaskSampling& sampling,
                                const Eigen::MatrixXf& region_weights, double min_influence,
                                const std::vector<MaskSource>& masks);

// Checks the masks' include/exclude lists against the rig's shapes.
// @return ok, or an error naming `file` and the first unknown shape or a shape both included and excluded.
Status checkRegionShapeLists(const std::vector<MaskSource>& masks, const std::vector<std::string>& shape_names,
                             const std::string& file);

// The influence table as text for `info`: one row per shape, one column per region, the excluded entries marked.
std::string influenceTable(const Eigen::MatrixXd& influence, const solver::ShapeMask& solved,
                           const std::vector<std::string>& region_names, const std::vector<std::string>& shape_names);

} // namespace engine
