#pragma once
// SolveJob: retargets a whole take on a worker thread (engine::prepareBasisSetup + setRegions with the live marker
// weights, then engine::retargetTake) so the UI never waits for it; the UI polls progress() and takes the finished
// weights with takeResult().
#include <Eigen/Core>
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/project.h"
#include "engine/solve/frame_targets.h"
#include "engine/solve/retarget.h"

namespace studio {

// A solved take.
struct SolveResult {
  engine::Status status; // could the solve run at all
  // Rig shapes without a basis pose (Project::shapesWithoutPose): the take is read (rate, frame_count, head_rms) but
  // not solved until each has one; status then says so.
  std::vector<std::string> shapes_without_pose;
  engine::RetargetSummary summary; // how well it ran
  std::filesystem::path take_file;
  double rate = 0.0; // frames per second of the take
  int frame_count = 0;
  int region_count = 0; // #regions of the solve (1 in global mode)
  int shape_count = 0;
  // (#shapes * #regions) by #frames, region-major: row k * #shapes + i = weight of shape i in region k.
  Eigen::MatrixXf weights;
  std::uint64_t mask_revision = 0; // the Document::mask_weights_revision the solve used
  double seconds = 0.0;            // wall time
  // #frames head-marker RMS after rigid alignment (mm, NaN where a frame is not aligned), as engine::takeHeadFit
  // gives it; empty without head markers. Depends on the take and the basis neutral only, so it is there for a take
  // whose shapes are not all posed yet.
  std::vector<float> head_rms;
  // What a single frame needs to be re-solved or scored on the UI thread (live feedback, residual heat): the setup
  // the solve used (basis S, marker weights A, settings) and the take's stabilized targets. Shared, read-only.
  std::shared_ptr<const engine::RetargetSetup> setup;
  std::shared_ptr<const engine::FrameTargets> targets;
};

class SolveJob {
public:
  SolveJob() = default;
  ~SolveJob(); // cancels and joins
  SolveJob(const SolveJob&) = delete;
  SolveJob& operator=(const SolveJob&) = delete;

  // Starts solving take `take_index` of `project`; a running solve is cancelled first.
  // @param[in] project         copied; the worker never touches the caller's
  // @param[in] take_index      index into project.takes
  // @param[in] marker_weights  #face markers by #regions live m_k(q) (the masks as painted, not as saved); used in
  //                            localized mode (engine::setRegions), so the mask files are not read
  // @param[in] mask_revision   stored in the result
  // @param[in] reuse_setup     keep the previous engine::prepareBasisSetup() result (same project, only the masks
  //                            changed)
  // @param[in] solved          #shapes by #regions: the shapes each region solves, from the live masks' influence
  //                            (Document::solved_shapes)
  void start(const engine::Project& project, int take_index, const Eigen::MatrixXf& marker_weights,
             const std::vector<std::string>& region_names, const solver::ShapeMask& solved, std::uint64_t mask_revision,
             bool reuse_setup);
  // Solver overrides for the next start() (e.g. {.mode = global} for the side-by-side comparison).
  void setOverrides(const engine::RetargetOverrides& overrides) { overrides_ = overrides; }
  // Stops a running solve (its result is dropped) and waits for the worker.
  void cancel();
  bool running() const { return running_.load(); }
  // How many solves start() has begun (a fast solve may be over before anyone sees it running).
  std::uint64_t started() const { return started_; }
  // Fraction done in [0, 1] of the running solve.
  double progress() const { return progress_.load(); }
  // Moves a finished result out (once). @return false if none is ready
  bool takeResult(SolveResult& out);
  // Blocks until the running solve is done or `seconds` passed. @return true if nothing is running any more
  bool wait(double seconds);

private:
  void run(engine::Project project, int take_index, Eigen::MatrixXf marker_weights,
           std::vector<std::string> region_names, solver::ShapeMask solved, std::uint64_t mask_revision,
           bool reuse_setup);

  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<double> progress_{0.0};
  std::uint64_t started_ = 0; // (start() runs on the UI thread only)
  std::mutex mutex_;
  std::optional<SolveResult> result_;
  // Worker-only state (the worker is joined before start() touches it).
  engine::TakeCache cache_;
  std::unique_ptr<engine::RetargetSetup> setup_;
  engine::RetargetOverrides overrides_;
  std::shared_ptr<const engine::FrameTargets> targets_; // of targets_file_, valid while setup_ is reused
  std::filesystem::path targets_file_;
};

} // namespace studio
