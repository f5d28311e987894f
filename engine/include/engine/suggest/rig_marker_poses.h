#pragma once
// Rig marker poses: what each rig shape does to the markers, predicted from the rig itself. Each face marker sits on
// the neutral surface at its UV; a similarity (rotation, translation, scale) maps the rig's neutral surface points onto
// the stabilized markers of the basis neutral frame, and the same similarity maps each shape's delta at those points
// into the take. Used to find the basis in a range-of-motion take (suggest-basis) and for "rig" basis poses.
#include <Eigen/Core>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/rig.h"
#include "engine/suggest/marker_placement.h"

namespace engine {

struct RigMarkerPoses {
  Similarity transform; // rig units -> take millimetres (stabilized frame)
  // 3*#markers by #shapes: shape i's predicted marker displacement from the neutral, take millimetres
  Eigen::MatrixXd D;
  double fit_rms = 0.0; // RMS distance (mm) between the mapped rig neutral points and the neutral frame's markers
  double fit_max = 0.0; // the largest of those distances (mm)
};

// @param[in] rig      the loaded rig (neutral mesh and shape deltas)
// @param[in] uvs      #markers face-marker UVs (place-markers writes them)
// @param[in] neutral  3*#markers stabilized neutral-frame markers (mm), all finite
// @param[out] out     the transform and the predicted displacements
// @return ok, or an error when there are fewer than 3 markers, the rig has no paintable UV layout or the neutral
//         markers are degenerate.
Status rigMarkerPoses(const Rig& rig, const std::vector<Eigen::Vector2d>& uvs, const Eigen::VectorXd& neutral,
                      RigMarkerPoses& out);

} // namespace engine
