#pragma once
// Exporting the region-split rig as OBJ meshes, the targets of a Maya or Blender blendShape node that the .anim
// curves (and the weights JSON names) drive.
#include <filesystem>
#include <vector>

#include "engine/core/status.h"
#include "engine/export/region_shape_targets.h"
#include "engine/solve/region_rig.h"

namespace engine {

// Writes `dir`/neutral.obj (the neutral with its UVs and materials) and `dir`/<name>.obj for every target of
// nonZeroRegionShapeTargets(rig, global): the neutral's positions plus r_k(v) * delta_i(v) (regionShapeDelta()),
// same topology and UVs. Blending the targets with the localized weights w_k(i) reproduces the engine's localized
// blend. All files are staged and moved into `dir` together (FileTransaction: all or nothing, even across kill -9): on
// failure none is left behind.
// @param[in]  rig      the region rig (loadRegionRig())
// @param[in]  global   name the targets for the global solve ("<shape>" instead of "<shape>_<region>")
// @param[in]  dir      the folder, created if needed; files of the same names are replaced
// @param[out] written  optional: the targets written, in file order
// @return ok, or the first failure (naming the folder or the file)
Status exportRegionRigObj(const RegionRig& rig, bool global, const std::filesystem::path& dir,
                          std::vector<RegionShapeTarget>* written = nullptr);

} // namespace engine
