#pragma once
// Marker placement: real markers are not mesh vertices. The basis neutral frame's face markers are aligned to the
// neutral mesh with a similarity transform (landmarks or an automatic start, refined by ICP), then each marker is
// projected to the closest paintable surface point, whose UV becomes the marker's UV.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"

namespace engine {

// A similarity transform y = scale * R * x + t.
struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return scale * (R * x) + t; }
};

// The least-squares similarity (Umeyama) mapping the columns of `from` onto those of `to` (3 by #points each, >= 3
// points, not collinear).
Similarity fitSimilarity(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to);

struct MarkerPlacement {
  Similarity transform;            // markers (mocap units) -> mesh units
  std::vector<Eigen::Vector2d> uv; // #markers: UV of the closest paintable surface point
  std::vector<int> face;           // #markers: the triangle it lies on
  std::vector<double> distance;    // #markers: distance from the aligned marker to the surface (mesh units)
  double rms = 0.0;                // RMS of `distance`
  bool used_landmarks = false;     // false: the automatic start (principal axes) was used
  int iterations = 0;              // ICP iterations
};

// @param[in] mesh        the neutral mesh (positions, UVs, faces)
// @param[in] paintable   #F flags: the triangles markers may land on
// @param[in] markers     3 by #markers: the basis neutral frame's stabilized face markers (>= 3, finite)
// @param[in] landmarks   (marker index, vertex index) pairs; >= 3 to use them, else the automatic start. A marker
//                        index below #markers names a face marker, #markers + h names column h of `head`.
// @param[out] out        the placement
// @param[in] head        3 by #head markers: the basis neutral frame's head markers, in the space of `markers`
//                        (finite). They only help the landmark start; ICP and the UVs use the face markers alone.
// @return ok, or an error (too few markers, no paintable triangles, a landmark index out of range, degenerate
//         landmarks).
Status placeMarkers(const Mesh& mesh, const std::vector<bool>& paintable, const Eigen::Matrix3Xd& markers,
                    const std::vector<std::pair<int, int>>& landmarks, MarkerPlacement& out,
                    const Eigen::Matrix3Xd& head = Eigen::Matrix3Xd());

// The closest point of triangle (a, b, c) to p, as barycentric coordinates (Ericson, Real-Time Collision Detection).
Eigen::Vector3d closestPointBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c);

} // namespace engine
