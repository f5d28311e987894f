#pragma once
// FrameTargets: every frame of a take stabilized once, in float, so the studio can re-solve or score any single frame
// (live feedback while painting, per-marker residual heat) without going back to the take.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/take.h"
#include "engine/solve/retarget.h"

namespace engine {

struct FrameTargets {
  // 3*#face markers by #frames stabilized positions (mm, like RetargetSetup::S); NaN where a marker is missing or
  // the whole frame could not be stabilized.
  Eigen::MatrixXf T;
  // #frames: 1 where the frame was stabilized (retargetTake solves it), 0 where it was not.
  std::vector<std::uint8_t> solvable;

  int frameCount() const { return static_cast<int>(T.cols()); }
  int markerCount() const { return static_cast<int>(T.rows() / 3); }
  // Column `frame` as doubles plus the present flags, what BlendSolver::solveFrame takes.
  // @param[in]  frame    in [0, frameCount())
  // @param[out] t        3*#markers (resized)
  // @param[out] present  #markers flags (resized)
  // @return false if the frame was not stabilized (t is then all NaN)
  bool frame(int frame, Eigen::VectorXd& t, std::vector<std::uint8_t>& present) const;
};

// Stabilizes every frame of `take` the way retargetTake() does (same binding, same stabilizer).
// @param[in]  setup  from prepareRetarget (face/head markers, stabilizer)
// @param[in]  take   the take
// @param[in]  file   the take's file, for messages
// @param[out] out    the targets
// @return ok, or the binding error naming the file and the first missing marker
Status frameTargets(const RetargetSetup& setup, const Take& take, const std::string& file, FrameTargets& out);

} // namespace engine
