#include "marker_placement_job.h"

#include "engine/project/project_marker_placement.h"

namespace studio {

bool MarkerPlacementJob::start(const engine::Project& project, const engine::Mesh& mesh,
                               const std::vector<bool>& paintable) {
  return job_.start(
      [project, mesh, paintable](BackgroundJob<MarkerPlacementResult>::Context&) {
        MarkerPlacementResult result;
        result.face_markers = project.face_markers;
        result.status = engine::placeProjectMarkers(project, mesh, paintable, {}, result.placement);
        return result;
      },
      0.1);
}

} // namespace studio
