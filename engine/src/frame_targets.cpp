#include "engine/solve/frame_targets.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace engine {
namespace {

constexpr int kReportFrames = 512; // frames between progress reports and cancel checks

} // namespace

bool FrameTargets::frame(int f, Eigen::VectorXd& t, std::vector<std::uint8_t>& flags) const {
  assert(f >= 0 && f < frameCount() && "frame out of range");
  t = T.col(f);
  flags.assign(present.col(f).data(), present.col(f).data() + present.rows());
  return solvable(f);
}

Status frameTargets(const RetargetSetup& setup, const Take& take, const std::string& file, FrameTargets& out,
                    const Progress& progress, const std::function<bool()>& cancelled) {
  // the same checks as retargetTake(), so a take it refuses is refused here with the same message
  TakeBinding binding;
  if (Status s = bindTake(take, file, setup.face_markers, setup.head_markers, binding); !s) return s;
  if (!(take.rate > 0.0)) return Status::failure(file, "the take has no frame rate");
  const int markers = setup.markerCount(), frames = take.frameCount();
  out.T.resize(3 * markers, frames);
  out.present.resize(markers, frames);
  out.stabilized.assign(static_cast<size_t>(frames), StabilizeResult::ok);
  out.head_rms.assign(setup.stabilizer.enabled() ? static_cast<size_t>(frames) : size_t{0}, 0.0f);
  for (int begin = 0; begin < frames; begin += kReportFrames) {
    if (cancelled && cancelled()) return Status::failure(file, "cancelled");
    const int end = std::min(frames, begin + kReportFrames);
    for (int f = begin; f < end; ++f) {
      double head_rms = 0.0;
      const StabilizeResult result =
          setup.stabilizer.stabilize(take, binding, f, out.T.col(f), out.present.col(f).data(), nullptr, &head_rms);
      out.stabilized[static_cast<size_t>(f)] = result;
      if (!out.head_rms.empty()) out.head_rms[static_cast<size_t>(f)] = static_cast<float>(head_rms);
      // a frame that is not solved has no targets (what FrameTargets::frame() promises)
      if (result != StabilizeResult::ok) {
        out.T.col(f).setConstant(std::numeric_limits<double>::quiet_NaN());
        out.present.col(f).setZero();
      }
    }
    if (progress) progress(static_cast<double>(end) / frames);
  }
  return Status::success();
}

} // namespace engine
