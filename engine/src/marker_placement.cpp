#include "engine/suggest/marker_placement.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace engine {
namespace {

constexpr int kMaxIcpIterations = 400;

struct SurfaceHit {
  int face = -1;
  Eigen::Vector3d barycentric;
  Eigen::Vector3d point;
  double distance2 = std::numeric_limits<double>::infinity();
};

struct Triangles {
  std::vector<int> faces;               // paintable face indices
  std::vector<Eigen::Vector3d> a, b, c; // corners
  // a uniform grid over the triangles' bounding boxes, for closest-point queries
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double cell = 1.0;
  Eigen::Vector3i dims = Eigen::Vector3i::Ones();
  std::vector<std::vector<int>> cells; // triangle indices per cell

  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    Eigen::Vector3i index;
    for (int d = 0; d < 3; ++d)
      index[d] = std::clamp(static_cast<int>(std::floor((p[d] - origin[d]) / cell)), 0, dims[d] - 1);
    return index;
  }
  const std::vector<int>& at(int x, int y, int z) const {
    return cells[(static_cast<size_t>(z) * dims.y() + y) * dims.x() + x];
  }
};

Triangles paintableTriangles(const Mesh& mesh, const std::vector<bool>& paintable) {
  Triangles tris;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double edge_sum = 0.0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (!paintable[f]) continue;
    tris.faces.push_back(f);
    tris.a.push_back(mesh.V.row(mesh.F(f, 0)).transpose().cast<double>());
    tris.b.push_back(mesh.V.row(mesh.F(f, 1)).transpose().cast<double>());
    tris.c.push_back(mesh.V.row(mesh.F(f, 2)).transpose().cast<double>());
    for (const auto* p : {&tris.a.back(), &tris.b.back(), &tris.c.back()}) {
      lo = lo.cwiseMin(*p);
      hi = hi.cwiseMax(*p);
    }
    edge_sum += (tris.b.back() - tris.a.back()).norm();
  }
  if (tris.faces.empty()) return tris;
  // cells of a few triangle edges: few triangles per cell, few cells per query
  const double edge = edge_sum / static_cast<double>(tris.faces.size());
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(1e-12);
  tris.cell = std::max({4.0 * edge, extent.maxCoeff() / 256.0, 1e-12});
  tris.origin = lo;
  for (int d = 0; d < 3; ++d)
    tris.dims[d] = std::max(1, static_cast<int>(std::ceil(extent[d] / tris.cell)));
  tris.cells.resize(static_cast<size_t>(tris.dims.x()) * tris.dims.y() * tris.dims.z());
  for (size_t i = 0; i < tris.faces.size(); ++i) {
    const Eigen::Vector3d tlo = tris.a[i].cwiseMin(tris.b[i]).cwiseMin(tris.c[i]);
    const Eigen::Vector3d thi = tris.a[i].cwiseMax(tris.b[i]).cwiseMax(tris.c[i]);
    const Eigen::Vector3i c0 = tris.cellOf(tlo), c1 = tris.cellOf(thi);
    for (int z = c0.z(); z <= c1.z(); ++z)
      for (int y = c0.y(); y <= c1.y(); ++y)
        for (int x = c0.x(); x <= c1.x(); ++x)
          tris.cells[(static_cast<size_t>(z) * tris.dims.y() + y) * tris.dims.x() + x].push_back(static_cast<int>(i));
  }
  return tris;
}

// Closest paintable surface point: search shells of grid cells outward from p's cell until no closer triangle can
// lie beyond the shell.
SurfaceHit closestHit(const Triangles& tris, const Eigen::Vector3d& p) {
  SurfaceHit best;
  const Eigen::Vector3i centre = tris.cellOf(p);
  // distance from p to the grid box, so that shells start counting from where p is
  const Eigen::Vector3d box_lo = tris.origin, box_hi = tris.origin + tris.cell * tris.dims.cast<double>();
  const double outside = (p.cwiseMax(box_lo).cwiseMin(box_hi) - p).norm();
  const int max_shell = tris.dims.maxCoeff();
  for (int shell = 0; shell <= max_shell; ++shell) {
    for (int z = centre.z() - shell; z <= centre.z() + shell; ++z) {
      if (z < 0 || z >= tris.dims.z()) continue;
      for (int y = centre.y() - shell; y <= centre.y() + shell; ++y) {
        if (y < 0 || y >= tris.dims.y()) continue;
        for (int x = centre.x() - shell; x <= centre.x() + shell; ++x) {
          if (x < 0 || x >= tris.dims.x()) continue;
          // only the shell's surface: inner cells were visited already
          if (std::max({std::abs(x - centre.x()), std::abs(y - centre.y()), std::abs(z - centre.z())}) != shell)
            continue;
          for (int i : tris.at(x, y, z)) {
            const Eigen::Vector3d bary = closestPointBarycentric(p, tris.a[i], tris.b[i], tris.c[i]);
            const Eigen::Vector3d q = bary[0] * tris.a[i] + bary[1] * tris.b[i] + bary[2] * tris.c[i];
            const double d2 = (p - q).squaredNorm();
            if (d2 < best.distance2 || (d2 == best.distance2 && tris.faces[i] < best.face))
              best = {tris.faces[i], bary, q, d2};
          }
        }
      }
    }
    // every point beyond this shell is at least (shell * cell + distance to the box) away
    const double reach = outside + shell * tris.cell;
    if (best.face >= 0 && best.distance2 <= reach * reach) break;
  }
  return best;
}

