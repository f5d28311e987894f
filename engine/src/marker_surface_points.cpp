#include "engine/suggest/marker_surface_points.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace engine {
namespace {

// Barycentric coordinates of p in the 2D triangle (a, b, c); false when the triangle is degenerate.
bool barycentric2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const Eigen::Vector2d& c, Eigen::Vector3d& out) {
  const Eigen::Vector2d ab = b - a, ac = c - a, ap = p - a;
  const double det = ab.x() * ac.y() - ab.y() * ac.x();
  if (std::abs(det) < 1e-300) return false;
  const double v = (ap.x() * ac.y() - ap.y() * ac.x()) / det;
  const double w = (ab.x() * ap.y() - ab.y() * ap.x()) / det;
  out = {1.0 - v - w, v, w};
  return true;
}

// The closest point of the 2D segment (a, b) to p, as the parameter along it.
double segmentParameter(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  return length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
}

} // namespace

Status markerSurfacePoints(const Mesh& mesh, const std::vector<bool>& paintable,
                           const std::vector<Eigen::Vector2d>& uvs, std::vector<MarkerSurfacePoint>& out,
                           const Eigen::Matrix3Xd* near) {
  assert((!near || near->cols() == static_cast<Eigen::Index>(uvs.size())) && "one position per marker");
  assert((paintable.empty() || static_cast<int>(paintable.size()) == mesh.faceCount()) && "one flag per triangle");
  out.assign(uvs.size(), MarkerSurfacePoint{});
  std::vector<double> best(uvs.size(), std::numeric_limits<double>::infinity());
  std::vector<double> best_distance(uvs.size(), std::numeric_limits<double>::infinity());
  // the 3D point of a triangle at barycentric weights
  auto point = [&](int f, const Eigen::Vector3d& bary) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
      p += bary[c] * mesh.V.row(mesh.F(f, c)).cast<double>().transpose();
    return p;
  };
  bool any = false;
  // A brute-force scan: markers are few (tens) and this runs once per set-up.
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (!paintable.empty() && !paintable[f]) continue;
    const Eigen::Vector2d a = mesh.UV.row(mesh.FUV(f, 0)).cast<double>().transpose();
    const Eigen::Vector2d b = mesh.UV.row(mesh.FUV(f, 1)).cast<double>().transpose();
    const Eigen::Vector2d c = mesh.UV.row(mesh.FUV(f, 2)).cast<double>().transpose();
    Eigen::Vector3d bary;
    if (!barycentric2d(a, a, b, c, bary)) continue;
    any = true;
    const Eigen::Vector2d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    for (size_t q = 0; q < uvs.size(); ++q) {
      const Eigen::Vector2d& p = uvs[q];
      // distance to the bounding box first: most triangles are far from every marker
      const double box = (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
      if (box > best[q]) continue;
      barycentric2d(p, a, b, c, bary);
      double gap = 0.0;
      if (bary.minCoeff() < 0.0) {
        // outside: the closest point on the three edges
        gap = std::numeric_limits<double>::infinity();
        const Eigen::Vector2d corners[3] = {a, b, c};
        for (int e = 0; e < 3; ++e) {
          const int i = e, j = (e + 1) % 3;
          const double s = segmentParameter(p, corners[i], corners[j]);
          const double d = (corners[i] + s * (corners[j] - corners[i]) - p).norm();
          if (d < gap) {
            gap = d;
            bary.setZero();
            bary[i] = 1.0 - s;
            bary[j] = s;
          }
        }
      }
      if (gap == 0.0 && best[q] == 0.0) {
        // overlapping UV islands: both triangles hold the UV; the marker's own position decides
        if (!near) continue;
        const double d = (point(f, bary) - near->col(static_cast<Eigen::Index>(q))).squaredNorm();
        if (d < best_distance[q]) {
          best_distance[q] = d;
          out[q] = {f, bary, gap};
        }
      } else if (gap < best[q]) {
        best[q] = gap;
        out[q] = {f, bary, gap};
        if (near) best_distance[q] = (point(f, bary) - near->col(static_cast<Eigen::Index>(q))).squaredNorm();
      }
    }
  }
  if (!any) return Status::failure("", "the rig has no paintable triangle with a UV area");
  return Status::success();
}

Eigen::Matrix3Xd atSurfacePoints(const Mesh::RowsX3f& values, const Mesh& mesh,
                                 const std::vector<MarkerSurfacePoint>& points) {
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(points.size()));
  for (size_t q = 0; q < points.size(); ++q) {
    const MarkerSurfacePoint& p = points[q];
    assert(p.face >= 0 && p.face < mesh.faceCount() && "surface point on a triangle of the mesh");
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
      sum += p.barycentric[c] * values.row(mesh.F(p.face, c)).cast<double>().transpose();
    out.col(static_cast<Eigen::Index>(q)) = sum;
  }
  return out;
}

} // namespace engine
