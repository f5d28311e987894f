#include "engine/solve/retarget_warnings.h"

#include <limits>

namespace engine {

BasisDiagnostics setupDiagnostics(const Project& project, const RetargetSetup& setup) {
  std::vector<BasisFrames> poses;
  for (const auto& name : setup.shape_names) {
    auto it = project.basis_shapes.find(name);
    poses.push_back(it == project.basis_shapes.end() ? BasisFrames::rig() : it->second);
  }
  return basisDiagnostics(setup.S, setup.A, poses);
}

std::vector<std::string> setupWarnings(const Project& project, const RetargetSetup& setup) {
  return basisWarnings(setupDiagnostics(project, setup), setup.shape_names, setup.region_names);
}

Status takeHeadFit(const RetargetSetup& setup, const Take& take, const std::string& file,
                   std::vector<float>& head_rms) {
  TakeBinding binding;
  if (Status s = bindTake(take, file, setup.face_markers, setup.head_markers, binding); !s) return s;
  head_rms.assign(static_cast<size_t>(take.frameCount()), std::numeric_limits<float>::quiet_NaN());
  if (!setup.stabilizer.enabled()) return Status::success();
  Eigen::VectorXd t(3 * setup.markerCount());
  std::vector<std::uint8_t> present(static_cast<size_t>(setup.markerCount()));
  for (int f = 0; f < take.frameCount(); ++f) {
    double rms = 0.0;
    setup.stabilizer.stabilize(take, binding, f, t, present.data(), nullptr, &rms);
    head_rms[static_cast<size_t>(f)] = static_cast<float>(rms);
  }
  return Status::success();
}

std::vector<std::string> takeHeadWarnings(const RetargetSetup& setup, const Take& take, const std::string& file,
                                          const RetargetSummary& summary) {
  if (!setup.stabilizer.enabled()) return {};
  TakeBinding binding;
  if (!bindTake(take, file, setup.face_markers, setup.head_markers, binding)) return {};
  std::vector<std::string> warnings;
  for (const auto& w :
       headFitWarnings(headFitStats(summary.head_rms), headMarkerDistanceChange(take, binding), setup.head_markers))
    warnings.push_back(file + ": " + w);
  return warnings;
}

} // namespace engine