Similarity fromMatrix(const Eigen::Matrix4d& m) {
  Similarity s;
  const Eigen::Matrix3d sR = m.topLeftCorner<3, 3>();
  s.scale = std::cbrt(sR.determinant());
  s.R = sR / s.scale;
  s.t = m.topRightCorner<3, 1>();
  return s;
}

Similarity similarity(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst) {
  return fitSimilarity(src, dst);
}

double icp(const Triangles& tris, const Eigen::Matrix3Xd& markers, Similarity& transform, int& iterations) {
  const Eigen::Index n = markers.cols();
  Eigen::Matrix3Xd target(3, n);
  double previous = std::numeric_limits<double>::infinity(), rms = previous;
  for (iterations = 0; iterations < kMaxIcpIterations; ++iterations) {
    double sum = 0.0;
    for (Eigen::Index q = 0; q < n; ++q) {
      const SurfaceHit hit = closestHit(tris, transform.apply(markers.col(q)));
      target.col(q) = hit.point;
      sum += hit.distance2;
    }
    rms = std::sqrt(sum / static_cast<double>(n));
    if (previous - rms <= 1e-7 * rms) break;
    previous = rms;
    transform = similarity(markers, target);
  }
  return rms;
}

} // namespace

Similarity fitSimilarity(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to) {
  return fromMatrix(Eigen::umeyama(from, to, true));
}

Eigen::Vector3d closestPointBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0)) return {1, 0, 0}; // degenerate triangle: its first corner
  const double v = vb / denom, w = vc / denom;
  return {1 - v - w, v, w};
}

