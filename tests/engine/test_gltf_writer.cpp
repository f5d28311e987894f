// glTF export: a tiny rig with a UV seam, a dense, a sparse and an all-zero shape, written as .glb and .gltf and read
// back with tinygltf's loader; its morph-target playback against LocalizedBlend; bad input and failed writes.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "engine/export/gltf_tinygltf.h"
#include "engine/export/gltf_vertex_split.h"
#include "engine/export/gltf_writer.h"
#include "engine/solve/localized_blend.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using engine::Mesh;

//   3-------2 . . . . 2'       five positions, three triangles; the triangle (1, 4, 2) has its own UVs at 1 and 2
//   |     / |  \               (a seam), so positions 1 and 2 become two glTF vertices each: 7 in all.
//   |   /   |    4
//   | /     |  /
//   0-------1 . . . . 1'
engine::RegionRig tinyRig() {
  engine::RegionRig rig;
  Mesh& mesh = rig.rig.neutral;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0, 20, 5, 0; // centimetres
  mesh.UV.resize(7, 2);
  mesh.UV << 0, 0, 0.5f, 0, 0.5f, 1, 0, 1, 0.6f, 0, 1, 0.5f, 0.6f, 1;
  mesh.F.resize(3, 3);
  mesh.F << 0, 1, 2, 0, 2, 3, 1, 4, 2;
  mesh.FUV.resize(3, 3);
  mesh.FUV << 0, 1, 2, 0, 2, 3, 4, 5, 6;
  mesh.face_material.assign(3, -1);
  rig.rig.paintable_faces.assign(3, true);
  auto shape = [&](const char* name, std::initializer_list<float> values) {
    engine::RigShape s{name, Mesh::RowsX3f(5, 3)};
    std::copy(values.begin(), values.end(), s.delta.data());
    rig.rig.shapes.push_back(std::move(s));
  };
  shape("lift", {0, 0, 1, 0, 0, 1, 0, 0, 2, 0, 0, 1, 0, 0, 3}); // moves everything
  shape("pull", {2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}); // moves position 0 only
  shape("rest", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}); // moves nothing
  rig.region_names = {"inner", "outer"};
  rig.region_weights.resize(5, 2);
  rig.region_weights << 1, 0, 1, 0, 0.5f, 0.5f, 1, 0, 0, 1;
  return rig;
}

// Expected targets: region-major, zero ones skipped. inner: lift (positions 0-3: 6 of 7 glTF vertices, dense),
// pull (glTF vertex 0 alone, sparse); outer: lift (positions 2 and 4: 3 of 7 vertices, not under a third: dense).
// pull.outer, rest.inner and rest.outer are zero.
const std::vector<std::string> kTargetNames = {"lift.inner", "pull.inner", "lift.outer"};
const std::vector<int> kTargetRows = {0, 1, 3}; // rows of W: region * 3 + shape

engine::TakeWeights tinyWeights(const engine::RegionRig& rig, int frames) {
  engine::TakeWeights w;
  w.project_file = "/projects/tiny.json";
  w.take_file = "/projects/takes/smile.c3d";
  w.rate = 30.0;
  w.first_frame = 1;
  w.region_names = rig.region_names;
  for (const auto& s : rig.rig.shapes)
    w.shape_names.push_back(s.name);
  w.W.resize(6, frames);
  for (int j = 0; j < frames; ++j)
    for (int r = 0; r < 6; ++r)
      w.W(r, j) = 0.1 * ((r * 7 + j * 3) % 11);
  return w;
}

// The float values of an accessor (dense or sparse, with or without a bufferView), count * components.
std::vector<float> readFloats(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(index));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const size_t n = a.type == TINYGLTF_TYPE_VEC3 ? 3 : a.type == TINYGLTF_TYPE_VEC2 ? 2 : 1;
  std::vector<float> out(a.count * n, 0.0f);
  auto bytes = [&](int view, size_t offset) {
    const tinygltf::BufferView& v = model.bufferViews.at(static_cast<size_t>(view));
    return model.buffers.at(static_cast<size_t>(v.buffer)).data.data() + v.byteOffset + offset;
  };
  if (a.bufferView >= 0) {
    const size_t stride = a.ByteStride(model.bufferViews[static_cast<size_t>(a.bufferView)]);
    for (size_t j = 0; j < a.count; ++j)
      std::memcpy(&out[j * n], bytes(a.bufferView, a.byteOffset + j * stride), n * 4);
  }
  if (a.sparse.isSparse) {
    const unsigned char* indices = bytes(a.sparse.indices.bufferView, static_cast<size_t>(a.sparse.indices.byteOffset));
    const unsigned char* values = bytes(a.sparse.values.bufferView, static_cast<size_t>(a.sparse.values.byteOffset));
    for (int j = 0; j < a.sparse.count; ++j) {
      size_t g = 0;
      if (a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t i16;
        std::memcpy(&i16, indices + 2 * j, 2);
        g = i16;
      } else {
        std::uint32_t i32;
        std::memcpy(&i32, indices + 4 * j, 4);
        g = i32;
      }
      std::memcpy(&out[g * n], values + static_cast<size_t>(j) * n * 4, n * 4);
    }
  }
  return out;
}

