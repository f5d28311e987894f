#pragma once
// Writing solved weights as a Maya ASCII animation file (.anim, animVersion 1.1), the format Maya's animImportExport
// plugin reads: one anim curve per region-split shape on the weights of a blendShape node.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/export/key_reduction.h"
#include "engine/export/region_shape_targets.h"
#include "engine/solve/take_weights.h"

namespace engine {

struct MayaAnimOptions {
  std::string node = "blendShape1"; // the blendShape node named in the file (Maya's name for the first one)
  std::optional<double> tolerance;  // key reduction (reduceKeys()); none: one key per frame
};

// Writes one anim curve per target, atomically (writeFileAtomically()):
//
//   animVersion 1.1; mayaVersion 2018; timeUnit <mayaTimeUnit(rate)>; linearUnit cm; angularUnit deg;
//   startTime <first key>; endTime <last key>;
//   anim weight.<name> <name> <node> 0 0 <attribute index>;
//   animData { input time; output unitless; weighted 0; preInfinity constant; postInfinity constant;
//              keys { <time> <weight> linear linear 1 1 0; ... } }
//
// Frame j of the take is keyed at time first_frame + j in the rate's Maya unit (or at (first_frame + j) / rate in
// "sec" when Maya has no unit for the rate). Linear tangents make Maya interpolate kept keys the way reduceKeys()
// assumes. The attribute index is the target's position in `targets`, which is the weight index of a blendShape
// built from export-rig's OBJ targets in the same order. The row/child addressing "0 0" is a single node without
// children, as Maya writes it for a blendShape. Numbers have no exponent (Maya's reader does not parse one) and
// read back exactly.
//
// @param[in]  path     destination; its folder must exist
// @param[in]  weights  the solved take (rate > 0, at least one frame)
// @param[in]  targets  the curves to write (allRegionShapeTargets() or nonZeroRegionShapeTargets()), each naming a
//                      region and shape of `weights`
// @param[in]  options  node name (a Maya name, no white space or ';'), key reduction
// @param[out] keys     optional: keys kept and keys in total
// @return ok, or a failure naming `path`: no frames, no targets, a bad node name, a non-finite weight (naming the
//         curve and the frame), a write error; on failure the old file is untouched.
Status writeMayaAnim(const std::filesystem::path& path, const TakeWeights& weights,
                     const std::vector<RegionShapeTarget>& targets, const MayaAnimOptions& options = {},
                     KeyCount* keys = nullptr);

} // namespace engine
