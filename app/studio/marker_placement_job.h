#pragma once
// MarkerPlacementJob: the studio's "Place markers" button. On a worker thread it builds the basis neutral frame's
// stabilized face markers (engine::buildBasis, neutral only) and aligns them to the neutral mesh
// (engine::placeMarkers, automatic start refined by ICP), like `mocapblend place-markers` without landmarks.
#include <string>
#include <vector>

#include "background_job.h"
#include "engine/core/status.h"
#include "engine/project/mesh.h"
#include "engine/project/project.h"
#include "engine/suggest/marker_placement.h"

namespace studio {

struct MarkerPlacementResult {
  engine::Status status;
  std::vector<std::string> face_markers; // #markers, the order of placement.uv
  engine::MarkerPlacement placement;
};

class MarkerPlacementJob {
public:
  // Starts placing the project's face markers on `mesh`. All inputs are copied.
  // @param[in] paintable  #F flags of `mesh` (empty = every face)
  // @return false (nothing started) while a placement runs
  bool start(const engine::Project& project, const engine::Mesh& mesh, const std::vector<bool>& paintable);
  bool running() const { return job_.running(); }
  // Fraction done in [0, 1]: 0.1 reading the basis take, 0.4 aligning, 1 done.
  double progress() const { return job_.progress(); }
  // Blocks (on a condition variable) until the placement is done or `seconds` passed. @return true if none runs
  bool wait(double seconds = 1e9) { return job_.wait(seconds); }
  // Moves the finished result out, once. @return false if none is ready
  bool takeResult(MarkerPlacementResult& out) { return job_.takeResult(out); }

private:
  BackgroundJob<MarkerPlacementResult> job_;
};

} // namespace studio