std::vector<unsigned> readIndices(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(index));
  const tinygltf::BufferView& v = model.bufferViews.at(static_cast<size_t>(a.bufferView));
  const unsigned char* p = model.buffers[0].data.data() + v.byteOffset + a.byteOffset;
  std::vector<unsigned> out(a.count);
  for (size_t j = 0; j < a.count; ++j) {
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      std::uint16_t i16;
      std::memcpy(&i16, p + 2 * j, 2);
      out[j] = i16;
    } else {
      EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
      std::memcpy(&out[j], p + 4 * j, 4);
    }
  }
  return out;
}

tinygltf::Model load(const fs::path& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = path.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                                             : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(warn, "");
  return model;
}

std::vector<std::string> folderFiles(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Checks everything writeGltf() documents on the tiny rig's file.
void expectTinyFile(const fs::path& path, const engine::RegionRig& rig, const engine::TakeWeights& weights) {
  const tinygltf::Model model = load(path);
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.nodes.size(), 1u);
  EXPECT_EQ(model.nodes[0].mesh, 0);
  EXPECT_EQ(model.meshes[0].name, "tiny");
  ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& p = model.meshes[0].primitives[0];
  EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);

  // the seam split: one vertex per (position, UV) pair, every corner keeps its position and its UV (v flipped)
  const std::vector<float> position = readFloats(model, p.attributes.at("POSITION"));
  const std::vector<float> normal = readFloats(model, p.attributes.at("NORMAL"));
  const std::vector<float> uv = readFloats(model, p.attributes.at("TEXCOORD_0"));
  const std::vector<unsigned> indices = readIndices(model, p.indices);
  ASSERT_EQ(position.size(), 7u * 3);
  ASSERT_EQ(indices.size(), 9u);
  const Mesh& mesh = rig.rig.neutral;
  for (int c = 0; c < 9; ++c) {
    const unsigned g = indices[static_cast<size_t>(c)];
    const int v = mesh.F(c / 3, c % 3), t = mesh.FUV(c / 3, c % 3);
    for (int a = 0; a < 3; ++a)
      EXPECT_FLOAT_EQ(position[g * 3 + a], 0.01f * mesh.V(v, a)) << "corner " << c;
    EXPECT_FLOAT_EQ(uv[g * 2], mesh.UV(t, 0)) << "corner " << c;
    EXPECT_FLOAT_EQ(uv[g * 2 + 1], 1.0f - mesh.UV(t, 1)) << "corner " << c;
    EXPECT_FLOAT_EQ(normal[g * 3 + 2], 1.0f); // the sheet faces +z
  }
  const tinygltf::Accessor& pa = model.accessors[static_cast<size_t>(p.attributes.at("POSITION"))];
  EXPECT_EQ(pa.minValues, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(pa.maxValues, (std::vector<double>{0.2f, 0.1f, 0}));

  // targets: names, zero ones skipped, sparse where under a third of the vertices move, min/max present
  ASSERT_EQ(p.targets.size(), kTargetNames.size());
  const tinygltf::Value& names = model.meshes[0].extras.Get("targetNames");
  ASSERT_TRUE(names.IsArray());
  ASSERT_EQ(names.ArrayLen(), kTargetNames.size());
  for (size_t t = 0; t < kTargetNames.size(); ++t)
    EXPECT_EQ(names.Get(static_cast<int>(t)).Get<std::string>(), kTargetNames[t]);
  EXPECT_EQ(model.meshes[0].weights, std::vector<double>(3, 0.0));
  for (size_t t = 0; t < p.targets.size(); ++t) {
    EXPECT_EQ(p.targets[t].size(), 1u) << "POSITION only";
    const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(p.targets[t].at("POSITION"))];
    EXPECT_EQ(a.sparse.isSparse, kTargetNames[t] == "pull.inner") << kTargetNames[t];
    EXPECT_EQ(a.minValues.size(), 3u);
    EXPECT_EQ(a.maxValues.size(), 3u);
  }
  const tinygltf::Accessor& pull = model.accessors[static_cast<size_t>(p.targets[1].at("POSITION"))];
  EXPECT_EQ(pull.sparse.count, 1);
  EXPECT_EQ(pull.bufferView, -1);
  EXPECT_EQ(pull.minValues, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(pull.maxValues, (std::vector<double>{0.02f, 0, 0}));
  const std::vector<float> pull_delta = readFloats(model, p.targets[1].at("POSITION"));
  EXPECT_FLOAT_EQ(pull_delta[0], 0.02f);
  for (size_t j = 1; j < pull_delta.size(); ++j)
    EXPECT_EQ(pull_delta[j], 0.0f);

  // one animation: the node's weights, one key per frame at frame / rate, LINEAR, every kept target's weight
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::Animation& animation = model.animations[0];
  EXPECT_EQ(animation.name, "smile");
  ASSERT_EQ(animation.channels.size(), 1u);
  ASSERT_EQ(animation.samplers.size(), 1u);
  EXPECT_EQ(animation.channels[0].target_node, 0);
  EXPECT_EQ(animation.channels[0].target_path, "weights");
  EXPECT_EQ(animation.samplers[0].interpolation, "LINEAR");
  const std::vector<float> times = readFloats(model, animation.samplers[0].input);
  const std::vector<float> keys = readFloats(model, animation.samplers[0].output);
  ASSERT_EQ(static_cast<int>(times.size()), weights.frameCount());
  ASSERT_EQ(keys.size(), times.size() * kTargetNames.size());
  for (int j = 0; j < weights.frameCount(); ++j) {
    EXPECT_FLOAT_EQ(times[static_cast<size_t>(j)], static_cast<float>(j / 30.0));
    for (size_t t = 0; t < kTargetRows.size(); ++t)
      EXPECT_FLOAT_EQ(keys[static_cast<size_t>(j) * 3 + t], static_cast<float>(weights.W(kTargetRows[t], j)));
  }

  // playback, neutral + sum weight * target at every frame, is the engine's localized blend
  std::vector<std::vector<float>> targets;
  for (const auto& target : p.targets)
    targets.push_back(readFloats(model, target.at("POSITION")));
  const engine::GltfVertexSplit split = engine::gltfVertexSplit(mesh);
  engine::LocalizedBlend blend(rig.rig, rig.region_weights, 1);
  Mesh::RowsX3f expected(5, 3);
  for (int j = 0; j < weights.frameCount(); ++j) {
    Eigen::MatrixXf w(2, 3);
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i)
        w(k, i) = static_cast<float>(weights.weight(k, i, j));
    blend.evaluate(w, expected);
    for (size_t g = 0; g < 7; ++g)
      for (int a = 0; a < 3; ++a) {
        double played = position[g * 3 + a];
        for (size_t t = 0; t < targets.size(); ++t)
          played += keys[static_cast<size_t>(j) * 3 + t] * targets[t][g * 3 + a];
        EXPECT_NEAR(played, 0.01 * expected(split.position[g], a), 1e-7) << "frame " << j << " vertex " << g;
      }
  }
  const tinygltf::Value& extras = model.asset.extras;
  EXPECT_EQ(extras.Get("take").Get<std::string>(), weights.take_file);
  EXPECT_DOUBLE_EQ(extras.Get("rate").GetNumberAsDouble(), 30.0);
  EXPECT_EQ(extras.Get("first_frame").GetNumberAsInt(), 1);
  EXPECT_EQ(extras.Get("regions").ArrayLen(), 2u);
}

