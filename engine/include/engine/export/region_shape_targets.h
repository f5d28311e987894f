#pragma once
// The region-split shapes an export names: one target per (region, shape) pair, called "<shape>_<region>" (just
// "<shape>" for the global solve), so that the OBJ targets of export-rig, the curves of the Maya .anim and the names
// in the weights JSON all agree.
#include <string>
#include <vector>

#include "engine/solve/region_rig.h"

namespace engine {

struct RegionShapeTarget {
  int region = 0;   // index into the region names
  int shape = 0;    // index into the rig's shapes
  std::string name; // a Maya attribute name: [A-Za-z_][A-Za-z0-9_]*, unique among the targets
};

// The name of one target: "<shape>_<region>", or "<shape>" when `global`. Characters Maya does not allow in an
// attribute name become '_' and a leading digit gets a '_' in front (Maya attribute and node names cannot start with
// one, and the .anim reader would take the word for a number).
std::string regionShapeTargetName(const std::string& shape, const std::string& region, bool global);

// Every (region, shape) pair, region-major (k * #shapes + i, the row order of TakeWeights::W), with unique names
// (a later pair whose cleaned name is taken gets "_2", "_3", ...; "neutral" counts as taken, it is export-rig's
// neutral mesh).
// @param[in] global  the solve was global (one region, named "global")
std::vector<RegionShapeTarget> allRegionShapeTargets(const std::vector<std::string>& region_names,
                                                     const std::vector<std::string>& shape_names, bool global);

// The pairs whose region-split delta r_k(v) * delta_i(v) is not zero at every vertex, in the same order and with the
// same names as allRegionShapeTargets() (a skipped pair does not shift the names of the others).
std::vector<RegionShapeTarget> nonZeroRegionShapeTargets(const RegionRig& rig, bool global);

} // namespace engine
