#include "engine/sample/sample_markers.h"

#include <cassert>
#include <limits>

namespace engine {
namespace {

enum class Pick {
  kFront,  // where a ray from the front (toward -Z) through (x, y) first meets the skin
  kNearest // nearest to (x, y, z)
};

struct MarkerSpec {
  const char* place;
  char side; // 'L' (a pair: _L here, _R mirrored) or 'M' (midline)
  Pick pick;
  float x, y, z; // cm; z only for kNearest
  bool rigid;
};

// Targets on the subject's left (x > 0) or the midline, in the head's frame (cm, Y up, face toward +Z).
constexpr MarkerSpec kMarkers[] = {
    {"BrowInner", 'L', Pick::kFront, 1.3f, 2.6f, 0.0f, false},
    {"BrowMid", 'L', Pick::kFront, 2.9f, 3.0f, 0.0f, false},
    {"BrowOuter", 'L', Pick::kFront, 4.5f, 2.6f, 0.0f, false},
    {"Forehead", 'L', Pick::kFront, 2.5f, 5.2f, 0.0f, false},
    {"LidUpper", 'L', Pick::kFront, 3.2f, 1.55f, 0.0f, false},
    {"LidLower", 'L', Pick::kFront, 3.2f, -0.2f, 0.0f, false},
    {"EyeInner", 'L', Pick::kFront, 2.0f, 0.7f, 0.0f, false},
    {"EyeOuter", 'L', Pick::kFront, 4.5f, 0.7f, 0.0f, false},
    {"Cheek", 'L', Pick::kFront, 3.9f, -1.6f, 0.0f, false},
    {"CheekOuter", 'L', Pick::kFront, 5.5f, -1.2f, 0.0f, false},
    {"CheekLower", 'L', Pick::kFront, 4.3f, -4.7f, 0.0f, false},
    {"NoseSide", 'L', Pick::kFront, 1.25f, -3.3f, 0.0f, false},
    {"Nasolabial", 'L', Pick::kFront, 2.5f, -5.0f, 0.0f, false},
    {"LipUpper", 'L', Pick::kFront, 1.2f, -6.35f, 0.0f, false},
    {"LipLower", 'L', Pick::kFront, 1.2f, -7.3f, 0.0f, false},
    {"MouthCorner", 'L', Pick::kFront, 2.3f, -6.85f, 0.0f, false},
    {"ChinSide", 'L', Pick::kFront, 1.9f, -9.3f, 0.0f, false},
    {"Jaw", 'L', Pick::kNearest, 4.9f, -7.0f, 2.5f, false},
    {"JawLower", 'L', Pick::kFront, 3.6f, -9.4f, 0.0f, false},
    {"NoseBridge", 'M', Pick::kFront, 0.0f, 0.8f, 0.0f, false},
    {"NoseTip", 'M', Pick::kFront, 0.0f, -2.9f, 0.0f, false},
    {"LipUpper", 'M', Pick::kFront, 0.0f, -6.3f, 0.0f, false},
    {"LipLower", 'M', Pick::kFront, 0.0f, -7.3f, 0.0f, false},
    {"Chin", 'M', Pick::kFront, 0.0f, -9.7f, 0.0f, false},
    // Rigid head markers, away from every blendshape's reach.
    {"HeadFront", 'M', Pick::kFront, 0.0f, 8.8f, 0.0f, true},
    {"HeadTemple", 'L', Pick::kNearest, 6.8f, 4.5f, 1.0f, true},
    {"HeadTop", 'M', Pick::kNearest, 0.0f, 11.3f, 1.0f, true},
};

} // namespace

std::vector<SampleMarker> sampleMarkerVertices(const SampleHead& head) {
  const Mesh& mesh = head.neutral;
  const int nv = mesh.vertexCount();
  assert(static_cast<int>(head.mirror_vertex.size()) == nv && "head must come from makeSampleHead");
  // Per vertex: one of its UVs (the face markers' vertices have only one).
  std::vector<int> uv_of(nv, -1);
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int c = 0; c < 3; ++c)
      if (uv_of[mesh.F(f, c)] < 0) uv_of[mesh.F(f, c)] = mesh.FUV(f, c);
  // The first surface point (any part) on the ray from (x, y, +inf) toward -Z, and whether it is skin.
  auto frontHit = [&](float x, float y, bool& skin) {
    float best_z = -std::numeric_limits<float>::max();
    skin = false;
    for (int f = 0; f < mesh.faceCount(); ++f) {
      const Eigen::Vector3f a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
      const float area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      if (area == 0.0f) continue;
      const float wb = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / area;
      const float wc = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / area;
      if (wb < 0.0f || wc < 0.0f || wb + wc > 1.0f) continue;
      const float z = a.z() + wb * (b.z() - a.z()) + wc * (c.z() - a.z());
      if (z > best_z) {
        best_z = z;
        skin = mesh.F(f, 0) < head.skin_vertex_count;
      }
    }
    return Eigen::Vector3f(x, y, best_z);
  };
  auto pick = [&](const MarkerSpec& spec) {
    Eigen::Vector3f target(spec.x, spec.y, spec.z);
    if (spec.pick == Pick::kFront) {
      bool skin = false;
      target = frontHit(spec.x, spec.y, skin);
      assert(skin && "a front marker target must be covered by skin");
    }
    // The eligible skin vertex nearest to the target: on the midline for "_M", on the +X side otherwise.
    int best = -1;
    float best_d2 = std::numeric_limits<float>::max();
    for (int v = 0; v < head.skin_vertex_count; ++v) {
      const bool midline = head.mirror_vertex[v] == v;
      if (spec.side == 'M' ? !midline : (midline || mesh.V(v, 0) <= 0.0f)) continue;
      const float d2 = (mesh.V.row(v).transpose() - target).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = v;
      }
    }
    assert(best >= 0 && "every marker target has a candidate vertex");
    return best;
  };
  std::vector<SampleMarker> face, rigid;
  for (const MarkerSpec& spec : kMarkers) {
    std::vector<SampleMarker>& out = spec.rigid ? rigid : face;
    const int v = pick(spec);
    if (spec.side == 'M') {
      out.push_back({std::string(spec.place) + "_M", v, mesh.UV.row(uv_of[v]).transpose(), spec.rigid});
      continue;
    }
    const int r = head.mirror_vertex[v];
    out.push_back({std::string(spec.place) + "_L", v, mesh.UV.row(uv_of[v]).transpose(), spec.rigid});
    out.push_back({std::string(spec.place) + "_R", r, mesh.UV.row(uv_of[r]).transpose(), spec.rigid});
  }
  face.insert(face.end(), rigid.begin(), rigid.end());
  return face;
}

} // namespace engine
