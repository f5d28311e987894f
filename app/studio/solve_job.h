#pragma once
// SolveJob: retargets a whole take on a worker thread (a BackgroundJob): engine::prepareBasisSetup + setRegions with
// the live marker weights, the take stabilized once (engine::frameTargets), then every frame solved from those
// targets (engine::retargetTargets, the weights of engine::retargetTake bit for bit). The UI polls progress() and
// takes the finished weights with takeResult(); the targets come with them for the single-frame re-solves.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "background_job.h"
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

// What the solve worker keeps between runs (only the worker touches it).
struct SolveJobState {
  engine::TakeCache cache;
  std::unique_ptr<engine::RetargetSetup> basis; // prepareBasisSetup() of the last run, reused while only masks change
  std::shared_ptr<const engine::FrameTargets> targets; // of targets_file, stabilized with `basis`
  std::filesystem::path targets_file;
};

class SolveJob {
public:
  SolveJob() = default;
  ~SolveJob() { cancel(); }
  SolveJob(const SolveJob&) = delete;
  SolveJob& operator=(const SolveJob&) = delete;

  // Starts solving take `take_index` of `project`; a running solve is cancelled first (its result is dropped).
  // @param[in] project         copied; the worker never touches the caller's
  // @param[in] take_index      index into project.takes
  // @param[in] marker_weights  #face markers by #regions live m_k(q) (the masks as painted, not as saved); used in
  //                            localized mode (engine::setRegions), so the mask files are not read
  // @param[in] mask_revision   stored in the result
  // @param[in] reuse_setup     keep the previous engine::prepareBasisSetup() result and the take's stabilized targets
  //                            (same project, only the masks changed)
  // @param[in] solved          #shapes by #regions: the shapes each region solves, from the live masks' influence
  //                            (Document::solved_shapes)
  void start(const engine::Project& project, int take_index, const Eigen::MatrixXf& marker_weights,
             const std::vector<std::string>& region_names, const solver::ShapeMask& solved, std::uint64_t mask_revision,
             bool reuse_setup);
  // Solver overrides for the next start() (e.g. {.mode = global} for the side-by-side comparison).
  void setOverrides(const engine::RetargetOverrides& overrides) { overrides_ = overrides; }
  // Stops a running solve (its result, or a finished one not taken yet, is dropped) and waits for the worker.
  void cancel() {
    job_.cancel();
    job_.wait();
  }
  bool running() const { return job_.running(); }
  // How many solves start() has begun (a fast solve may be over before anyone sees it running).
  std::uint64_t started() const { return started_; }
  // Fraction done in [0, 1] of the running solve: stabilizing to 0.1, solving to 1.
  double progress() const { return job_.progress(); }
  // Moves a finished result out (once). @return false if none is ready
  bool takeResult(SolveResult& out) { return job_.takeResult(out); }
  // Blocks (on a condition variable) until the running solve is done or `seconds` passed. @return true if nothing
  // is running any more
  bool wait(double seconds = 1e9) { return job_.wait(seconds); }

private:
  BackgroundJob<SolveResult, SolveJobState> job_;
  engine::RetargetOverrides overrides_; // (UI thread only: copied into each run)
  std::uint64_t started_ = 0;           // (UI thread only)
};

} // namespace studio
