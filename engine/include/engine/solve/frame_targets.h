#pragma once
// FrameTargets: every frame of a take stabilized once, kept in memory, so the studio solves the whole take from them
// (retargetTargets() in retarget.h, bit for bit what retargetTake() gives) and re-solves or scores any single frame
// (live feedback while painting, per-marker residual heat) without going back to the take. The CLI streams instead
// (retargetTake() stabilizes chunk by chunk), so an hour-long take never holds its targets.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/take.h"
#include "engine/solve/head_stabilizer.h"
#include "engine/solve/retarget.h"

namespace engine {

struct FrameTargets {
  // 3*#face markers by #frames stabilized positions (mm, like RetargetSetup::S), in double: exactly what
  // retargetTake() hands the solver (24 bytes per marker sample, twice the take's own floats). NaN where a marker is
  // missing; all NaN in a frame that could not be stabilized.
  Eigen::MatrixXd T;
  // #face markers by #frames: 1 where the marker is present (the solver's `present` flags); all 0 in a frame that
  // could not be stabilized.
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> present;
  // #frames: how each frame's stabilization went (only `ok` frames are solved).
  std::vector<StabilizeResult> stabilized;
  // #frames head-marker RMS after rigid alignment (mm, NaN where not aligned); empty without head markers.
  std::vector<float> head_rms;

  int frameCount() const { return static_cast<int>(T.cols()); }
  int markerCount() const { return static_cast<int>(T.rows() / 3); }
  // Whether frame `frame` (in [0, frameCount())) was stabilized, so retargetTake() solves it.
  bool solvable(int frame) const { return stabilized[static_cast<size_t>(frame)] == StabilizeResult::ok; }
  // Column `frame` plus the present flags, what BlendSolver::solveFrame takes.
  // @param[in]  frame    in [0, frameCount())
  // @param[out] t        3*#markers (resized)
  // @param[out] present  #markers flags (resized)
  // @return false if the frame was not stabilized (t is then all NaN)
  bool frame(int frame, Eigen::VectorXd& t, std::vector<std::uint8_t>& present) const;
};

// Stabilizes every frame of `take` the way retargetTake() does (same binding, same stabilizer, same checks).
// @param[in]  setup      from prepareRetarget (face/head markers, stabilizer)
// @param[in]  take       the take
// @param[in]  file       the take's file, for messages
// @param[out] out        the targets (incomplete after a failure)
// @param[in]  progress   told the fraction stabilized, from 0 to 1, every 512 frames
// @param[in]  cancelled  asked every 512 frames; true stops with the message "cancelled"
// @return ok, or an error naming the file: the first marker the take lacks entirely, a take without a frame rate
Status frameTargets(const RetargetSetup& setup, const Take& take, const std::string& file, FrameTargets& out,
                    const Progress& progress = {}, const std::function<bool()>& cancelled = {});

} // namespace engine
