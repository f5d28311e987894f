#include "engine/project/surface_uv.h"

#include <cassert>

namespace engine {

std::optional<Eigen::Vector2f> surfaceUv(const Mesh& mesh, const std::vector<bool>& paintable_faces,
                                         const RayHit& hit) {
  if (!hit.hit()) return std::nullopt;
  assert(hit.face < mesh.faceCount() && "the hit is on another mesh");
  if (!paintable_faces.empty() && !paintable_faces[static_cast<size_t>(hit.face)]) return std::nullopt;
  Eigen::Vector2f uv = Eigen::Vector2f::Zero();
  for (int c = 0; c < 3; ++c)
    uv += hit.barycentric[c] * mesh.UV.row(mesh.FUV(hit.face, c)).transpose();
  return uv;
}

} // namespace engine