TEST(GltfVertexSplit, SplitsPositionsAtUvSeamsInPositionOrder) {
  const engine::RegionRig rig = tinyRig();
  const engine::GltfVertexSplit split = engine::gltfVertexSplit(rig.rig.neutral);
  EXPECT_EQ(split.position, (std::vector<int>{0, 1, 1, 2, 2, 3, 4}));
  EXPECT_EQ(split.uv, (std::vector<int>{0, 1, 4, 2, 6, 3, 5}));
  Mesh::RowsX3i F(3, 3);
  F << 0, 1, 3, 0, 3, 5, 2, 6, 4;
  EXPECT_EQ(split.F, F);
}

TEST(GltfVertexSplit, LeavesOutPositionsNoTriangleUses) {
  Mesh mesh;
  mesh.V = Mesh::RowsX3f::Zero(5, 3);
  mesh.UV = Mesh::RowsX2f::Zero(3, 2);
  mesh.F.resize(1, 3);
  mesh.F << 4, 0, 2;
  mesh.FUV.resize(1, 3);
  mesh.FUV << 0, 1, 2;
  const engine::GltfVertexSplit split = engine::gltfVertexSplit(mesh);
  EXPECT_EQ(split.position, (std::vector<int>{0, 2, 4}));
  Mesh::RowsX3i F(1, 3);
  F << 2, 0, 1;
  EXPECT_EQ(split.F, F);
}

