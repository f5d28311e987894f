#include "engine/suggest/rig_marker_poses.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "engine/suggest/marker_surface_points.h"

namespace engine {

Status rigMarkerPoses(const Rig& rig, const std::vector<Eigen::Vector2d>& uvs, const Eigen::VectorXd& neutral,
                      RigMarkerPoses& out) {
  const Eigen::Index markers = static_cast<Eigen::Index>(uvs.size());
  assert(neutral.size() == 3 * markers && "neutral holds every face marker");
  if (markers < 3)
    return Status::failure("",
                           "the rig poses need at least 3 face markers, the project has " + std::to_string(markers));
  if (!neutral.allFinite()) return Status::failure("", "the neutral frame has a missing face marker");
  std::vector<MarkerSurfacePoint> points;
  if (Status s = markerSurfacePoints(rig.neutral, rig.paintable_faces, uvs, points); !s) return s;
  Eigen::Matrix3Xd rest = atSurfacePoints(rig.neutral.V, rig.neutral, points);
  const Eigen::Map<const Eigen::Matrix3Xd> target(neutral.data(), 3, markers);
  // the similarity is undetermined for coincident or collinear points
  const Eigen::Vector3d centre = rest.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(rest.colwise() - centre);
  const Eigen::Vector3d spread = svd.singularValues();
  if (!(spread[1] > 1e-9 * std::max(spread[0], 1e-300)))
    return Status::failure("", "the face markers' surface points are collinear or coincident on the rig");

  RigMarkerPoses poses;
  poses.transform = fitSimilarity(rest, target);
  // where UV islands overlap, a UV names several surface points: take the one nearest the marker itself, then refit
  const Similarity& T = poses.transform;
  const Eigen::Matrix3Xd markers_in_rig = (T.R.transpose() * (target.colwise() - T.t)) / T.scale;
  if (Status s = markerSurfacePoints(rig.neutral, rig.paintable_faces, uvs, points, &markers_in_rig); !s) return s;
  rest = atSurfacePoints(rig.neutral.V, rig.neutral, points);
  poses.transform = fitSimilarity(rest, target);
  double sum = 0.0;
  for (Eigen::Index q = 0; q < markers; ++q) {
    const double d = (poses.transform.apply(rest.col(q)) - target.col(q)).norm();
    sum += d * d;
    poses.fit_max = std::max(poses.fit_max, d);
  }
  poses.fit_rms = std::sqrt(sum / static_cast<double>(markers));
  const Eigen::Matrix3d sR = poses.transform.scale * poses.transform.R;
  poses.D.resize(3 * markers, rig.shapeCount());
  for (int i = 0; i < rig.shapeCount(); ++i) {
    const Eigen::Matrix3Xd delta = sR * atSurfacePoints(rig.shapes[i].delta, rig.neutral, points);
    poses.D.col(i) = Eigen::Map<const Eigen::VectorXd>(delta.data(), 3 * markers);
  }
  out = std::move(poses);
  return Status::success();
}

} // namespace engine
