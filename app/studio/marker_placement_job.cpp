#include "marker_placement_job.h"

#include <chrono>
#include <utility>

#include "engine/head_stabilizer.h"
#include "engine/retarget.h"
#include "ui_wake.h"

namespace studio {

bool MarkerPlacementJob::start(const engine::Project& project, const engine::Mesh& mesh,
                               const std::vector<bool>& paintable) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  progress_ = 0.1;
  worker_ = std::thread([this, project, mesh, paintable] {
    MarkerPlacementResult result;
    result.face_markers = project.face_markers;
    engine::TakeCache cache;
    Eigen::MatrixXd S;
    engine::HeadStabilizer stabilizer;
    result.status = engine::buildBasis(project, cache, true, S, stabilizer);
    if (result.status) {
      progress_ = 0.4;
      const Eigen::Matrix3Xd markers = Eigen::Map<const Eigen::Matrix3Xd>(S.data(), 3, S.rows() / 3);
      const std::vector<bool> flags = paintable.empty() ? std::vector<bool>(mesh.faceCount(), true) : paintable;
      result.status = engine::placeMarkers(mesh, flags, markers, {}, result.placement);
      // placeMarkers names no file; the project is what the user acted on.
      if (!result.status) result.status = engine::Status::failure(project.file.string(), result.status.message);
    }
    progress_ = 1.0;
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
    running_ = false;
    wakeUi(); // the loop may sleep in glfwWaitEvents
  });
  return true;
}

bool MarkerPlacementJob::wait(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running_ && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (!running_ && worker_.joinable()) worker_.join();
  return !running_;
}

bool MarkerPlacementJob::takeResult(MarkerPlacementResult& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_) return false;
  out = std::move(*result_);
  result_.reset();
  return true;
}

} // namespace studio