Status placeMarkers(const Mesh& mesh, const std::vector<bool>& paintable, const Eigen::Matrix3Xd& markers,
                    const std::vector<std::pair<int, int>>& landmarks, MarkerPlacement& out,
                    const Eigen::Matrix3Xd& head) {
  const Eigen::Index n = markers.cols();
  if (n < 3) return Status::failure("", "marker placement needs at least 3 face markers, got " + std::to_string(n));
  if (!markers.allFinite() || !head.allFinite())
    return Status::failure("", "a basis neutral marker position is not finite");
  const Triangles tris = paintableTriangles(mesh, paintable);
  if (tris.faces.empty()) return Status::failure("", "the mesh has no paintable triangles to place markers on");

  MarkerPlacement result;
  std::vector<Similarity> starts;
  if (landmarks.size() >= 3) {
    Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(landmarks.size())), dst(3, src.cols());
    for (size_t i = 0; i < landmarks.size(); ++i) {
      const auto [marker, vertex] = landmarks[i];
      if (marker < 0 || marker >= n + head.cols())
        return Status::failure("", "landmark " + std::to_string(i) + ": marker index " + std::to_string(marker) +
                                       " is out of range (0.." + std::to_string(n + head.cols() - 1) + ")");
      if (vertex < 0 || vertex >= mesh.vertexCount())
        return Status::failure("", "landmark " + std::to_string(i) + ": vertex " + std::to_string(vertex) +
                                       " is out of range (the mesh has " + std::to_string(mesh.vertexCount()) +
                                       " vertices)");
      src.col(static_cast<Eigen::Index>(i)) = marker < n ? markers.col(marker) : head.col(marker - n);
      dst.col(static_cast<Eigen::Index>(i)) = mesh.V.row(vertex).transpose().cast<double>();
    }
    const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred * centred.transpose());
    if (!(svd.singularValues()[1] > 1e-10 * svd.singularValues()[0]))
      return Status::failure("", "the landmarks are collinear, so they do not fix the rotation");
    starts.push_back(similarity(src, dst));
    result.used_landmarks = true;
  } else {
    // Automatic start: match centroids, RMS radii and principal axes of the markers and of the paintable surface
    // (sampled at triangle centres); try the four proper sign choices and keep the best after ICP.
    Eigen::Matrix3Xd surface(3, static_cast<Eigen::Index>(tris.faces.size()));
    for (size_t i = 0; i < tris.faces.size(); ++i)
      surface.col(static_cast<Eigen::Index>(i)) = (tris.a[i] + tris.b[i] + tris.c[i]) / 3.0;
    auto frame = [](const Eigen::Matrix3Xd& points, Eigen::Vector3d& mean, Eigen::Matrix3d& axes, double& radius) {
      mean = points.rowwise().mean();
      const Eigen::Matrix3Xd centred = points.colwise() - mean;
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred * centred.transpose() / static_cast<double>(points.cols()),
                                            Eigen::ComputeFullU);
      axes = svd.matrixU();
      if (axes.determinant() < 0) axes.col(2) *= -1.0;
      radius = std::sqrt(centred.squaredNorm() / static_cast<double>(points.cols()));
    };
    Eigen::Vector3d mean_m, mean_s;
    Eigen::Matrix3d axes_m, axes_s;
    double radius_m, radius_s;
    frame(markers, mean_m, axes_m, radius_m);
    frame(surface, mean_s, axes_s, radius_s);
    for (int flip = 0; flip < 4; ++flip) {
      Eigen::Matrix3d signs = Eigen::Matrix3d::Identity();
      if (flip & 1) signs(0, 0) = signs(2, 2) = -1;
      if (flip & 2) signs(1, 1) = signs(2, 2) = -signs(2, 2);
      Similarity s;
      s.R = axes_s * signs * axes_m.transpose();
      s.scale = radius_m > 0 ? radius_s / radius_m : 1.0;
      s.t = mean_s - s.scale * s.R * mean_m;
      starts.push_back(s);
    }
    // Mocap and meshes usually share the axes (Y up, the face toward +Z, as ICT and AnimFace do) but not the units
    // or the origin: keep the rotation, pick the power-of-ten unit that makes the markers about as wide as the
    // face, and put the foremost marker (the nose tip) on the foremost surface point.
    int front_m = 0, front_s = 0;
    for (Eigen::Index q = 0; q < n; ++q)
      if (markers(2, q) > markers(2, front_m)) front_m = static_cast<int>(q);
    for (Eigen::Index i = 0; i < surface.cols(); ++i)
      if (surface(2, i) > surface(2, front_s)) front_s = static_cast<int>(i);
    const double width_m = markers.row(0).maxCoeff() - markers.row(0).minCoeff();
    const double width_s = surface.row(0).maxCoeff() - surface.row(0).minCoeff();
    if (width_m > 0.0) {
      Similarity s;
      s.scale = std::pow(10.0, std::round(std::log10(0.7 * width_s / width_m)));
      s.t = surface.col(front_s) - s.scale * markers.col(front_m);
      starts.push_back(s);
    }
  }
  // compare starts by the residual relative to the aligned markers' own size (ICP could otherwise win by shrinking)
  double marker_radius =
      std::sqrt((markers.colwise() - markers.rowwise().mean()).squaredNorm() / static_cast<double>(n));
  if (!(marker_radius > 0.0)) marker_radius = 1.0;
  double best_score = std::numeric_limits<double>::infinity();
  for (Similarity start : starts) {
    int iterations = 0;
    const double rms = icp(tris, markers, start, iterations);
    const double score = rms / (start.scale * marker_radius);
    if (score < best_score) {
      best_score = score;
      result.transform = start;
      result.iterations = iterations;
    }
  }

  // project each aligned marker onto the surface and interpolate the UV there
  double sum = 0.0;
  for (Eigen::Index q = 0; q < n; ++q) {
    const SurfaceHit hit = closestHit(tris, result.transform.apply(markers.col(q)));
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    for (int corner = 0; corner < 3; ++corner)
      uv += hit.barycentric[corner] * mesh.UV.row(mesh.FUV(hit.face, corner)).transpose().cast<double>();
    result.uv.push_back(uv.cwiseMax(0.0).cwiseMin(1.0));
    result.face.push_back(hit.face);
    result.distance.push_back(std::sqrt(hit.distance2));
    sum += hit.distance2;
  }
  result.rms = std::sqrt(sum / static_cast<double>(n));
  out = std::move(result);
  return Status::success();
}

} // namespace engine
