// The sample head's blendshapes: names, sizes, exact mirror symmetry, halves that sum to the full shape, what moves
// and what must not, and that the key shapes do what they say (the jaw opens the mouth, blink closes the eyes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "engine/sample/sample_head.h"
#include "test_sample_head_support.h"

namespace {

using engine::Mesh;
using engine::SampleHead;
using sample_test::faceCross;
using sample_test::frontMaterial;
using sample_test::materialIndex;
using sample_test::sampleHead;

float maxDisplacement(const SampleHead& head, const Mesh::RowsX3f& shape, int begin, int end) {
  float best = 0.0f;
  for (int v = begin; v < end; ++v)
    best = std::max(best, (shape.row(v) - head.neutral.V.row(v)).norm());
  return best;
}

TEST(SampleHeadShapes, NamesAndCounts) {
  const SampleHead& head = sampleHead();
  ASSERT_GE(head.symmetric_shape_count, 12);
  ASSERT_EQ(head.shapes.size(), head.shape_names.size());
  for (const char* name : {"jawOpen", "smile", "blink", "browRaise", "browFrown", "pucker", "cheekPuff", "noseWrinkle",
                           "mouthFrown", "eyeSquint", "lipsFunnel"}) {
    const int k = head.shapeIndex(name);
    ASSERT_GE(k, 0) << name;
    EXPECT_LT(k, head.symmetric_shape_count) << name << " must be one of the symmetric shapes";
  }
  EXPECT_GE(head.shapeIndex("jawLeft"), head.symmetric_shape_count);
  EXPECT_EQ(head.shapeIndex("noSuchShape"), -1);
  // Two halves per symmetric shape, named after it.
  ASSERT_EQ(static_cast<int>(head.half_shapes.size()), 2 * head.symmetric_shape_count);
  ASSERT_EQ(head.half_shape_names.size(), head.half_shapes.size());
  ASSERT_EQ(head.half_shape_source.size(), head.half_shapes.size());
  for (int k = 0; k < head.symmetric_shape_count; ++k) {
    EXPECT_EQ(head.half_shape_names[2 * k], head.shape_names[k] + "_L");
    EXPECT_EQ(head.half_shape_names[2 * k + 1], head.shape_names[k] + "_R");
    EXPECT_EQ(head.half_shape_source[2 * k], k);
    EXPECT_EQ(head.half_shape_source[2 * k + 1], k);
  }
  for (const auto& shape : head.shapes) {
    ASSERT_EQ(shape.rows(), head.neutral.V.rows());
    ASSERT_TRUE(shape.allFinite());
  }
}

TEST(SampleHeadShapes, DisplacementsAreRealistic) {
  const SampleHead& head = sampleHead();
  for (size_t k = 0; k < head.shapes.size(); ++k) {
    const std::string& name = head.shape_names[k];
    const float d = maxDisplacement(head, head.shapes[k], 0, head.neutral.vertexCount());
    if (name == "jawOpen") {
      EXPECT_GT(d, 1.0f) << name;
      EXPECT_LT(d, 2.5f) << name;
    } else {
      // A few millimetres; the eyelids travel up to about a centimetre over the eye.
      EXPECT_GT(d, 0.1f) << name;
      EXPECT_LT(d, 1.5f) << name;
    }
  }
}

TEST(SampleHeadShapes, SymmetricShapesAreExactlyMirrorSymmetric) {
  const SampleHead& head = sampleHead();
  const Mesh::RowsX3f& N = head.neutral.V;
  for (int k = 0; k < head.symmetric_shape_count; ++k) {
    const Mesh::RowsX3f& S = head.shapes[k];
    for (int v = 0; v < N.rows(); ++v) {
      const int m = head.mirror_vertex[v];
      ASSERT_EQ(S(m, 0) - N(m, 0), -(S(v, 0) - N(v, 0))) << head.shape_names[k] << " vertex " << v;
      ASSERT_EQ(S(m, 1) - N(m, 1), S(v, 1) - N(v, 1)) << head.shape_names[k] << " vertex " << v;
      ASSERT_EQ(S(m, 2) - N(m, 2), S(v, 2) - N(v, 2)) << head.shape_names[k] << " vertex " << v;
    }
  }
  // jawLeft and jawRight are asymmetric, and mirror images of each other.
  const int left = head.shapeIndex("jawLeft"), right = head.shapeIndex("jawRight");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  float asymmetry = 0.0f;
  for (int v = 0; v < N.rows(); ++v) {
    const int m = head.mirror_vertex[v];
    const Eigen::Vector3f dl = head.shapes[left].row(v) - N.row(v);
    const Eigen::Vector3f dr = head.shapes[right].row(m) - N.row(m);
    ASSERT_NEAR(dr.x(), -dl.x(), 1e-6f) << "vertex " << v;
    ASSERT_NEAR(dr.y(), dl.y(), 1e-6f) << "vertex " << v;
    ASSERT_NEAR(dr.z(), dl.z(), 1e-6f) << "vertex " << v;
    const Eigen::Vector3f dm = head.shapes[left].row(m) - N.row(m);
    asymmetry = std::max(asymmetry, std::abs(dm.x() + dl.x()));
  }
  EXPECT_GT(asymmetry, 0.5f); // the whole jaw moves toward +X: not a mirror-symmetric shape
}

TEST(SampleHeadShapes, HalvesSumToTheSymmetricShape) {
  const SampleHead& head = sampleHead();
  const Mesh::RowsX3f& N = head.neutral.V;
  for (int k = 0; k < head.symmetric_shape_count; ++k) {
    const Mesh::RowsX3f& S = head.shapes[k];
    const Mesh::RowsX3f& L = head.half_shapes[2 * k];
    const Mesh::RowsX3f& R = head.half_shapes[2 * k + 1];
    float left_moves = 0.0f, right_moves = 0.0f;
    for (int v = 0; v < N.rows(); ++v) {
      const Eigen::Vector3f dl = L.row(v) - N.row(v), dr = R.row(v) - N.row(v), ds = S.row(v) - N.row(v);
      ASSERT_LT((dl + dr - ds).norm(), 1e-5f) << head.shape_names[k] << " vertex " << v;
      // The subject's left half moves only x > -1.5 cm, the right half only x < 1.5 cm.
      if (N(v, 0) <= -1.5f) {
        ASSERT_EQ(dl.norm(), 0.0f) << head.half_shape_names[2 * k] << " vertex " << v;
      }
      if (N(v, 0) >= 1.5f) {
        ASSERT_EQ(dr.norm(), 0.0f) << head.half_shape_names[2 * k + 1] << " vertex " << v;
      }
      // The halves are mirror images of each other.
      const int m = head.mirror_vertex[v];
      const Eigen::Vector3f dr_m = R.row(m) - N.row(m);
      ASSERT_LT((Eigen::Vector3f(-dr_m.x(), dr_m.y(), dr_m.z()) - dl).norm(), 1e-5f) << head.shape_names[k];
      left_moves = std::max(left_moves, dl.norm());
      right_moves = std::max(right_moves, dr.norm());
    }
    EXPECT_GT(left_moves, 0.05f) << head.shape_names[k];
    EXPECT_GT(right_moves, 0.05f) << head.shape_names[k];
  }
}

TEST(SampleHeadShapes, EyeballsNeverMoveAndTheMouthBagOnlyWithTheJaw) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  const int eyes = materialIndex(mesh, "M_Eyes"), mouth = materialIndex(mesh, "M_Mouth");
  std::vector<int> part(mesh.vertexCount(), 0);
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int c = 0; c < 3; ++c)
      part[mesh.F(f, c)] = mesh.face_material[f];
  auto check = [&](const std::string& name, const Mesh::RowsX3f& shape) {
    const bool jaw = name.rfind("jaw", 0) == 0;
    bool bag_moves = false;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
      const bool moved = (shape.row(v) - mesh.V.row(v)).squaredNorm() > 0.0f;
      if (part[v] == eyes) {
        ASSERT_FALSE(moved) << name << " moves eyeball vertex " << v;
      }
      if (part[v] == mouth && !jaw) {
        ASSERT_FALSE(moved) << name << " moves mouth bag vertex " << v;
      }
      bag_moves = bag_moves || (part[v] == mouth && moved);
    }
    if (jaw && name.find("_R") == std::string::npos && name.find("_L") == std::string::npos) {
      EXPECT_TRUE(bag_moves) << name << ": the bag's floor follows the jaw";
    }
  };
  for (size_t k = 0; k < head.shapes.size(); ++k)
    check(head.shape_names[k], head.shapes[k]);
  for (size_t k = 0; k < head.half_shapes.size(); ++k)
    check(head.half_shape_names[k], head.half_shapes[k]);
}

