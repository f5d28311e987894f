// Per-vertex region weights: which UV each vertex samples (paintable vertices: their first paintable corner; the
// others: the nearest paintable vertex in 3D), checked by hand and against brute force, on inline data and on ICT.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/mask/mask_bilinear.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"
#include "shared_data.h"

namespace {

using engine::Mesh;

// Nearest paintable vertex by brute force, ties to the lower index, same distance formula as documented.
std::vector<int> bruteSources(const Mesh& mesh, const std::vector<bool>& paintable) {
  std::vector<int> source(mesh.vertexCount(), -1);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    if (paintable[v]) {
      source[v] = v;
      continue;
    }
    double best_d = 0;
    for (int p = 0; p < mesh.vertexCount(); ++p) {
      if (!paintable[p]) continue;
      const double dx = double(mesh.V(p, 0)) - mesh.V(v, 0), dy = double(mesh.V(p, 1)) - mesh.V(v, 1),
                   dz = double(mesh.V(p, 2)) - mesh.V(v, 2);
      const double d = dx * dx + dy * dy + dz * dz;
      if (source[v] < 0 || d < best_d) {
        source[v] = p;
        best_d = d;
      }
    }
  }
  return source;
}

TEST(VertexMaskSampling, FirstPaintableCornerAndNearestPaintableVertex) {
  // Face 0 (paintable) is the triangle 0 1 2 in the z = 0 plane. Face 1 (paintable) reuses vertex 2 with another
  // UV (a seam): vertex 2 keeps the UV of its first paintable corner, face 0's.
  // Face 2 (not paintable, an "eye") 3 4 5 floats above: 3 is nearest to 0, 4 to 1; 5 is exactly as far from 1 as
  // from 6 -> the lower index, 1. Vertex 7 belongs to no face at all and is nearest to 6.
  Mesh mesh;
  mesh.V.resize(8, 3);
  mesh.V << 0, 0, 0, // 0
      4, 0, 0,       // 1
      0, 4, 0,       // 2
      0.1f, 0, 1,    // 3
      3.9f, 0, 1,    // 4
      6, 0, 0,       // 5: 2 from vertex 1 and from vertex 6
      8, 0, 0,       // 6
      9, 1, 0;       // 7
  mesh.UV.resize(6, 2);
  mesh.UV << 0.1f, 0.1f, 0.9f, 0.1f, 0.1f, 0.9f, 0.5f, 0.5f, 0.7f, 0.3f, 0.2f, 0.8f;
  mesh.F.resize(4, 3);
  mesh.F << 0, 1, 2, 2, 1, 6, 3, 4, 5, 2, 1, 6;
  mesh.FUV.resize(4, 3);
  mesh.FUV << 0, 1, 2, 3, 1, 4, 5, 5, 5, 5, 5, 5;
  const std::vector<bool> paintable_faces = {true, true, false, false};
  const engine::VertexMaskSampling s = engine::vertexMaskSampling(mesh, paintable_faces);
  EXPECT_EQ(s.paintable, (std::vector<bool>{true, true, true, false, false, false, true, false}));
  EXPECT_EQ(s.source, (std::vector<int>{0, 1, 2, 0, 1, 1, 6, 6}));
  EXPECT_EQ(s.source, bruteSources(mesh, s.paintable));
  EXPECT_EQ(s.uv.row(2), Eigen::RowVector2f(0.1f, 0.9f)); // face 0's corner, not face 1's (0.5, 0.5)
  EXPECT_EQ(s.uv.row(6), Eigen::RowVector2f(0.7f, 0.3f));
  EXPECT_EQ(s.uv.row(3), s.uv.row(0));
  EXPECT_EQ(s.uv.row(5), s.uv.row(1));

  // Region weights: two regions split at u = 0.5 on a 4x4 image; vertices at u = 0.1 read region 0, u = 0.9 region 1.
  engine::MaskImage masks(4, 4, 2);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      masks.at(x < 2 ? 0 : 1, x, y) = 1.0f;
  const Eigen::MatrixXf r = engine::vertexRegionWeights(s, masks);
  ASSERT_EQ(r.rows(), 8);
  ASSERT_EQ(r.cols(), 2);
  EXPECT_FLOAT_EQ(r(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(r(1, 1), 1.0f);
  EXPECT_FLOAT_EQ(r(3, 0), 1.0f); // the "eye" vertex next to vertex 0
  EXPECT_FLOAT_EQ(r(5, 1), 1.0f);
  // u = 0.7 lies between texel centres 0.625 (x = 2, region 1) and 0.875: all region 1.
  EXPECT_FLOAT_EQ(r(6, 1), 1.0f);
  for (int v = 0; v < 8; ++v)
    EXPECT_NEAR(r.row(v).sum(), 1.0f, 1e-6f);
  // The bilinear sample itself: matches maskBilinear at the vertex's UV.
  float sample[2];
  engine::maskBilinear(masks, 0.7f, 0.3f, sample);
  EXPECT_FLOAT_EQ(r(6, 0), sample[0]);
}

TEST(VertexMaskSampling, NoPaintableFaceGivesEqualShares) {
  Mesh mesh;
  mesh.V = Mesh::RowsX3f::Random(3, 3);
  mesh.UV = Mesh::RowsX2f::Zero(3, 2);
  mesh.F.resize(1, 3);
  mesh.F << 0, 1, 2;
  mesh.FUV = mesh.F;
  const engine::VertexMaskSampling s = engine::vertexMaskSampling(mesh, {false});
  EXPECT_EQ(s.source, (std::vector<int>{-1, -1, -1}));
  const Eigen::MatrixXf r = engine::vertexRegionWeights(s, engine::MaskImage(2, 2, 4, 1.0f));
  EXPECT_TRUE((r.array() == 0.25f).all());
}

TEST(VertexMaskSampling, NearestMatchesBruteForceOnRandomClouds) {
  for (unsigned seed = 0; seed < 6; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> coord(-10.0f, 10.0f);
    const int n = 300 + static_cast<int>(rng() % 500);
    Mesh mesh;
    mesh.V.resize(n, 3);
    for (int v = 0; v < n; ++v) {
      mesh.V.row(v) << coord(rng), coord(rng), coord(rng);
      if (seed % 3 == 1) mesh.V(v, 2) = 0.0f;                                  // flat cloud
      if (seed % 3 == 2) mesh.V.row(v) = mesh.V.row(v).array().round() * 0.5f; // many exact ties and duplicates
    }
    // A cluster far away from everything (like the eyes or the back of the head): queries outside the grid.
    for (int v = 0; v < n / 10; ++v)
      mesh.V.row(v) << 100 + coord(rng), coord(rng), -50;
    mesh.UV = Mesh::RowsX2f::Zero(1, 2);
    mesh.F.resize(n / 3, 3);
    for (int t = 0; t < n / 3; ++t)
      mesh.F.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
    mesh.FUV = Mesh::RowsX3i::Zero(n / 3, 3);
    std::vector<bool> faces(n / 3);
    for (int t = 0; t < n / 3; ++t)
      faces[t] = t >= n / 30 && rng() % 3 == 0; // far cluster never paintable
    const engine::VertexMaskSampling s = engine::vertexMaskSampling(mesh, faces);
    ASSERT_EQ(s.source, bruteSources(mesh, s.paintable)) << "seed " << seed;
  }
}

TEST(VertexMaskSamplingIct, FaceVerticesSampleTheFaceAndOthersTheirNearestFaceVertex) {
  const auto dir = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(dir / "generic_neutral_mesh.obj");
  engine::Rig rig;
  const engine::Status status = engine::loadRig({dir / "generic_neutral_mesh.obj", {}, {"M_Face"}}, rig);
  ASSERT_TRUE(status.ok()) << status.text();
  const engine::VertexMaskSampling s = engine::vertexMaskSampling(rig.neutral, rig.paintable_faces);
  // README: the face region is vertices 0-9408; M_Face vertices are among them (some border vertices are shared
  // with M_BackHead), and the eyes, teeth and lashes (>= 13294) are not paintable.
  int paintable = 0;
  for (int v = 0; v < rig.vertexCount(); ++v) {
    if (!s.paintable[v]) continue;
    ++paintable;
    EXPECT_LE(v, 9408) << v;
    EXPECT_GE(s.uv(v, 0), 0.0f);
    EXPECT_LE(s.uv(v, 0), 1.0f);
  }
  EXPECT_GT(paintable, 5000);
  for (int v = 13294; v < rig.vertexCount(); ++v)
    EXPECT_FALSE(s.paintable[v]) << v;
  EXPECT_EQ(s.source, bruteSources(rig.neutral, s.paintable));
  // README: u grows with +X on the face tile (the subject's left is on the right of the UV image), so a left-eye
  // vertex (x > 0) samples u > 0.5 and a right-eye vertex u < 0.5. Eyeballs: 21451-23020 (L), 23021-24590 (R).
  EXPECT_GT(rig.neutral.V(22000, 0), 0.0f);
  EXPECT_GT(s.uv(22000, 0), 0.5f);
  EXPECT_LT(s.uv(24000, 0), 0.5f);
}

} // namespace
