// Rig loading: OBJ reading (triangulation, UVs, materials, errors) and loadRig() on inline data and on the real ICT
// rig in ../shared/data/ict-facekit.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "engine/io/obj_mesh_reader.h"
#include "engine/project/rig.h"
#include "engine/project/vertex_normals.h"
#include "shared_data.h"

#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

// A unit square as one quad (v4 -- v3 on top, v1 -- v2 at the bottom), plus a triangle with another material.
//
//   4 ---- 3
//   |      |      5 (triangle 2 3 5, material B)
//   1 ---- 2
const char* kQuadObj = R"(# test mesh
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0.5
usemtl A
f 1/1 2/2 3/3 4/4
usemtl B
f 2/2 5/5 3/3
)";

std::string replaceLine(const std::string& text, const std::string& from, const std::string& to) {
  std::string out = text;
  const size_t at = out.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) out.replace(at, from.size(), to);
  return out;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ObjMeshReader, TriangulatesQuadsKeepsUvsAndMaterials) {
  TempDir dir;
  engine::Mesh mesh;
  ASSERT_TRUE(engine::readObjMesh(dir.write("quad.obj", kQuadObj), mesh).ok());
  EXPECT_EQ(mesh.vertexCount(), 5);
  EXPECT_EQ(mesh.UV.rows(), 5);
  ASSERT_EQ(mesh.faceCount(), 3);
  // Fan (0, j, j+1) of the quad 0 1 2 3, then the triangle 1 4 2 (0-based).
  EXPECT_EQ(mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.F.row(2), Eigen::RowVector3i(1, 4, 2));
  EXPECT_EQ(mesh.FUV.row(2), Eigen::RowVector3i(1, 4, 2));
  ASSERT_EQ(mesh.materials.size(), 2u);
  EXPECT_EQ(mesh.materials[0], "A");
  EXPECT_EQ(mesh.materials[1], "B");
  EXPECT_EQ(mesh.face_material, (std::vector<int>{0, 0, 1}));
  EXPECT_FLOAT_EQ(mesh.UV(4, 0), 0.5f);
  EXPECT_FLOAT_EQ(mesh.V(4, 0), 2.0f);
}

TEST(ObjMeshReader, PositionAndUvIndicesAreSeparateAndNegativeIndicesResolve) {
  TempDir dir;
  // One triangle whose corners use UVs in a different order, given with relative (negative) indices.
  const fs::path path = dir.write("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 9 9\n"
                                             "f -3/-2 -2/-4 -1/-3\n");
  engine::Mesh mesh;
  ASSERT_TRUE(engine::readObjMesh(path, mesh).ok());
  EXPECT_EQ(mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.FUV.row(0), Eigen::RowVector3i(2, 0, 1));
  EXPECT_EQ(mesh.face_material, std::vector<int>{-1});
}

TEST(ObjMeshReader, MissingUvNamesFileFaceAndLine) {
  TempDir dir;
  const fs::path path = dir.write("nouv.obj", replaceLine(kQuadObj, "f 2/2 5/5 3/3", "f 2/2 5 3/3"));
  engine::Mesh mesh;
  const engine::Status status = engine::readObjMesh(path, mesh);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.file, path.string());
  EXPECT_NE(status.message.find("face 2 corner 2 has no UV"), std::string::npos) << status.text();
  EXPECT_NE(status.message.find("line 15"), std::string::npos) << status.text();
  EXPECT_EQ(mesh.vertexCount(), 0);
}