TEST(GltfWriter, GlbRoundTripsThroughTinygltf) {
  test_support::TempDir dir;
  const engine::RegionRig rig = tinyRig();
  const engine::TakeWeights weights = tinyWeights(rig, 12);
  engine::GltfExportInfo info;
  const engine::Status status = engine::writeGltf(dir / "tiny.glb", rig, weights, {}, &info);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(info.vertices, 7);
  EXPECT_EQ(info.triangles, 3);
  EXPECT_EQ(info.targets, 3);
  EXPECT_EQ(info.zero_targets, 3);
  EXPECT_EQ(info.sparse_targets, 1);
  EXPECT_EQ(info.dense_targets, 2);
  EXPECT_EQ(info.frames, 12);
  EXPECT_EQ(info.target_names, kTargetNames);
  EXPECT_EQ(info.bytes, fs::file_size(dir / "tiny.glb"));
  EXPECT_EQ(folderFiles(dir.path()), (std::vector<std::string>{"tiny.glb"}));
  expectTinyFile(dir / "tiny.glb", rig, weights);
}

TEST(GltfWriter, GltfWritesJsonWithItsBinBeside) {
  test_support::TempDir dir;
  const engine::RegionRig rig = tinyRig();
  const engine::TakeWeights weights = tinyWeights(rig, 5);
  engine::GltfExportInfo info;
  const engine::Status status = engine::writeGltf(dir / "tiny.gltf", rig, weights, {}, &info);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(folderFiles(dir.path()), (std::vector<std::string>{"tiny.bin", "tiny.gltf"}));
  EXPECT_EQ(info.bytes, fs::file_size(dir / "tiny.gltf") + fs::file_size(dir / "tiny.bin"));
  const std::string json = test_support::readText(dir / "tiny.gltf");
  EXPECT_NE(json.find("\"uri\": \"tiny.bin\""), std::string::npos) << "the buffer lives in the .bin, not base64";
  EXPECT_EQ(json.find("base64"), std::string::npos);
  expectTinyFile(dir / "tiny.gltf", rig, weights);
}

TEST(GltfWriter, UsesDenseTargetsWhenAThirdOrMoreOfTheVerticesMove) {
  test_support::TempDir dir;
  engine::RegionRig rig = tinyRig();
  // pull now moves positions 0 and 3: 2 of 7 vertices, still under a third; then 0, 3 and 4: 3 of 7, dense
  rig.rig.shapes[1].delta.row(3) << 1, 0, 0;
  rig.region_weights.row(4) << 0.5f, 0.5f;
  engine::GltfExportInfo info;
  ASSERT_TRUE(engine::writeGltf(dir / "a.glb", rig, tinyWeights(rig, 2), {}, &info).ok());
  EXPECT_EQ(info.sparse_targets, 1); // pull.inner: 2 of 7
  rig.rig.shapes[1].delta.row(4) << 1, 0, 0;
  ASSERT_TRUE(engine::writeGltf(dir / "b.glb", rig, tinyWeights(rig, 2), {}, &info).ok());
  EXPECT_EQ(info.sparse_targets, 1); // pull.outer: position 4 alone, now non-zero and sparse
  EXPECT_EQ(info.dense_targets, 3);  // pull.inner: 3 of 7 (0, 3, 4), dense
  EXPECT_EQ(info.zero_targets, 2);
}

