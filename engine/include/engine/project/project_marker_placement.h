#pragma once
// "Place markers" on a project, in two halves that `mocapblend place-markers` and the studio share: compute the
// placement from the project's basis neutral frame (placeProjectMarkers), then write it into the project
// (applyMarkerPlacement; ProjectSession::applyMarkerPlacement makes that one undo step).
#include <string>
#include <utility>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"
#include "engine/project/project.h"
#include "engine/suggest/marker_placement.h"

namespace engine {

// Builds the basis neutral frame's stabilized face markers (buildBasis, neutral only) and aligns them to the neutral
// mesh (placeMarkers, with the neutral frame's head markers for the landmark start).
// @param[in]  project    the project (its basis neutral frame is read)
// @param[in]  mesh       the rig's neutral mesh
// @param[in]  paintable  #F flags of `mesh`; empty = every face
// @param[in]  landmarks  (marker index, vertex index) pairs, see placeMarkers(); empty = the automatic start
// @param[out] out        the placement, in project.face_markers order
// @return ok, or the first problem naming the file (the basis take; the project file for a failed alignment)
Status placeProjectMarkers(const Project& project, const Mesh& mesh, const std::vector<bool>& paintable,
                           const std::vector<std::pair<int, int>>& landmarks, MarkerPlacement& out);

// Writes a placement into the project: marker_uv[face_markers[q]] = placement.uv[q].
// @param[in] face_markers  the markers the placement placed, in its order
// @return a failure naming the project file when face_markers is not project.face_markers or the sizes differ
//         (the project is then unchanged)
Status applyMarkerPlacement(Project& project, const std::vector<std::string>& face_markers,
                            const MarkerPlacement& placement);

} // namespace engine
