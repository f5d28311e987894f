// writeObjMesh: exact text for a tiny mesh (the OBJ format is the oracle), bit-exact round trips of the sample head
// through tinyobjloader and readObjMesh(), positions overrides, and rejection of meshes OBJ cannot hold.
#include <gtest/gtest.h>

#include <tiny_obj_loader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include "engine/io/obj_mesh_reader.h"
#include "engine/io/obj_mesh_writer.h"
#include "test_sample_head_support.h"

namespace {

namespace fs = std::filesystem;
using engine::Mesh;

class ObjMeshWriter : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("mocapblend_objw_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

// Two triangles sharing an edge, with a UV seam on one corner and two materials:
//   3 ---- 2
//   | \  B |      A = (0, 1, 3) in "skin", B = (1, 2, 3) in "eyes"; vertex 3 has two UVs (3 and 4).
//   |  A \ |
//   0 ---- 1
Mesh tinyMesh() {
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.125f;
  m.UV.resize(5, 2);
  m.UV << 0, 0, 1, 0, 1, 1, 0, 1, 0.5f, 1;
  m.F.resize(2, 3);
  m.F << 0, 1, 3, 1, 2, 3;
  m.FUV.resize(2, 3);
  m.FUV << 0, 1, 3, 1, 2, 4;
  m.face_material = {0, 1};
  m.materials = {"skin", "eyes"};
  return m;
}

TEST_F(ObjMeshWriter, WritesTheExpectedText) {
  const fs::path path = dir_ / "tiny.obj";
  ASSERT_TRUE(engine::writeObjMesh(path, tinyMesh(), nullptr, "tiny.mtl").ok());
  const std::string expected = "# mocapblend: 4 vertices, 5 texture coordinates, 2 triangles\n"
                               "mtllib tiny.mtl\n"
                               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.125\n"
                               "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 1\n"
                               "usemtl skin\nf 1/1 2/2 4/4\n"
                               "usemtl eyes\nf 2/2 3/3 4/5\n";
  EXPECT_EQ(slurp(path), expected);
  // No materials: no usemtl lines, no mtllib.
  Mesh plain = tinyMesh();
  plain.face_material.clear();
  plain.materials.clear();
  ASSERT_TRUE(engine::writeObjMesh(path, plain).ok());
  EXPECT_EQ(slurp(path).find("usemtl"), std::string::npos);
  EXPECT_EQ(slurp(path).find("mtllib"), std::string::npos);
}

TEST_F(ObjMeshWriter, FloatsSurviveTheRoundTripBitForBit) {
  // Values that need all 9 significant digits, tiny and large magnitudes, negative zero.
  Mesh m = tinyMesh();
  m.V << 0.1f, -1.0f / 3.0f, 123456.789f, std::nextafter(1.0f, 2.0f), 1e-30f, -0.0f, 3.14159274f, 2.71828175f, -7.0e-8f,
      16777217.0f, std::numeric_limits<float>::min(), 9.99999944e-11f;
  m.UV(2, 0) = std::nextafter(0.5f, 0.0f);
  const fs::path path = dir_ / "floats.obj";
  ASSERT_TRUE(engine::writeObjMesh(path, m).ok());
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  ASSERT_TRUE(tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.string().c_str(), nullptr, false))
      << err;
  ASSERT_EQ(attrib.vertices.size(), 12u);
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(attrib.vertices[3 * v + k], m.V(v, k)) << v << "," << k;
    }
  EXPECT_EQ(attrib.texcoords[2 * 2], m.UV(2, 0));
}