// Counts the M_Face triangles whose normal turns by 90 degrees or more from the neutral in any shape or half shape.
void expectNoTurnedTriangles(const SampleHead& head) {
  const Mesh& mesh = head.neutral;
  const int skin = materialIndex(mesh, "M_Face");
  auto check = [&](const std::string& name, const Mesh::RowsX3f& shape) {
    int turned = 0;
    for (int f = 0; f < mesh.faceCount(); ++f) {
      if (mesh.face_material[f] != skin) continue;
      turned += faceCross(mesh, mesh.V, f).dot(faceCross(mesh, shape, f)) <= 0.0f;
    }
    EXPECT_EQ(turned, 0) << name;
  };
  for (size_t k = 0; k < head.shapes.size(); ++k)
    check(head.shape_names[k], head.shapes[k]);
  for (size_t k = 0; k < head.half_shapes.size(); ++k)
    check(head.half_shape_names[k], head.half_shapes[k]);
}

TEST(SampleHeadShapes, SkinTrianglesDoNotTurnOver) {
  expectNoTurnedTriangles(sampleHead());
}

TEST(SampleHeadShapes, SkinTrianglesDoNotTurnOverAtOtherResolutions) {
  // The bundled sample uses a coarser grid than the default; a finer one must work too.
  for (const auto& [columns, rings] : {std::pair{96, 72}, std::pair{200, 150}}) {
    SCOPED_TRACE(std::to_string(columns) + " x " + std::to_string(rings));
    engine::SampleHeadOptions options;
    options.columns = columns;
    options.rings = rings;
    expectNoTurnedTriangles(engine::makeSampleHead(options));
  }
}

