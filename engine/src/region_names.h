#pragma once
// Private (suggested masks): naming regions after the part of the face their shapes move.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/project/rig.h"
#include "engine/suggest/mask_suggestion.h"

namespace engine::detail {

// The part of the face a shape moves, from its name (brow, cheek, nose, eye, jaw, mouth); else the name itself,
// lower case, without its side.
std::string facePart(const std::string& shape);

// Names the regions after the face part whose shapes have the largest share of their motion in them, and sets each
// region's top_shape. Regions of one group (a left/right pair) share the part and differ by side; names are unique
// (a group whose best part is taken gets its next best, or a number). A group that covers a whole side is "face".
// @param[in] raw            #ids by #shapes |delta_i(v)|
// @param[in] vertex_region  #V regions of the paintable vertices
// @param[in] groups         regions named alike
void nameRegions(const Eigen::MatrixXf& raw, const std::vector<int>& ids, const std::vector<int>& vertex_region,
                 const Rig& rig, const std::vector<std::vector<int>>& groups, std::vector<SuggestedRegion>& regions);

} // namespace engine::detail
