#pragma once
// The benchmarks' marker layout on the sample head: its 43 face markers plus skin vertices spread over the face up to
// `face_count`, and its 4 head markers (retarget_bench and basis_bench use the same 85 + 4).
#include <map>
#include <string>
#include <vector>

#include "engine/sample/sample_head.h"
#include "engine/sample/sample_markers.h"
#include "engine/sample/synthetic_take.h"

namespace bench {

struct BenchMarkers {
  std::vector<engine::SyntheticMarker> face, head;
  std::map<std::string, Eigen::Vector2d> uv; // face marker -> UV
  std::vector<engine::SyntheticMarker> all() const {
    std::vector<engine::SyntheticMarker> markers = face;
    markers.insert(markers.end(), head.begin(), head.end());
    return markers;
  }
};

inline BenchMarkers benchMarkers(const engine::SampleHead& sample, int face_count) {
  BenchMarkers out;
  std::vector<bool> used(sample.neutral.vertexCount(), false);
  for (const auto& m : engine::sampleMarkerVertices(sample)) {
    (m.rigid ? out.head : out.face).push_back({m.name, m.vertex});
    if (!m.rigid) out.uv[m.name] = m.uv.cast<double>();
    used[m.vertex] = true;
  }
  // every 53rd M_Face triangle's first corner inside the central face, named X<index>
  const engine::Mesh& mesh = sample.neutral;
  for (int f = 0; f < mesh.faceCount() && static_cast<int>(out.face.size()) < face_count; f += 53) {
    const int v = mesh.F(f, 0);
    const Eigen::Vector2f t = mesh.UV.row(mesh.FUV(f, 0)).transpose();
    if (mesh.face_material[f] != 0 || used[v] || t.x() < 0.3f || t.x() > 0.7f || t.y() < 0.2f || t.y() > 0.8f) continue;
    used[v] = true;
    const std::string name = "X" + std::to_string(out.face.size());
    out.face.push_back({name, v});
    out.uv[name] = t.cast<double>();
  }
  return out;
}

} // namespace bench
