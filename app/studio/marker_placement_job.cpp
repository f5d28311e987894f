#include "marker_placement_job.h"

#include "engine/solve/head_stabilizer.h"
#include "engine/solve/retarget.h"

namespace studio {

bool MarkerPlacementJob::start(const engine::Project& project, const engine::Mesh& mesh,
                               const std::vector<bool>& paintable) {
  return job_.start(
      [project, mesh, paintable](BackgroundJob<MarkerPlacementResult>::Context& context) {
        MarkerPlacementResult result;
        result.face_markers = project.face_markers;
        engine::TakeCache cache;
        Eigen::MatrixXd S;
        engine::HeadStabilizer stabilizer;
        result.status = engine::buildBasis(project, cache, true, S, stabilizer);
        if (result.status) {
          context.setProgress(0.4);
          const Eigen::Matrix3Xd markers = Eigen::Map<const Eigen::Matrix3Xd>(S.data(), 3, S.rows() / 3);
          const std::vector<bool> flags = paintable.empty() ? std::vector<bool>(mesh.faceCount(), true) : paintable;
          result.status = engine::placeMarkers(mesh, flags, markers, {}, result.placement);
          // placeMarkers names no file; the project is what the user acted on.
          if (!result.status) result.status = engine::Status::failure(project.file.string(), result.status.message);
        }
        return result;
      },
      0.1);
}

} // namespace studio