TEST(ObjMeshReader, RejectsMissingFileGarbageAndBadIndices) {
  TempDir dir;
  engine::Mesh mesh;
  engine::Status s = engine::readObjMesh(dir.path() / "absent.obj", mesh);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("no such file"), std::string::npos) << s.text();

  s = engine::readObjMesh(dir.write("garbage.obj", "this is not\nan OBJ file at all\n"), mesh);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("no vertices"), std::string::npos) << s.text();

  std::string binary = "\x89PNG\r\n\x1a\n";
  binary.push_back('\0');
  binary += "v 1 2 3\n";
  s = engine::readObjMesh(dir.write("binary.obj", binary), mesh);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("binary"), std::string::npos) << s.text();

  s = engine::readObjMesh(dir.write("novert.obj", "v 0 0 0\nv 1 0 0\nvt 0 0\nf 1/1 2/1 3/1\n"), mesh);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("face 1 corner 3 has position index 3, but 2 positions"), std::string::npos) << s.text();

  s = engine::readObjMesh(dir.write("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), mesh);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("no faces"), std::string::npos) << s.text();

  s = engine::readObjMesh(dir.write("line.obj", "v 0 0 0\nv 1 0 0\nvt 0 0\nf 1/1 2/1\n"), mesh);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("face 1 has 2 corners"), std::string::npos) << s.text();
}

