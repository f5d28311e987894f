#include "engine/suggest/mirror_plane.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "nearest_point_grid.h"

namespace engine {
namespace {

constexpr int kRefineIterations = 12;
constexpr size_t kRefinePoints = 2000;

// Orients the normal so that its largest component is positive (a plane and its flip are the same plane).
MirrorPlane oriented(Eigen::Vector3d normal, double offset) {
  Eigen::Index largest = 0;
  normal.cwiseAbs().maxCoeff(&largest);
  if (normal[largest] < 0) {
    normal = -normal;
    offset = -offset;
  }
  MirrorPlane plane;
  plane.normal = normal;
  plane.offset = offset;
  return plane;
}

// Reflects every vertex and finds its nearest vertex; fills the error measures of `plane`.
void pairUp(const Mesh::RowsX3f& V, const std::vector<int>& ids, const detail::NearestPointGrid& grid, double size,
            MirrorPlane& plane, std::vector<int>& partner) {
  partner.resize(ids.size());
  double squared = 0.0;
  int matched = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d p = V.row(ids[i]).cast<double>().transpose();
    const Eigen::Vector3d r = plane.reflect(p);
    partner[i] = grid.nearest(r.cast<float>());
    const double d = (V.row(partner[i]).cast<double>().transpose() - r).norm();
    squared += d * d;
    if (d <= 0.01 * size) ++matched;
  }
  plane.rms_error = std::sqrt(squared / static_cast<double>(ids.size()));
  plane.matched = static_cast<double>(matched) / static_cast<double>(ids.size());
}

// One closest-point step: the plane bisecting the current pairs. Pairs whose reflection misses by more than twice
// the RMS error (ears, an asymmetric scan) are left out so that they do not tilt the plane.
MirrorPlane bisect(const Mesh::RowsX3f& V, const std::vector<int>& ids, const std::vector<int>& partner,
                   const MirrorPlane& plane) {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  Eigen::Vector3d midpoint = Eigen::Vector3d::Zero();
  int used = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d p = V.row(ids[i]).cast<double>().transpose();
    const Eigen::Vector3d q = V.row(partner[i]).cast<double>().transpose();
    if ((plane.reflect(p) - q).norm() > 2.0 * plane.rms_error + 1e-12) continue;
    Eigen::Vector3d d = p - q;
    if (d.dot(plane.normal) < 0) d = -d;
    direction += d;
    midpoint += 0.5 * (p + q);
    ++used;
  }
  if (used == 0 || direction.norm() <= 1e-12) return plane;
  midpoint /= used;
  const Eigen::Vector3d normal = direction.normalized();
  return oriented(normal, normal.dot(midpoint));
}

} // namespace

MirrorPlane findMirrorPlane(const Mesh::RowsX3f& V, const std::vector<int>& ids) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const int id : ids)
    centroid += V.row(id).cast<double>().transpose();
  centroid /= std::max<size_t>(ids.size(), 1);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const int id : ids) {
    const Eigen::Vector3d d = V.row(id).cast<double>().transpose() - centroid;
    covariance += d * d.transpose();
  }
  const double size = std::sqrt(covariance.trace() / std::max<size_t>(ids.size(), 1));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(covariance);

  std::vector<Eigen::Vector3d> starts = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int a = 0; a < 3; ++a)
    starts.push_back(principal.eigenvectors().col(a));

  // The refinement pairs an evenly spread subset (every n-th vertex, at most kRefinePoints) with all vertices;
  // the chosen plane is then measured on all of them.
  const detail::NearestPointGrid grid(V, ids);
  std::vector<int> subset;
  const size_t stride = std::max<size_t>(1, ids.size() / kRefinePoints);
  for (size_t i = 0; i < ids.size(); i += stride)
    subset.push_back(ids[i]);
  MirrorPlane best = oriented(Eigen::Vector3d::UnitX(), centroid.x());
  best.rms_error = -1.0;
  std::vector<int> partner;
  std::vector<Eigen::Vector3d> tried;
  for (const Eigen::Vector3d& start : starts) {
    // a principal axis within a few degrees of a coordinate axis tried already gives the same plane
    if (std::any_of(tried.begin(), tried.end(),
                    [&](const Eigen::Vector3d& t) { return std::abs(t.dot(start)) > 0.995; }))
      continue;
    tried.push_back(start);
    MirrorPlane plane = oriented(start, start.dot(centroid));
    pairUp(V, subset, grid, size, plane, partner);
    for (int iteration = 0; iteration < kRefineIterations; ++iteration) {
      MirrorPlane next = bisect(V, subset, partner, plane);
      pairUp(V, subset, grid, size, next, partner);
      if (next.rms_error >= plane.rms_error) break;
      plane = next;
    }
    // A plane the vertices mostly lie in (a flat patch) maps them onto themselves: a trivial symmetry, not a face's.
    int on_plane = 0;
    for (const int id : ids)
      if (std::abs(plane.side(V.row(id).cast<double>().transpose())) <= 0.01 * size) ++on_plane;
    if (on_plane * 2 > static_cast<int>(ids.size())) continue;
    if (best.rms_error < 0 || plane.rms_error < best.rms_error) best = plane;
  }
  pairUp(V, ids, grid, size, best, partner); // the error measures over every vertex
  return best;
}

std::vector<int> mirrorPartners(const Mesh::RowsX3f& V, const MirrorPlane& plane, const std::vector<int>& ids,
                                const std::vector<int>& candidates) {
  std::vector<int> partner(ids.size(), -1);
  if (candidates.empty()) return partner;
  const detail::NearestPointGrid grid(V, candidates);
  for (size_t i = 0; i < ids.size(); ++i)
    partner[i] = grid.nearest(plane.reflect(V.row(ids[i]).cast<double>().transpose()).cast<float>());
  return partner;
}

} // namespace engine
