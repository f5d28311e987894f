#include "engine/project/project_marker_placement.h"

#include "engine/solve/head_stabilizer.h"
#include "engine/solve/retarget.h"

namespace engine {

Status placeProjectMarkers(const Project& project, const Mesh& mesh, const std::vector<bool>& paintable,
                           const std::vector<std::pair<int, int>>& landmarks, MarkerPlacement& out) {
  TakeCache cache;
  Eigen::MatrixXd S;
  HeadStabilizer stabilizer;
  if (Status s = buildBasis(project, cache, true, S, stabilizer); !s) return s;
  const Eigen::Matrix3Xd markers = Eigen::Map<const Eigen::Matrix3Xd>(S.data(), 3, S.rows() / 3);
  const std::vector<bool> flags = paintable.empty() ? std::vector<bool>(mesh.faceCount(), true) : paintable;
  // the stabilization reference holds the neutral frame's head markers in the face markers' space
  if (Status s = placeMarkers(mesh, flags, markers, landmarks, out, stabilizer.reference()); !s)
    return Status::failure(project.file.string(), s.message); // placeMarkers names no file
  return Status::success();
}

Status applyMarkerPlacement(Project& project, const std::vector<std::string>& face_markers,
                            const MarkerPlacement& placement) {
  if (face_markers != project.face_markers || placement.uv.size() != face_markers.size())
    return Status::failure(project.file.string(), "the face markers changed while placing them; place them again");
  for (size_t q = 0; q < face_markers.size(); ++q)
    project.marker_uv[face_markers[q]] = placement.uv[q];
  return Status::success();
}

} // namespace engine