TEST(VertexNormals, AreaWeightedAndUnit) {
  // Two triangles sharing vertex 0: a big one in the z=0 plane (normal +z, area 2) and a small one in the x=0 plane
  // (normal +x, area 0.5). Vertex 0's normal is (0.5, 0, 2) normalized.
  engine::Mesh::RowsX3f V(6, 3);
  V << 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 1, 5, 5, 5;
  engine::Mesh::RowsX3i F(2, 3);
  F << 0, 1, 2, 0, 3, 4;
  const engine::Mesh::RowsX3f N = engine::vertexNormals(V, F);
  const Eigen::RowVector3f expected = Eigen::RowVector3f(0.5f, 0.0f, 2.0f).normalized();
  EXPECT_NEAR((N.row(0) - expected).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((N.row(1) - Eigen::RowVector3f(0, 0, 1)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((N.row(3) - Eigen::RowVector3f(1, 0, 0)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((N.row(5) - Eigen::RowVector3f(0, 0, 1)).norm(), 0.0f, 1e-6f); // unused vertex: fallback
}

// [SECTION] loadRig on inline data

struct SmallRig {
  TempDir dir;
  fs::path neutral, up, right;
  SmallRig() {
    neutral = dir.write("neutral.obj", kQuadObj);
    up = dir.write("up.obj", replaceLine(kQuadObj, "v 1 1 0", "v 1 1 0.5"));
    right = dir.write("right.obj", replaceLine(kQuadObj, "v 2 0.5 0", "v 2.25 0.5 0"));
  }
};

TEST(Rig, DeltasAndSummedShapes) {
  SmallRig files;
  engine::RigDescription description{files.neutral, {{"up", {files.up}}, {"both", {files.up, files.right}}}, {}};
  engine::Rig rig;
  const engine::Status s = engine::loadRig(description, rig);
  ASSERT_TRUE(s.ok()) << s.text();
  ASSERT_EQ(rig.shapeCount(), 2);
  EXPECT_EQ(rig.shapes[0].name, "up");
  EXPECT_EQ(rig.shapeIndex("both"), 1);
  EXPECT_EQ(rig.shapeIndex("nope"), -1);
  EXPECT_FLOAT_EQ(rig.shapes[0].delta(2, 2), 0.5f);
  EXPECT_FLOAT_EQ(rig.shapes[0].delta.cwiseAbs().sum(), 0.5f);
  EXPECT_FLOAT_EQ(rig.shapes[1].delta(2, 2), 0.5f);
  EXPECT_FLOAT_EQ(rig.shapes[1].delta(4, 0), 0.25f);
  EXPECT_FLOAT_EQ(rig.shapes[1].delta.cwiseAbs().sum(), 0.75f);
  EXPECT_EQ(rig.paintable_faces, (std::vector<bool>{true, true, true}));
}

TEST(Rig, MaskMaterialsSelectPaintableFaces) {
  SmallRig files;
  engine::Rig rig;
  ASSERT_TRUE(engine::loadRig({files.neutral, {}, {"B"}}, rig).ok());
  EXPECT_EQ(rig.paintable_faces, (std::vector<bool>{false, false, true}));
  const engine::Status s = engine::loadRig({files.neutral, {}, {"A", "Skin"}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.file, files.neutral.string());
  EXPECT_NE(s.message.find("mask material \"Skin\""), std::string::npos) << s.text();
  EXPECT_NE(s.message.find("A, B"), std::string::npos) << s.text();
  EXPECT_EQ(rig.vertexCount(), 0);
}

TEST(Rig, TopologyMismatchesNameFileAndDifference) {
  SmallRig files;
  engine::Rig rig;
  // One vertex fewer.
  const fs::path dropped = files.dir.write("dropped.obj", replaceLine(kQuadObj, "v 2 0.5 0\n", ""));
  engine::Status s = engine::loadRig({files.neutral, {{"a", {files.up}}, {"b", {dropped}}}, {}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.file, dropped.string());
  EXPECT_NE(s.message.find("has 4 vertices, the neutral has 5"), std::string::npos) << s.text();

  // Same vertex count, one face corner changed.
  const fs::path changed = files.dir.write("changed.obj", replaceLine(kQuadObj, "f 2/2 5/5 3/3", "f 2/2 5/5 4/3"));
  s = engine::loadRig({files.neutral, {{"c", {changed}}}, {}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.file, changed.string());
  EXPECT_NE(s.message.find("face 2 (triangle 2, line 15) differs from the neutral's: v/vt 2/2 5/5 4/3 vs 2/2 5/5 3/3"),
            std::string::npos)
      << s.text();

  // A UV index changed only.
  const fs::path uv = files.dir.write("uv.obj", replaceLine(kQuadObj, "f 1/1 2/2 3/3 4/4", "f 1/1 2/2 3/3 4/5"));
  s = engine::loadRig({files.neutral, {{"c", {uv}}}, {}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("face 1 (triangle 1, line 13) differs"), std::string::npos) << s.text();

  // A quad split differently: one more triangle.
  const fs::path split = files.dir.write("split.obj", replaceLine(kQuadObj, "f 2/2 5/5 3/3", "f 2/2 5/5 3/3 1/1"));
  s = engine::loadRig({files.neutral, {{"c", {split}}}, {}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("has 4 triangles, the neutral has 3"), std::string::npos) << s.text();
}

TEST(Rig, RejectsBadDescriptionsAndFiles) {
  SmallRig files;
  engine::Rig rig;
  EXPECT_FALSE(engine::loadRig({files.neutral, {{"", {files.up}}}, {}}, rig).ok());
  engine::Status s = engine::loadRig({files.neutral, {{"a", {files.up}}, {"a", {files.right}}}, {}}, rig);
  EXPECT_NE(s.message.find("like an earlier shape"), std::string::npos) << s.text();
  s = engine::loadRig({files.neutral, {{"a", {}}}, {}}, rig);
  EXPECT_NE(s.message.find("lists no mesh files"), std::string::npos) << s.text();
  const fs::path missing = files.dir.path() / "missing.obj";
  s = engine::loadRig({files.neutral, {{"a", {files.up}}, {"m", {missing}}}, {}}, rig);
  EXPECT_EQ(s.file, missing.string());
  EXPECT_NE(s.message.find("no such file"), std::string::npos) << s.text();
  s = engine::loadRig({missing, {}, {}}, rig);
  EXPECT_EQ(s.file, missing.string());
  // The neutral must have UVs.
  const fs::path no_uv = files.dir.write("nouv.obj", replaceLine(kQuadObj, "f 2/2 5/5 3/3", "f 2 5 3"));
  s = engine::loadRig({no_uv, {}, {}}, rig);
  EXPECT_NE(s.message.find("has no UV"), std::string::npos) << s.text();
  // A shape without UVs differs from the neutral's FUV.
  s = engine::loadRig({files.neutral, {{"a", {no_uv}}}, {}}, rig);
  EXPECT_EQ(s.file, no_uv.string());
  EXPECT_NE(s.message.find("face 2 (triangle 2, line 15) differs from the neutral's: v/vt 2/- 5/- 3/-"),
            std::string::npos)
      << s.text();
}

// [SECTION] The real ICT rig

const char* const kIctShapes[] = {"browDown_L",    "browDown_R",   "browInnerUp_L", "browInnerUp_R", "browOuterUp_L",
                                  "browOuterUp_R", "cheekPuff_L",  "cheekPuff_R",   "cheekSquint_L", "cheekSquint_R",
                                  "noseSneer_L",   "noseSneer_R",  "eyeBlink_L",    "eyeBlink_R",    "eyeSquint_L",
                                  "eyeSquint_R",   "mouthSmile_L", "mouthSmile_R",  "mouthFrown_L",  "mouthFrown_R",
                                  "jawOpen",       "jawLeft",      "jawRight",      "mouthPucker",   "mouthFunnel"};

TEST(RigIct, LoadsNeutralWithReadmeCounts) {
  const fs::path dir = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(dir / "generic_neutral_mesh.obj");
  engine::Mesh mesh;
  const engine::Status s = engine::readObjMesh(dir / "generic_neutral_mesh.obj", mesh);
  ASSERT_TRUE(s.ok()) << s.text();
  // From the data README: 26719 v, 28911 vt, 25836 quads + 548 triangles, 12 materials.
  EXPECT_EQ(mesh.vertexCount(), 26719);
  EXPECT_EQ(mesh.UV.rows(), 28911);
  EXPECT_EQ(mesh.faceCount(), 25836 * 2 + 548);
  ASSERT_EQ(mesh.materials.size(), 12u);
  const std::vector<std::string> materials = {"M_Face",          "M_BackHead", "M_GumsTongue",   "M_Teeth",
                                              "M_ScleraLeft",    "M_IrisLeft", "M_ScleraRight",  "M_IrisRight",
                                              "M_LacrimalFluid", "M_EyeBlend", "M_EyeOcclusion", "M_EyeLashes"};
  std::vector<std::string> sorted_found = mesh.materials, sorted_expected = materials;
  std::sort(sorted_found.begin(), sorted_found.end());
  std::sort(sorted_expected.begin(), sorted_expected.end());
  EXPECT_EQ(sorted_found, sorted_expected);
  // README bounding box: x [-12.42, 12.42], y [-19.31, 14.50], z [-9.23, 13.09] (cm).
  EXPECT_NEAR(mesh.V.col(0).minCoeff(), -12.42f, 0.01f);
  EXPECT_NEAR(mesh.V.col(1).maxCoeff(), 14.50f, 0.01f);
  EXPECT_NEAR(mesh.V.col(2).minCoeff(), -9.23f, 0.01f);
  // README: M_Face is in UV tile u [0,1].
  const int face_material =
      static_cast<int>(std::find(mesh.materials.begin(), mesh.materials.end(), "M_Face") - mesh.materials.begin());
  for (int t = 0; t < mesh.faceCount(); ++t) {
    if (mesh.face_material[t] != face_material) continue;
    for (int c = 0; c < 3; ++c) {
      ASSERT_GE(mesh.UV(mesh.FUV(t, c), 0), 0.0f);
      ASSERT_LE(mesh.UV(mesh.FUV(t, c), 0), 1.0f);
    }
  }
}

TEST(RigIct, LoadsAllShapesAndBuildsSymmetricBlink) {
  const fs::path dir = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(dir / "generic_neutral_mesh.obj");
  engine::RigDescription description;
  description.neutral = dir / "generic_neutral_mesh.obj";
  for (const char* name : kIctShapes)
    description.shapes.push_back({name, {dir / (std::string(name) + ".obj")}});
  description.shapes.push_back({"eyeBlink", {dir / "eyeBlink_L.obj", dir / "eyeBlink_R.obj"}});
  description.mask_materials = {"M_Face"};
  engine::Rig rig;
  const auto start = std::chrono::steady_clock::now();
  const engine::Status s = engine::loadRig(description, rig);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(s.ok()) << s.text();
  std::printf("loadRig: 26 ICT OBJs in %.3f s\n", seconds);
  ASSERT_EQ(rig.shapeCount(), 26);
  EXPECT_EQ(rig.vertexCount(), 26719);

  const engine::Mesh::RowsX3f& left = rig.shapes[rig.shapeIndex("eyeBlink_L")].delta;
  const engine::Mesh::RowsX3f& right = rig.shapes[rig.shapeIndex("eyeBlink_R")].delta;
  const engine::Mesh::RowsX3f& both = rig.shapes[rig.shapeIndex("eyeBlink")].delta;
  EXPECT_LT((both - (left + right)).cwiseAbs().maxCoeff(), 1e-5f);
  // README per-shape facts: eyeBlink max |delta| 1.779 cm; 976 face vertices (0-9408) move > 0.01 cm, all at x > 0.
  EXPECT_NEAR(left.rowwise().norm().maxCoeff(), 1.779f, 0.001f);
  int moved = 0, moved_positive_x = 0;
  for (int v = 0; v <= 9408; ++v) {
    if (left.row(v).norm() > 0.01f) {
      ++moved;
      moved_positive_x += rig.neutral.V(v, 0) > 0.0f;
    }
  }
  EXPECT_EQ(moved, 976);
  EXPECT_EQ(moved_positive_x, 976);
  // README: jawOpen has the largest displacement, 4.199 cm.
  const engine::Mesh::RowsX3f& jaw = rig.shapes[rig.shapeIndex("jawOpen")].delta;
  EXPECT_NEAR(jaw.rowwise().norm().maxCoeff(), 4.199f, 0.001f);

  // Only M_Face triangles are paintable, and they all lie in UV tile [0,1].
  int paintable = 0;
  for (int t = 0; t < rig.neutral.faceCount(); ++t) {
    if (!rig.paintable_faces[t]) continue;
    ++paintable;
    EXPECT_EQ(rig.neutral.materials[rig.neutral.face_material[t]], "M_Face");
  }
  EXPECT_GT(paintable, 10000);
  EXPECT_LT(paintable, rig.neutral.faceCount());
}

TEST(RigIct, RealTopologyMismatchesAreReported) {
  const fs::path dir = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(dir / "generic_neutral_mesh.obj");
  TempDir tmp;
  const std::string text = readText(dir / "eyeBlink_L.obj");
  // Drop the last vertex line.
  const size_t last_v = text.rfind("\nv ");
  ASSERT_NE(last_v, std::string::npos);
  const size_t end_v = text.find('\n', last_v + 1);
  const fs::path dropped = tmp.write("dropped.obj", text.substr(0, last_v) + text.substr(end_v));
  // Change the 12th face: swap two of its corners.
  size_t face_at = 0;
  for (int i = 0; i < 12; ++i)
    face_at = text.find("\nf ", face_at + 1);
  const size_t face_end = text.find('\n', face_at + 1);
  std::istringstream corners(text.substr(face_at + 3, face_end - face_at - 3));
  std::string a, b, rest;
  corners >> a >> b;
  std::getline(corners, rest);
  const fs::path changed =
      tmp.write("changed.obj", text.substr(0, face_at) + "\nf " + b + " " + a + rest + text.substr(face_end));
  engine::Rig rig;
  engine::Status s = engine::loadRig({dir / "generic_neutral_mesh.obj", {{"d", {dropped}}}, {"M_Face"}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.file, dropped.string());
  EXPECT_NE(s.message.find("has 26718 vertices, the neutral has 26719"), std::string::npos) << s.text();
  s = engine::loadRig({dir / "generic_neutral_mesh.obj", {{"c", {changed}}}, {"M_Face"}}, rig);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.file, changed.string());
  EXPECT_NE(s.message.find("face 12 ("), std::string::npos) << s.text();
  EXPECT_NE(s.message.find("differs from the neutral's"), std::string::npos) << s.text();
}

} // namespace
