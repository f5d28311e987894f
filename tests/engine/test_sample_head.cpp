// The procedural sample head's neutral mesh: size, parts, orientation, UV layout (range, symmetry, no overlaps),
// exact mirror symmetry, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "engine/sample/sample_head.h"
#include "test_sample_head_support.h"

namespace {

using engine::Mesh;
using engine::SampleHead;
using sample_test::faceCross;
using sample_test::materialIndex;
using sample_test::sampleHead;

TEST(SampleHead, HasTheRequiredPartsAndSize) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  EXPECT_GE(mesh.vertexCount(), 5000);
  EXPECT_LE(mesh.vertexCount(), 20000);
  EXPECT_GE(head.skin_vertex_count, 5000);
  ASSERT_EQ(mesh.materials, (std::vector<std::string>{"M_Face", "M_Eyes", "M_Mouth"}));
  ASSERT_EQ(static_cast<int>(mesh.face_material.size()), mesh.faceCount());
  ASSERT_EQ(mesh.FUV.rows(), mesh.F.rows());
  ASSERT_EQ(static_cast<int>(head.mirror_vertex.size()), mesh.vertexCount());
  // Skin faces use only skin vertices, the other parts only their own.
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int c = 0; c < 3; ++c) {
      const bool skin_vertex = mesh.F(f, c) < head.skin_vertex_count;
      ASSERT_EQ(skin_vertex, mesh.face_material[f] == 0) << "face " << f;
    }
  // Centimetres, Y up: about 23 cm from chin to crown, the neck stub below, centred near the origin.
  const Eigen::Vector3f lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  EXPECT_NEAR(hi.y(), 11.3f, 1.0f);
  EXPECT_NEAR(lo.y(), -17.0f, 1e-3f); // the neck cut
  EXPECT_GT(hi.x() - lo.x(), 13.0f);  // head width with the ears
  EXPECT_LT(hi.x() - lo.x(), 18.0f);
  EXPECT_NEAR(hi.x(), -lo.x(), 1e-6f);
  EXPECT_GT(hi.z(), 9.5f); // the nose tip looks toward +Z
  EXPECT_GT(hi.z() - lo.z(), 18.0f);
  EXPECT_LT(hi.z() - lo.z(), 23.0f);
  // The chin (lowest skin point in front of the throat) is 20-24 cm below the crown.
  float chin = 1e9f;
  for (int v = 0; v < head.skin_vertex_count; ++v)
    if (mesh.V(v, 2) > 6.0f && std::abs(mesh.V(v, 0)) < 1.0f) chin = std::min(chin, mesh.V(v, 1));
  EXPECT_GT(hi.y() - chin, 20.0f);
  EXPECT_LT(hi.y() - chin, 24.0f);
}

TEST(SampleHead, FacesAreNotDegenerate) {
  const Mesh& mesh = sampleHead().neutral;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    ASSERT_GT(faceCross(mesh, mesh.V, f).norm(), 1e-6f) << "face " << f;
    const Eigen::Vector2f a = mesh.UV.row(mesh.FUV(f, 0)), b = mesh.UV.row(mesh.FUV(f, 1)),
                          c = mesh.UV.row(mesh.FUV(f, 2));
    const float uv_area = (b - a).x() * (c - a).y() - (c - a).x() * (b - a).y();
    // Counter-clockwise in UV as in 3D: no flipped or degenerate UV triangles.
    ASSERT_GT(uv_area, 1e-10f) << "face " << f;
  }
}

