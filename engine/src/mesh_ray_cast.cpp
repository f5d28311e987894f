#include "engine/project/mesh_ray_cast.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/Geometry> // cross()

namespace engine {
namespace {

constexpr int kLeafSize = 4;

// Slab test: the entry distance of the ray into the box, or +inf when it misses it (or only before 0 / after t_max).
float boxEntry(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Eigen::Vector3f& origin,
               const Eigen::Vector3f& inv_dir, float t_max) {
  float t0 = 0.0f, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    float n = (lo[a] - origin[a]) * inv_dir[a], f = (hi[a] - origin[a]) * inv_dir[a];
    if (n > f) std::swap(n, f);
    // NaN (0 * inf when the ray lies in a slab plane) must not reject the box: compare so NaN keeps t0/t1.
    t0 = n > t0 ? n : t0;
    t1 = f < t1 ? f : t1;
    if (t0 > t1) return std::numeric_limits<float>::infinity();
  }
  return t0;
}

} // namespace

void MeshRayCast::build(const Mesh::RowsX3f& V, const Mesh::RowsX3i& F) {
  assert((F.size() == 0 || (F.minCoeff() >= 0 && F.maxCoeff() < V.rows())) && "F indexes V");
  V_ = V;
  F_ = F;
  nodes_.clear();
  const int faces = static_cast<int>(F.rows());
  order_.resize(static_cast<size_t>(faces));
  std::vector<Eigen::Vector3f> centroids(static_cast<size_t>(faces));
  for (int f = 0; f < faces; ++f) {
    order_[f] = f;
    centroids[f] = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))).transpose() / 3.0f;
  }
  if (faces == 0) return;
  nodes_.reserve(static_cast<size_t>(2 * faces / kLeafSize + 2));
  buildNode(0, faces, centroids);
  refitNode(0);
}

int MeshRayCast::buildNode(int begin, int end, const std::vector<Eigen::Vector3f>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  // Split at the median centroid along the axis where the centroids spread most: a balanced tree of depth log2(#F).
  Eigen::Vector3f lo = centroids[order_[begin]], hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(centroids[order_[i]]);
    hi = hi.cwiseMax(centroids[order_[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  buildNode(begin, mid, centroids);
  const int right = buildNode(mid, end, centroids);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

void MeshRayCast::refit(const Mesh::RowsX3f& V) {
  assert(V.rows() == V_.rows() && "refit needs the positions of the mesh build() saw");
  V_ = V;
  if (!nodes_.empty()) refitNode(0);
}

void MeshRayCast::refitNode(int index) {
  Node& node = nodes_[index];
  if (node.count > 0) {
    node.lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    node.hi = -node.lo;
    for (int i = node.first; i < node.first + node.count; ++i)
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3f p = V_.row(F_(order_[i], c)).transpose();
        node.lo = node.lo.cwiseMin(p);
        node.hi = node.hi.cwiseMax(p);
      }
    return;
  }
  // Children are stored after their parent, so a recursive post-order pass is enough.
  const int left = index + 1, right = node.first;
  refitNode(left);
  refitNode(right);
  node.lo = nodes_[left].lo.cwiseMin(nodes_[right].lo);
  node.hi = nodes_[left].hi.cwiseMax(nodes_[right].hi);
}

RayHit MeshRayCast::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max) const {
  assert(direction.squaredNorm() > 0.0f && "the ray needs a direction");
  RayHit best;
  last_visited_ = 0;
  if (nodes_.empty()) return best;
  const Eigen::Vector3f inv_dir = direction.cwiseInverse();
  // Finite, so that a missed box (entry +inf) always compares greater.
  float best_t = std::min(t_max, std::numeric_limits<float>::max());
  // Depth-first, nearer child first, skipping boxes that start beyond the best hit so far.
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    ++last_visited_;
    if (boxEntry(node.lo, node.hi, origin, inv_dir, best_t) > best_t) continue;
    if (node.count == 0) {
      const int left = static_cast<int>(&node - nodes_.data()) + 1, right = node.first;
      const float tl = boxEntry(nodes_[left].lo, nodes_[left].hi, origin, inv_dir, best_t);
      const float tr = boxEntry(nodes_[right].lo, nodes_[right].hi, origin, inv_dir, best_t);
      // Push the farther one first so the nearer one is visited next.
      if (tl <= tr) {
        if (tr <= best_t) stack[top++] = right;
        if (tl <= best_t) stack[top++] = left;
      } else {
        if (tl <= best_t) stack[top++] = left;
        if (tr <= best_t) stack[top++] = right;
      }
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      // Moller-Trumbore, two-sided.
      const int f = order_[i];
      const Eigen::Vector3f a = V_.row(F_(f, 0)).transpose(), b = V_.row(F_(f, 1)).transpose(),
                            c = V_.row(F_(f, 2)).transpose();
      const Eigen::Vector3f e1 = b - a, e2 = c - a;
      const Eigen::Vector3f p = direction.cross(e2);
      const float det = e1.dot(p);
      if (std::abs(det) <= 1e-12f * e1.norm() * e2.norm() * direction.norm()) continue; // degenerate or parallel
      const float inv = 1.0f / det;
      const Eigen::Vector3f s = origin - a;
      const float u = s.dot(p) * inv;
      if (u < 0.0f || u > 1.0f) continue;
      const Eigen::Vector3f q = s.cross(e1);
      const float v = direction.dot(q) * inv;
      if (v < 0.0f || u + v > 1.0f) continue;
      const float t = e2.dot(q) * inv;
      if (t <= 0.0f || t >= best_t) continue;
      best_t = t;
      best.face = f;
      best.t = t;
      best.barycentric = Eigen::Vector3f(1.0f - u - v, u, v);
    }
  }
  return best;
}

} // namespace engine