TEST(GltfWriter, ConvertsUnitsAsAsked) {
  test_support::TempDir dir;
  const engine::RegionRig rig = tinyRig();
  engine::GltfExportOptions options;
  options.metres_per_unit = 1.0;
  ASSERT_TRUE(engine::writeGltf(dir / "m.glb", rig, tinyWeights(rig, 2), options).ok());
  const tinygltf::Model model = load(dir / "m.glb");
  const auto& a = model.accessors[static_cast<size_t>(model.meshes[0].primitives[0].attributes.at("POSITION"))];
  EXPECT_EQ(a.maxValues, (std::vector<double>{20, 10, 0}));
}

TEST(GltfWriter, SingleFrameTakeHasOneKey) {
  test_support::TempDir dir;
  const engine::RegionRig rig = tinyRig();
  ASSERT_TRUE(engine::writeGltf(dir / "one.glb", rig, tinyWeights(rig, 1)).ok());
  const tinygltf::Model model = load(dir / "one.glb");
  EXPECT_EQ(model.accessors[static_cast<size_t>(model.animations[0].samplers[0].input)].count, 1u);
}

// [SECTION] Bad input and failed writes

TEST(GltfWriter, UnwritableFolderNamesTheFileAndLeavesNothing) {
  test_support::TempDir dir;
  const engine::RegionRig rig = tinyRig();
  const fs::path path = dir / "missing" / "x.glb";
  const engine::Status status = engine::writeGltf(path, rig, tinyWeights(rig, 3));
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.file, path.string());
  EXPECT_NE(status.message.find("cannot open"), std::string::npos) << status.message;
  const engine::Status gltf = engine::writeGltf(dir / "missing" / "x.gltf", rig, tinyWeights(rig, 3));
  ASSERT_FALSE(gltf.ok());
  EXPECT_NE(gltf.text().find("missing"), std::string::npos) << gltf.text();
  EXPECT_EQ(folderFiles(dir.path()), std::vector<std::string>{});
}

TEST(GltfWriter, RejectsBadInputNamingTheFileAndKeepsThePreviousFile) {
  test_support::TempDir dir;
  const engine::RegionRig rig = tinyRig();
  const fs::path path = dir / "take.glb";
  ASSERT_TRUE(engine::writeGltf(path, rig, tinyWeights(rig, 3)).ok());
  const std::string before = test_support::readText(path);

  auto expectError = [&](const engine::RegionRig& r, const engine::TakeWeights& w, const std::string& words,
                         const fs::path& out) {
    const engine::Status s = engine::writeGltf(out, r, w);
    EXPECT_FALSE(s.ok()) << words;
    EXPECT_EQ(s.file, out.string());
    EXPECT_NE(s.message.find(words), std::string::npos) << s.message;
  };
  engine::RegionRig empty;
  empty.region_names = {"global"};
  expectError(empty, tinyWeights(rig, 3), "no triangles", path);
  engine::RegionRig no_shapes = tinyRig();
  no_shapes.rig.shapes.clear();
  expectError(no_shapes, tinyWeights(rig, 3), "no shapes", path);
  engine::TakeWeights renamed = tinyWeights(rig, 3);
  renamed.shape_names[1] = "tug";
  expectError(rig, renamed, "shape 1 is \"tug\" in the weights but \"pull\" in the rig", path);
  engine::TakeWeights global = tinyWeights(rig, 3);
  global.region_names = {"global"};
  expectError(rig, global, "regions that do not match", path);
  expectError(rig, tinyWeights(rig, 0), "no frames", path);
  engine::TakeWeights no_rate = tinyWeights(rig, 3);
  no_rate.rate = 0;
  expectError(rig, no_rate, "frame rate", path);
  engine::TakeWeights nan = tinyWeights(rig, 3);
  nan.W(4, 2) = std::nan("");
  expectError(rig, nan, "the weight of pull.outer at frame 2 is not finite", path);
  engine::RegionRig still = tinyRig();
  for (auto& s : still.rig.shapes)
    s.delta.setZero();
  expectError(still, tinyWeights(rig, 3), "every morph target is zero", path);
  expectError(rig, tinyWeights(rig, 3), "expected .glb or .gltf", dir / "take.obj");

  EXPECT_EQ(test_support::readText(path), before);
  EXPECT_EQ(folderFiles(dir.path()), (std::vector<std::string>{"take.glb"}));
}

} // namespace