TEST(SampleHead, OrientationIsConsistentAndOutward) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  // Every directed edge is used once; an edge used in both directions joins two consistently oriented faces.
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int c = 0; c < 3; ++c)
      ++directed[{mesh.F(f, c), mesh.F(f, (c + 1) % 3)}];
  int boundary_neck = 0, boundary_face = 0, boundary_other = 0;
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " is used twice in one direction";
    if (directed.count({edge.second, edge.first})) continue;
    // Boundary edges: only the neck cut and the slits of the mouth and eyes (all skin).
    const Eigen::Vector3f a = mesh.V.row(edge.first), b = mesh.V.row(edge.second);
    if (std::abs(a.y() + 17.0f) < 1e-3f && std::abs(b.y() + 17.0f) < 1e-3f)
      ++boundary_neck;
    else if (edge.first < head.skin_vertex_count && a.z() > 4.0f && b.z() > 4.0f && a.y() > -8.0f && a.y() < 2.5f)
      ++boundary_face;
    else
      ++boundary_other;
  }
  EXPECT_EQ(boundary_other, 0);
  EXPECT_GT(boundary_neck, 32);
  EXPECT_GT(boundary_face, 20);
  // Outward: the face normal points away from the centre of the skin for nearly all skin faces, and away from the
  // centre of each eyeball for every eyeball face.
  const int skin = materialIndex(mesh, "M_Face"), eyes = materialIndex(mesh, "M_Eyes");
  const Eigen::Vector3f centre = mesh.V.topRows(head.skin_vertex_count).colwise().mean();
  int outward = 0, skin_faces = 0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3f n = faceCross(mesh, mesh.V, f);
    const Eigen::Vector3f mid = (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))) / 3.0f;
    if (mesh.face_material[f] == skin) {
      ++skin_faces;
      outward += n.dot(mid - centre) > 0.0f;
    } else if (mesh.face_material[f] == eyes) {
      const Eigen::Vector3f eye_centre(mid.x() > 0.0f ? 3.15f : -3.15f, 0.7f, 5.55f);
      ASSERT_GT(n.dot(mid - eye_centre), 0.0f) << "eyeball face " << f;
    }
  }
  EXPECT_GT(outward, 0.97 * skin_faces) << outward << " of " << skin_faces;
}

TEST(SampleHead, FaceUvsAreInTheUnitSquareAndDoNotOverlap) {
  const Mesh& mesh = sampleHead().neutral;
  const int skin = materialIndex(mesh, "M_Face");
  // Rasterize every M_Face UV triangle at the texel centres of a fine grid, counting strictly interior samples:
  // a texel covered twice means two triangles overlap.
  constexpr int kSize = 2048;
  std::vector<unsigned char> cover(kSize * kSize, 0);
  long covered = 0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (mesh.face_material[f] != skin) continue;
    Eigen::Vector2f p[3];
    for (int c = 0; c < 3; ++c) {
      p[c] = mesh.UV.row(mesh.FUV(f, c)).transpose();
      ASSERT_GE(p[c].x(), 0.0f);
      ASSERT_LE(p[c].x(), 1.0f);
      ASSERT_GE(p[c].y(), 0.0f);
      ASSERT_LE(p[c].y(), 1.0f);
      p[c] *= static_cast<float>(kSize);
    }
    const double area = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[2] - p[0]).x() * (p[1] - p[0]).y();
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({p[0].x(), p[1].x(), p[2].x()}))));
    const int x1 = std::min(kSize - 1, static_cast<int>(std::ceil(std::max({p[0].x(), p[1].x(), p[2].x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({p[0].y(), p[1].y(), p[2].y()}))));
    const int y1 = std::min(kSize - 1, static_cast<int>(std::ceil(std::max({p[0].y(), p[1].y(), p[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double sx = x + 0.5, sy = y + 0.5;
        double w[3];
        for (int c = 0; c < 3; ++c) {
          const Eigen::Vector2f& a = p[(c + 1) % 3];
          const Eigen::Vector2f& b = p[(c + 2) % 3];
          w[c] = ((b.x() - a.x()) * (sy - a.y()) - (sx - a.x()) * (b.y() - a.y())) / area;
        }
        if (w[0] <= 1e-6 || w[1] <= 1e-6 || w[2] <= 1e-6) continue;
        ASSERT_EQ(cover[y * kSize + x], 0) << "UV overlap at texel (" << x << ", " << y << "), face " << f;
        cover[y * kSize + x] = 1;
        ++covered;
      }
  }
  // The layout uses most of the square (the eye openings are the only holes).
  EXPECT_GT(covered, 0.95 * kSize * kSize);
}

TEST(SampleHead, LayoutAndGeometryAreMirrorSymmetric) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  // Positions: the mirror vertex of every vertex is at exactly (-x, y, z).
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const int m = head.mirror_vertex[v];
    ASSERT_GE(m, 0);
    ASSERT_LT(m, mesh.vertexCount());
    ASSERT_EQ(head.mirror_vertex[m], v);
    ASSERT_EQ(mesh.V(m, 0), -mesh.V(v, 0)) << "vertex " << v;
    ASSERT_EQ(mesh.V(m, 1), mesh.V(v, 1)) << "vertex " << v;
    ASSERT_EQ(mesh.V(m, 2), mesh.V(v, 2)) << "vertex " << v;
    if (m == v) {
      ASSERT_EQ(mesh.V(v, 0), 0.0f);
    }
  }
  // UVs: every (vertex, uv) corner of M_Face has a corner at the mirrored vertex with uv (1 - u, v).
  const int skin = materialIndex(mesh, "M_Face");
  std::set<std::pair<int, std::pair<long, long>>> corners;
  auto key = [](float u, float v) { return std::make_pair(std::lround(u * 1e5f), std::lround(v * 1e5f)); };
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (mesh.face_material[f] == skin)
      for (int c = 0; c < 3; ++c)
        corners.insert({mesh.F(f, c), key(mesh.UV(mesh.FUV(f, c), 0), mesh.UV(mesh.FUV(f, c), 1))});
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (mesh.face_material[f] != skin) continue;
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      const float u = mesh.UV(mesh.FUV(f, c), 0), w = mesh.UV(mesh.FUV(f, c), 1);
      ASSERT_TRUE(corners.count({head.mirror_vertex[v], key(1.0f - u, w)}))
          << "vertex " << v << " uv (" << u << ", " << w << ") has no mirrored corner";
      // Subject's left (+X) is u > 0.5.
      if (mesh.V(v, 0) > 1e-3f && u > 0.0f && u < 1.0f) {
        ASSERT_GT(u, 0.5f) << "vertex " << v;
      }
      if (mesh.V(v, 0) < -1e-3f && u > 0.0f && u < 1.0f) {
        ASSERT_LT(u, 0.5f) << "vertex " << v;
      }
    }
  }
}

TEST(SampleHead, LandmarkHeightsAreOrderedInTheLayout) {
  const SampleHead& head = sampleHead();
  // The mouth is below the nose base, which is below the eyes.
  EXPECT_GT(head.mouth_v, 0.1f);
  EXPECT_LT(head.mouth_v, head.nose_base_v);
  EXPECT_LT(head.nose_base_v, head.eye_v);
  EXPECT_LT(head.eye_v, 0.9f);
}

TEST(SampleHead, EyesAreOpenAndTheMouthIsClosedAtRest) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  // Seen from the front, the middle of each eye shows the eyeball; the mouth line shows skin (closed lips).
  EXPECT_EQ(sample_test::frontMaterial(mesh, mesh.V, 3.3f, 0.8f), materialIndex(mesh, "M_Eyes"));
  EXPECT_EQ(sample_test::frontMaterial(mesh, mesh.V, -3.3f, 0.8f), materialIndex(mesh, "M_Eyes"));
  EXPECT_EQ(sample_test::frontMaterial(mesh, mesh.V, 0.0f, -6.6f), materialIndex(mesh, "M_Face"));
  EXPECT_EQ(sample_test::frontMaterial(mesh, mesh.V, 0.0f, 5.0f), materialIndex(mesh, "M_Face"));
}