TEST_F(ObjMeshWriter, SampleHeadRoundTripsThroughTinyObjLoader) {
  const engine::SampleHead& head = sample_test::sampleHead();
  const Mesh& mesh = head.neutral;
  const fs::path path = dir_ / "head.obj";
  ASSERT_TRUE(engine::writeObjMesh(path, mesh, nullptr, "head.mtl").ok());
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // The MTL file does not exist: tinyobjloader warns, and names the materials -1; the usemtl runs are checked
  // below with readObjMesh().
  ASSERT_TRUE(tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.string().c_str(), nullptr, false))
      << err;
  ASSERT_EQ(attrib.vertices.size(), static_cast<size_t>(3 * mesh.vertexCount()));
  ASSERT_EQ(attrib.texcoords.size(), static_cast<size_t>(2 * mesh.UV.rows()));
  for (int v = 0; v < mesh.vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(attrib.vertices[3 * v + k], mesh.V(v, k)) << "vertex " << v;
    }
  for (int t = 0; t < mesh.UV.rows(); ++t)
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(attrib.texcoords[2 * t + k], mesh.UV(t, k)) << "uv " << t;
    }
  size_t faces = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++faces) {
      ASSERT_EQ(shape.mesh.num_face_vertices[f], 3);
      for (int c = 0; c < 3; ++c) {
        const tinyobj::index_t& index = shape.mesh.indices[3 * f + c];
        ASSERT_EQ(index.vertex_index, mesh.F(static_cast<int>(faces), c)) << "face " << faces;
        ASSERT_EQ(index.texcoord_index, mesh.FUV(static_cast<int>(faces), c)) << "face " << faces;
      }
    }
  }
  EXPECT_EQ(faces, static_cast<size_t>(mesh.faceCount()));
}

TEST_F(ObjMeshWriter, ShapesRoundTripThroughReadObjMesh) {
  const engine::SampleHead& head = sample_test::sampleHead();
  const Mesh& mesh = head.neutral;
  const Mesh::RowsX3f& jaw = head.shapes[head.shapeIndex("jawOpen")];
  const fs::path path = dir_ / "jawOpen.obj";
  ASSERT_TRUE(engine::writeObjMesh(path, mesh, &jaw).ok());
  Mesh back;
  const engine::Status status = engine::readObjMesh(path, back);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_TRUE(back.V == jaw);
  EXPECT_TRUE(back.UV == mesh.UV);
  EXPECT_TRUE(back.F == mesh.F);
  EXPECT_TRUE(back.FUV == mesh.FUV);
  EXPECT_EQ(back.materials, mesh.materials);
  EXPECT_EQ(back.face_material, mesh.face_material);
  // Writing twice gives the same bytes.
  const fs::path again = dir_ / "again.obj";
  ASSERT_TRUE(engine::writeObjMesh(again, mesh, &jaw).ok());
  EXPECT_EQ(slurp(path), slurp(again));
}

TEST_F(ObjMeshWriter, RejectsWhatObjCannotHoldAndKeepsTheOldFile) {
  const fs::path path = dir_ / "keep.obj";
  ASSERT_TRUE(engine::writeObjMesh(path, tinyMesh()).ok());
  const std::string before = slurp(path);
  auto expectFailure = [&](const Mesh& m, const Mesh::RowsX3f* positions, const std::string& mention) {
    const engine::Status status = engine::writeObjMesh(path, m, positions);
    ASSERT_FALSE(status.ok()) << mention;
    EXPECT_EQ(status.file, path.string());
    EXPECT_NE(status.message.find(mention), std::string::npos) << status.message;
    EXPECT_EQ(slurp(path), before);
  };
  Mesh::RowsX3f three_rows(3, 3);
  three_rows.setZero();
  expectFailure(tinyMesh(), &three_rows, "3 rows");
  Mesh nan = tinyMesh();
  nan.V(2, 1) = std::numeric_limits<float>::quiet_NaN();
  expectFailure(nan, nullptr, "vertex 2");
  Mesh bad_index = tinyMesh();
  bad_index.F(1, 2) = 4;
  expectFailure(bad_index, nullptr, "face 1 corner 2 has position index 4");
  Mesh bad_uv = tinyMesh();
  bad_uv.FUV(0, 1) = -1;
  expectFailure(bad_uv, nullptr, "face 0 corner 1 has UV index -1");
  Mesh spaced = tinyMesh();
  spaced.materials[1] = "two words";
  expectFailure(spaced, nullptr, "two words");
  Mesh unnamed_after_named = tinyMesh();
  unnamed_after_named.face_material = {0, -1};
  expectFailure(unnamed_after_named, nullptr, "face 1 has no material");
  Mesh bad_material = tinyMesh();
  bad_material.face_material = {0, 2};
  expectFailure(bad_material, nullptr, "material index 2");
  // A folder that does not exist.
  EXPECT_FALSE(engine::writeObjMesh(dir_ / "missing" / "x.obj", tinyMesh()).ok());
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

} // namespace
