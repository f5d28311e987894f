#pragma once
// Shared helpers for the sample head tests: one head per test binary (it takes a moment to build), and small
// geometric probes that only use the public Mesh.
#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "engine/project/mesh.h"
#include "engine/sample/sample_head.h"

namespace sample_test {

// The default sample head, built once.
inline const engine::SampleHead& sampleHead() {
  static const engine::SampleHead head = engine::makeSampleHead();
  return head;
}

inline int materialIndex(const engine::Mesh& mesh, const std::string& name) {
  for (size_t m = 0; m < mesh.materials.size(); ++m)
    if (mesh.materials[m] == name) return static_cast<int>(m);
  return -1;
}

// Twice the signed area vector of face f with positions V.
inline Eigen::Vector3f faceCross(const engine::Mesh& mesh, const engine::Mesh::RowsX3f& V, int f) {
  const Eigen::Vector3f a = V.row(mesh.F(f, 0)), b = V.row(mesh.F(f, 1)), c = V.row(mesh.F(f, 2));
  return (b - a).cross(c - a);
}

// The material of the first surface a ray from (x, y, +infinity) toward -Z meets, with positions V; -2 when the ray
// meets nothing. This is what an orthographic front view shows at (x, y).
inline int frontMaterial(const engine::Mesh& mesh, const engine::Mesh::RowsX3f& V, float x, float y) {
  float best_z = -std::numeric_limits<float>::max();
  int material = -2;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3f a = V.row(mesh.F(f, 0)), b = V.row(mesh.F(f, 1)), c = V.row(mesh.F(f, 2));
    const float area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (area == 0.0f) continue;
    const float wb = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / area;
    const float wc = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / area;
    if (wb < 0.0f || wc < 0.0f || wb + wc > 1.0f) continue;
    const float z = a.z() + wb * (b.z() - a.z()) + wc * (c.z() - a.z());
    if (z > best_z) {
      best_z = z;
      material = mesh.face_material[f];
    }
  }
  return material;
}

} // namespace sample_test
