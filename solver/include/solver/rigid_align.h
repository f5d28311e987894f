#pragma once
// Rigid alignment (Kabsch): the rotation and translation that best map one marker set onto another.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace solver {

struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity(); // rotation, det(R) = +1
  Eigen::Vector3d t = Eigen::Vector3d::Zero();     // translation
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return R * p + t; }
};

struct RigidAlignResult {
  std::string error;        // empty on success; why the alignment is undetermined otherwise
  RigidTransform transform; // maps `from` onto `to`
  double rms = 0.0;         // root-mean-square distance after alignment, over the points used
  int used = 0;             // points used
  bool ok() const { return error.empty(); }
};

// Finds R (det +1) and t minimizing sum_i || R from_i + t - to_i ||^2 over the points present in both sets (no scale).
// @param[in] from     3 by #points source positions
// @param[in] to       3 by #points target positions, point i corresponding to from's point i
// @param[in] present  #points flags (nonzero = use the point), or nullptr to use every point
// @return the transform, or an error when fewer than 3 points are present, a used point is not finite, or the
//         points are collinear or coincident (then the rotation about their line is undetermined).
RigidAlignResult rigidAlign(const Eigen::Ref<const Eigen::Matrix3Xd>& from,
                            const Eigen::Ref<const Eigen::Matrix3Xd>& to, const std::uint8_t* present = nullptr);

} // namespace solver
