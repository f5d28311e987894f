#pragma once
// MarkerPlacementJob: the studio's "Place markers" button. On a worker thread it builds the basis neutral frame's
// stabilized face markers (engine::buildBasis, neutral only) and aligns them to the neutral mesh
// (engine::placeMarkers, automatic start refined by ICP), like `mocapblend place-markers` without landmarks.
#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/marker_placement.h"
#include "engine/mesh.h"
#include "engine/project.h"
#include "engine/status.h"

namespace studio {

struct MarkerPlacementResult {
  engine::Status status;
  std::vector<std::string> face_markers; // #markers, the order of placement.uv
  engine::MarkerPlacement placement;
};

class MarkerPlacementJob {
public:
  MarkerPlacementJob() = default;
  ~MarkerPlacementJob() { wait(); }
  MarkerPlacementJob(const MarkerPlacementJob&) = delete;
  MarkerPlacementJob& operator=(const MarkerPlacementJob&) = delete;

  // Starts placing the project's face markers on `mesh`. All inputs are copied.
  // @param[in] paintable  #F flags of `mesh` (empty = every face)
  // @return false (nothing started) while a placement runs
  bool start(const engine::Project& project, const engine::Mesh& mesh, const std::vector<bool>& paintable);
  bool running() const { return running_.load(); }
  // Fraction done in [0, 1]: 0.1 reading the basis take, 0.4 aligning, 1 done.
  double progress() const { return progress_.load(); }
  // Waits for the running placement. @return true if none runs any more
  bool wait(double seconds = 1e9);
  // Moves the finished result out, once. @return false if none is ready
  bool takeResult(MarkerPlacementResult& out);

private:
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<double> progress_{0.0};
  std::mutex mutex_;
  std::optional<MarkerPlacementResult> result_;
};

} // namespace studio
