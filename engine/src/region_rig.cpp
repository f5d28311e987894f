#include "engine/solve/region_rig.h"

#include "engine/mask/mask_set.h"
#include "engine/mask/region_influence.h"
#include "engine/mask/vertex_region_weights.h"

namespace engine {

Status loadRegionRig(const Project& project, SolveMode mode, RegionRig& out) {
  RegionRig result;
  if (Status s = loadRig(project.rig, result.rig); !s) return s;
  const int vertices = result.rig.vertexCount();
  if (mode == SolveMode::global) {
    result.region_names = {"global"};
    result.region_weights = Eigen::MatrixXf::Ones(vertices, 1);
  } else {
    if (project.masks.empty())
      return Status::failure(project.file.string(), "the project has no masks (\"masks\" is empty): add at least one");
    MaskSet masks;
    if (Status s = loadMaskSet(project.masks, masks); !s) return s;
    result.region_names = masks.region_names;
    const VertexMaskSampling sampling = vertexMaskSampling(result.rig.neutral, result.rig.paintable_faces);
    result.region_weights = vertexRegionWeights(sampling, masks.image);
    std::vector<std::string> shape_names;
    for (const auto& s : result.rig.shapes)
      shape_names.push_back(s.name);
    if (Status s = checkRegionShapeLists(project.masks, shape_names, project.file.string()); !s) return s;
    RegionInfluence influence =
        regionInfluence(result.rig, sampling, result.region_weights, project.min_influence, project.masks);
    result.influence = std::move(influence.influence);
    result.solved = std::move(influence.solved);
  }
  out = std::move(result);
  return Status::success();
}

Mesh::RowsX3f regionShapeDelta(const RegionRig& rig, int region, int shape) {
  const Mesh::RowsX3f& delta = rig.rig.shapes[static_cast<size_t>(shape)].delta;
  Mesh::RowsX3f out(delta.rows(), 3);
  for (Eigen::Index v = 0; v < delta.rows(); ++v)
    out.row(v) = rig.region_weights(v, region) * delta.row(v);
  return out;
}

} // namespace engine
