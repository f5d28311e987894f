#pragma once
// The face's mirror plane, found from the neutral mesh alone: the plane that best maps the mesh onto itself under
// reflection. Suggested masks split left from right along it (mask_suggestion.h).
#include <Eigen/Core>
#include <vector>

#include "engine/project/mesh.h"

namespace engine {

struct MirrorPlane {
  // The plane {p : normal . p = offset}; normal is unit length, its largest component positive (for a rig in the
  // usual Y-up, Z-forward frame it is +X, the performer's left).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double offset = 0.0;
  // How symmetric the mesh is about it: the RMS distance from each reflected vertex to the nearest vertex, in mesh
  // units, and the share of vertices whose reflection lands within 1% of the mesh's size of a vertex.
  double rms_error = 0.0;
  double matched = 0.0;

  // Signed distance of p from the plane: > 0 on the side the normal points to.
  double side(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
  Eigen::Vector3d reflect(const Eigen::Vector3d& p) const { return p - 2.0 * side(p) * normal; }
};

// Finds the mirror plane of the vertices `ids` of V.
//
// Starts from six planes through the centroid (normals along X, Y, Z and the three principal axes) and refines
// each by iterated closest points: reflect every vertex, pair it with the nearest vertex (NearestPointGrid, exact),
// and fit the plane that bisects the pairs (normal along the mean pair difference, offset through the mean pair
// midpoint). Keeps the plane with the lowest RMS error. Deterministic.
// @param[in] V    #V by 3 positions
// @param[in] ids  the vertices to use (the paintable ones), >= 3 distinct valid rows
MirrorPlane findMirrorPlane(const Mesh::RowsX3f& V, const std::vector<int>& ids);

// For each vertex of `ids`, the vertex of `candidates` nearest to its reflection (its mirror partner).
// @return ids.size() entries, vertex indices into V (-1 when `candidates` is empty)
std::vector<int> mirrorPartners(const Mesh::RowsX3f& V, const MirrorPlane& plane, const std::vector<int>& ids,
                                const std::vector<int>& candidates);

} // namespace engine
