#pragma once
// Marker surface points: where each face marker sits on the rig's neutral surface, found from its UV. A marker's UV
// names a point of the paintable layout; the triangle that holds that UV gives barycentric weights with which any
// per-vertex quantity (the neutral position, a shape's delta) is read at the marker.
#include <Eigen/Core>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"
#include "engine/project/rig.h"

namespace engine {

struct MarkerSurfacePoint {
  int face = -1;                                          // triangle of the neutral mesh
  Eigen::Vector3d barycentric = Eigen::Vector3d(1, 0, 0); // weights of the triangle's corners, sum 1
  double uv_gap = 0.0; // UV distance from the marker's UV to the triangle (0 when the UV lies inside one)
};

// For each UV, the paintable triangle whose UV image contains it (the closest one in UV when it lies in a gap of the
// layout, as a UV on a seam or just outside the border may). Where UV islands overlap, several triangles contain the
// UV: with `near`, the one whose point is closest to the marker's own position wins, else the first.
// @param[in] mesh       the neutral mesh (UV, F, FUV)
// @param[in] paintable  #F flags (Rig::paintable_faces); empty = every face
// @param[in] uvs        #markers UVs in [0,1]^2
// @param[in] near       optional 3 by #markers: each marker's position in mesh units, to choose among overlapping UVs
// @param[out] out       #markers surface points
// @return ok, or an error when the mesh has no paintable triangle with a non-degenerate UV image.
Status markerSurfacePoints(const Mesh& mesh, const std::vector<bool>& paintable,
                           const std::vector<Eigen::Vector2d>& uvs, std::vector<MarkerSurfacePoint>& out,
                           const Eigen::Matrix3Xd* near = nullptr);

// The per-vertex rows of `values` (#V by 3) interpolated at each surface point: 3 by #points.
Eigen::Matrix3Xd atSurfacePoints(const Mesh::RowsX3f& values, const Mesh& mesh,
                                 const std::vector<MarkerSurfacePoint>& points);

} // namespace engine