TEST(SampleHead, IsDeterministic) {
  const SampleHead a = engine::makeSampleHead();
  const SampleHead& b = sampleHead();
  auto same = [](const auto& x, const auto& y) {
    return x.rows() == y.rows() && x.cols() == y.cols() &&
           std::memcmp(x.data(), y.data(), sizeof(*x.data()) * x.size()) == 0;
  };
  EXPECT_TRUE(same(a.neutral.V, b.neutral.V));
  EXPECT_TRUE(same(a.neutral.UV, b.neutral.UV));
  EXPECT_TRUE(same(a.neutral.F, b.neutral.F));
  EXPECT_TRUE(same(a.neutral.FUV, b.neutral.FUV));
  EXPECT_EQ(a.neutral.face_material, b.neutral.face_material);
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (size_t k = 0; k < a.shapes.size(); ++k) {
    EXPECT_TRUE(same(a.shapes[k], b.shapes[k])) << a.shape_names[k];
  }
  ASSERT_EQ(a.half_shapes.size(), b.half_shapes.size());
  for (size_t k = 0; k < a.half_shapes.size(); ++k) {
    EXPECT_TRUE(same(a.half_shapes[k], b.half_shapes[k]));
  }
}

TEST(SampleHead, ResolutionOptionsScaleTheSkin) {
  engine::SampleHeadOptions options;
  options.columns = 96;
  options.rings = 64;
  const SampleHead small = engine::makeSampleHead(options);
  // #skin = rings * columns + the slits' lower copies + the crown pole.
  EXPECT_GT(small.skin_vertex_count, 96 * 64);
  EXPECT_LT(small.skin_vertex_count, 96 * 64 + 60);
  EXPECT_LT(small.neutral.vertexCount(), sampleHead().neutral.vertexCount());
  EXPECT_EQ(small.shape_names, sampleHead().shape_names);
}

} // namespace
