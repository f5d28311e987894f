#pragma once
// Private (suggested masks): the paintable surface as a graph, and clustering its vertices into regions that are
// connected along its edges.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/mesh.h"
#include "engine/project/rig.h"

namespace engine::detail {

struct Surface {
  std::vector<int> ids;                     // paintable vertices, ascending
  std::vector<std::vector<int>> neighbours; // #V: edge neighbours along paintable triangles
};

Surface paintableSurface(const Rig& rig, const VertexMaskSampling& sampling);

// k-means on the rows of X: k-means++ seeding from fixed seeds, the restart with the lowest inertia. Deterministic.
std::vector<int> kMeans(const Eigen::MatrixXf& X, int k);

// Clusters the moved members by their profiles (rows of `profile`, one per member) plus `compactness` times their
// position over the members' RMS radius; then the unmoved members take the cluster nearest along the edges, each
// cluster keeps its largest connected piece and the other pieces join their neighbours.
// @return #V labels in [0, clusters) for the members, -1 elsewhere; `status` fails when fewer members move than
//         there are clusters
std::vector<int> clusterMembers(const std::vector<int>& members, const Eigen::MatrixXf& profile,
                                const std::vector<uint8_t>& moved, int clusters, double compactness,
                                const Surface& surface, const Mesh::RowsX3f& V, Status& status);

} // namespace engine::detail