TEST(SampleHeadShapes, JawOpenOpensTheMouth) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  const Mesh::RowsX3f& open = head.shapes[head.shapeIndex("jawOpen")];
  // At rest the front view shows the closed lips; with the jaw open it shows the mouth bag between them.
  ASSERT_EQ(frontMaterial(mesh, mesh.V, 0.0f, -6.9f), materialIndex(mesh, "M_Face"));
  EXPECT_EQ(frontMaterial(mesh, open, 0.0f, -7.4f), materialIndex(mesh, "M_Mouth"));
  // The chin (the most forward midline point below the mouth) goes down by about 1.5-2 cm; the nose tip (the most
  // forward point) does not move.
  int chin = -1, nose = -1;
  for (int v = 0; v < head.skin_vertex_count; ++v) {
    if (head.mirror_vertex[v] != v) continue;
    if (mesh.V(v, 1) < -8.5f && (chin < 0 || mesh.V(v, 2) > mesh.V(chin, 2))) chin = v;
    if (nose < 0 || mesh.V(v, 2) > mesh.V(nose, 2)) nose = v;
  }
  EXPECT_LT(open(chin, 1) - mesh.V(chin, 1), -1.2f);
  EXPECT_GT(open(chin, 1) - mesh.V(chin, 1), -2.5f);
  EXPECT_EQ((open.row(nose) - mesh.V.row(nose)).norm(), 0.0f);
}

TEST(SampleHeadShapes, BlinkClosesTheEyesAndEyeWideKeepsThemOpen) {
  const SampleHead& head = sampleHead();
  const Mesh& mesh = head.neutral;
  const int skin = materialIndex(mesh, "M_Face"), eyes = materialIndex(mesh, "M_Eyes");
  const Mesh::RowsX3f& blink = head.shapes[head.shapeIndex("blink")];
  const Mesh::RowsX3f& blink_left = head.half_shapes[2 * head.shapeIndex("blink")];
  const Mesh::RowsX3f& wide = head.shapes[head.shapeIndex("eyeWide")];
  // Probe a grid over each eye opening: every point that shows the eyeball at rest shows skin after a blink.
  int probes = 0;
  for (float s : {1.0f, -1.0f})
    for (float x = 2.7f; x <= 3.9f; x += 0.2f)
      for (float y = 0.5f; y <= 1.1f; y += 0.15f) {
        if (frontMaterial(mesh, mesh.V, s * x, y) != eyes) continue;
        ++probes;
        EXPECT_EQ(frontMaterial(mesh, blink, s * x, y), skin) << "(" << s * x << ", " << y << ")";
        EXPECT_EQ(frontMaterial(mesh, wide, s * x, y), eyes) << "(" << s * x << ", " << y << ")";
        // blink_L closes only the subject's left eye (+X).
        EXPECT_EQ(frontMaterial(mesh, blink_left, s * x, y), s > 0.0f ? skin : eyes)
            << "(" << s * x << ", " << y << ")";
      }
  EXPECT_GT(probes, 30);
}

} // namespace
