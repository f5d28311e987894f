#pragma once
// MeshRayCast: the nearest triangle a ray hits, through a bounding volume hierarchy over the mesh's triangles (fast
// enough to follow the mouse on the ICT head's ~53k triangles: a cast visits a few dozen boxes). The hierarchy is
// built once per topology; refit() moves it to other positions of the same mesh (a blended frame) without rebuilding.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/project/mesh.h"

namespace engine {

// Where a ray meets a triangle.
struct RayHit {
  int face = -1;  // triangle index, -1 = no hit
  float t = 0.0f; // ray parameter: the hit is origin + t * direction
  // Barycentric coordinates of the hit in the triangle, corner by corner with F's row (they sum to 1).
  Eigen::Vector3f barycentric = Eigen::Vector3f(1.0f, 0.0f, 0.0f);

  bool hit() const { return face >= 0; }
};

class MeshRayCast {
public:
  // Builds the hierarchy (median split on the longest axis of the triangle centroids, at most 4 triangles a leaf).
  // @param[in] V  #V by 3 positions
  // @param[in] F  #F by 3 position indices into V, each in [0, #V)
  void build(const Mesh::RowsX3f& V, const Mesh::RowsX3i& F);
  // Moves the boxes to new positions of the same mesh (same #V, same F as build()); the tree shape is kept, so casts
  // stay exact but may visit more boxes when the shape changed a lot.
  // @param[in] V  #V by 3 positions
  void refit(const Mesh::RowsX3f& V);

  // The nearest triangle hit by origin + t * direction with t in (0, t_max]. Both sides of a triangle count (the
  // mouth and eye openings show back faces). Triangles of zero area are never hit.
  // @param[in] origin     ray start, model units
  // @param[in] direction  ray direction, non-zero (need not be unit length; t is in its units)
  // @param[in] t_max      farthest hit accepted
  // @return the hit, or RayHit{} (face -1)
  RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
              float t_max = std::numeric_limits<float>::infinity()) const;

  int faceCount() const { return static_cast<int>(F_.rows()); }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  // Boxes visited by the last cast() (for tests and the benchmark); not thread-safe bookkeeping.
  int lastVisitedNodes() const { return last_visited_; }

private:
  struct Node {
    Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = Eigen::Vector3f::Zero(); // bounding box
    int first = 0; // leaf: first index into order_; inner: index of the right child (left = this + 1)
    int count = 0; // triangles in the leaf; 0 for an inner node
  };

  int buildNode(int begin, int end, const std::vector<Eigen::Vector3f>& centroids);
  void refitNode(int node);

  Mesh::RowsX3f V_;
  Mesh::RowsX3i F_;
  std::vector<Node> nodes_;
  std::vector<int> order_; // triangle indices, grouped by leaf
  mutable int last_visited_ = 0;
};

} // namespace engine
