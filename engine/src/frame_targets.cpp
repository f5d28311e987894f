#include "engine/solve/frame_targets.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace engine {

bool FrameTargets::frame(int f, Eigen::VectorXd& t, std::vector<std::uint8_t>& present) const {
  assert(f >= 0 && f < frameCount() && "frame out of range");
  t = T.col(f).cast<double>();
  const int markers = markerCount();
  present.assign(static_cast<size_t>(markers), 0);
  for (int q = 0; q < markers; ++q)
    present[q] = std::isnan(T(3 * q, f)) ? 0 : 1;
  return solvable[static_cast<size_t>(f)] != 0;
}

Status frameTargets(const RetargetSetup& setup, const Take& take, const std::string& file, FrameTargets& out) {
  TakeBinding binding;
  if (Status s = bindTake(take, file, setup.face_markers, setup.head_markers, binding); !s) return s;
  const int markers = setup.markerCount(), frames = take.frameCount();
  out.T.setConstant(3 * markers, frames, std::numeric_limits<float>::quiet_NaN());
  out.solvable.assign(static_cast<size_t>(frames), 0);
  Eigen::VectorXd t(3 * markers);
  std::vector<std::uint8_t> present(static_cast<size_t>(markers));
  for (int f = 0; f < frames; ++f) {
    if (setup.stabilizer.stabilize(take, binding, f, t, present.data()) != StabilizeResult::ok) continue;
    out.solvable[static_cast<size_t>(f)] = 1;
    for (int q = 0; q < markers; ++q)
      if (present[q]) out.T.block<3, 1>(3 * q, f) = t.segment<3>(3 * q).cast<float>();
  }
  return Status::success();
}

} // namespace engine
