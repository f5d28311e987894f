// The sample's marker layout: enough face markers in symmetric pairs over every facial area, rigid head markers
// that no blendshape moves, and UVs that match the mesh.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "engine/sample/sample_markers.h"
#include "test_sample_head_support.h"

namespace {

using engine::Mesh;
using engine::SampleHead;
using engine::SampleMarker;
using sample_test::sampleHead;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(SampleMarkers, LayoutCoversTheFaceInSymmetricPairs) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  const std::vector<SampleMarker> markers = engine::sampleMarkerVertices(head);
  int face = 0, rigid = 0;
  std::set<std::string> names;
  std::set<int> vertices;
  for (const SampleMarker& m : markers) {
    ASSERT_TRUE(names.insert(m.name).second) << "duplicate name " << m.name;
    ASSERT_TRUE(vertices.insert(m.vertex).second) << "two markers on vertex " << m.vertex;
    ASSERT_GE(m.vertex, 0);
    ASSERT_LT(m.vertex, head.skin_vertex_count) << m.name << " must sit on the M_Face skin";
    (m.rigid ? rigid : face) += 1;
    // The UV is one of the vertex's UVs.
    bool uv_found = false;
    for (int f = 0; f < mesh.faceCount() && !uv_found; ++f)
      for (int c = 0; c < 3; ++c)
        uv_found = uv_found || (mesh.F(f, c) == m.vertex && mesh.UV.row(mesh.FUV(f, c)) == m.uv.transpose());
    EXPECT_TRUE(uv_found) << m.name;
    const Eigen::Vector3f p = mesh.V.row(m.vertex);
    const std::string suffix = m.name.substr(m.name.size() - 2);
    if (suffix == "_M") {
      EXPECT_EQ(p.x(), 0.0f) << m.name;
      EXPECT_EQ(m.uv.x(), 0.5f) << m.name;
    } else if (suffix == "_L") {
      EXPECT_GT(p.x(), 0.5f) << m.name;
      EXPECT_GT(m.uv.x(), 0.5f) << m.name;
      // Its "_R" partner sits on the mirror vertex.
      const std::string partner = m.name.substr(0, m.name.size() - 2) + "_R";
      bool found = false;
      for (const SampleMarker& r : markers)
        if (r.name == partner) {
          found = true;
          EXPECT_EQ(r.vertex, head.mirror_vertex[m.vertex]) << m.name;
          EXPECT_EQ(r.rigid, m.rigid);
          EXPECT_NEAR(r.uv.x(), 1.0f - m.uv.x(), 1e-6f) << m.name;
          EXPECT_EQ(r.uv.y(), m.uv.y()) << m.name;
        }
      EXPECT_TRUE(found) << "no partner for " << m.name;
    } else {
      ASSERT_EQ(suffix, "_R") << m.name;
    }
  }
  EXPECT_GE(face, 40);
  EXPECT_EQ(rigid, 4);
  // Face markers first, then the rigid ones.
  for (size_t k = 0; k < markers.size(); ++k) {
    EXPECT_EQ(markers[k].rigid, static_cast<int>(k) >= face);
  }
  // Every facial area carries markers.
  for (const char* area : {"Brow", "Lid", "Eye", "Cheek", "Nose", "Lip", "MouthCorner", "Chin", "Jaw"}) {
    int count = 0;
    for (const SampleMarker& m : markers)
      count += startsWith(m.name, area) && !m.rigid;
    EXPECT_GE(count, 2) << area;
  }
}

TEST(SampleMarkers, RigidMarkersAreNeverMovedAndFaceMarkersAre) {
  const SampleHead& head = sampleHead();
  const Mesh::RowsX3f& N = head.neutral.V;
  for (const SampleMarker& m : engine::sampleMarkerVertices(head)) {
    float moved = 0.0f;
    for (size_t k = 0; k < head.shapes.size(); ++k) {
      const float d = (head.shapes[k].row(m.vertex) - N.row(m.vertex)).norm();
      if (m.rigid) {
        EXPECT_EQ(d, 0.0f) << m.name << " moved by " << head.shape_names[k];
      }
      moved = std::max(moved, d);
    }
    for (size_t k = 0; k < head.half_shapes.size(); ++k)
      if (m.rigid) {
        EXPECT_EQ((head.half_shapes[k].row(m.vertex) - N.row(m.vertex)).norm(), 0.0f)
            << m.name << " moved by " << head.half_shape_names[k];
      }
    // A face marker must see at least one shape clearly (half a millimetre), or the solver cannot use it.
    if (!m.rigid) {
      EXPECT_GT(moved, 0.05f) << m.name;
    }
  }
}

TEST(SampleMarkers, SameLayoutAtAnotherResolution) {
  engine::SampleHeadOptions options;
  options.columns = 96;
  options.rings = 64;
  const std::vector<SampleMarker> coarse = engine::sampleMarkerVertices(engine::makeSampleHead(options));
  const std::vector<SampleMarker> fine = engine::sampleMarkerVertices(sampleHead());
  ASSERT_EQ(coarse.size(), fine.size());
  for (size_t k = 0; k < fine.size(); ++k) {
    EXPECT_EQ(coarse[k].name, fine[k].name);
  }
}

} // namespace
