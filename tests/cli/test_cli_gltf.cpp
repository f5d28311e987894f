// `mocapblend retarget PROJECT --out FILE.glb|.gltf` end to end on the bundled sample: the real binary writes a GLB
// whose animation keys are the same weights as the CSV output, a .gltf with its .bin, and one-line errors.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

#include "cli_run.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::readText;
using test_support::TempDir;

using test_support::CliRun;
using test_support::mocapblend;
using test_support::quoted;

std::string sampleProject() {
  return quoted(fs::path(MOCAPBLEND_SOURCE_DIR) / "assets" / "sample" / "project.json");
}

std::uint32_t u32(const std::string& bytes, size_t at) {
  std::uint32_t value;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

// A GLB split into its JSON and its binary chunk, checking the container as it goes.
struct Glb {
  nlohmann::json json;
  std::string bin;
};

Glb readGlb(const fs::path& path) {
  const std::string bytes = readText(path);
  Glb glb;
  EXPECT_GE(bytes.size(), 28u);
  if (bytes.size() < 28) return glb;
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(bytes, 4), 2u);
  EXPECT_EQ(u32(bytes, 8), bytes.size());
  const std::uint32_t json_length = u32(bytes, 12);
  EXPECT_EQ(u32(bytes, 16), 0x4E4F534Au); // "JSON"
  EXPECT_EQ(json_length % 4, 0u);
  glb.json = nlohmann::json::parse(bytes.substr(20, json_length));
  const size_t bin_at = 20 + json_length;
  EXPECT_EQ(u32(bytes, bin_at + 4), 0x004E4942u); // "BIN\0"
  glb.bin = bytes.substr(bin_at + 8, u32(bytes, bin_at));
  return glb;
}

std::vector<float> accessorFloats(const nlohmann::json& json, const std::string& bin, int index) {
  const auto& accessor = json["accessors"][static_cast<size_t>(index)];
  const auto& view = json["bufferViews"][accessor["bufferView"].get<size_t>()];
  const size_t offset = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
  std::vector<float> values(accessor["count"].get<size_t>());
  std::memcpy(values.data(), bin.data() + offset, values.size() * 4);
  return values;
}

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ','))
      fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

TEST(CliGltf, RetargetToGlbAnimatesTheCsvWeights) {
  TempDir dir;
  const CliRun glb_run = mocapblend("retarget " + sampleProject() + " --out " + quoted(dir / "take.glb"), dir);
  ASSERT_EQ(glb_run.code, 0) << glb_run.err;
  EXPECT_NE(glb_run.out.find("glTF: "), std::string::npos) << glb_run.out;
  const CliRun csv_run = mocapblend("retarget " + sampleProject() + " --out " + quoted(dir / "take.csv"), dir);
  ASSERT_EQ(csv_run.code, 0) << csv_run.err;
  const auto rows = readCsv(dir / "take.csv");
  ASSERT_EQ(rows.size(), 601u); // the sample's 600-frame performance and the header

  const Glb glb = readGlb(dir / "take.glb");
  const auto& mesh = glb.json["meshes"][0];
  const auto names = mesh["extras"]["targetNames"].get<std::vector<std::string>>();
  ASSERT_FALSE(names.empty());
  EXPECT_LE(names.size(), 4u * 16u); // at most every region/shape pair of the sample
  EXPECT_EQ(mesh["primitives"][0]["targets"].size(), names.size());
  const auto& sampler = glb.json["animations"][0]["samplers"][0];
  EXPECT_EQ(sampler["interpolation"], "LINEAR");
  const std::vector<float> times = accessorFloats(glb.json, glb.bin, sampler["input"].get<int>());
  const std::vector<float> keys = accessorFloats(glb.json, glb.bin, sampler["output"].get<int>());
  ASSERT_EQ(times.size(), 600u);
  ASSERT_EQ(keys.size(), 600u * names.size());

  // every key is the CSV's weight of the same region and shape (glTF "<shape>.<region>", CSV "<region>/<shape>")
  std::map<std::string, size_t> column;
  for (size_t c = 0; c < rows[0].size(); ++c)
    column[rows[0][c]] = c;
  for (size_t t = 0; t < names.size(); ++t) {
    const size_t dot = names[t].rfind('.');
    const std::string csv_name = names[t].substr(dot + 1) + "/" + names[t].substr(0, dot);
    ASSERT_TRUE(column.count(csv_name)) << names[t];
    for (size_t f = 0; f < 600; f += 7)
      EXPECT_NEAR(keys[f * names.size() + t], std::stod(rows[f + 1][column[csv_name]]), 1e-6) << names[t] << " " << f;
  }
  EXPECT_NEAR(times[60], std::stod(rows[61][1]), 1e-6);
}

TEST(CliGltf, RetargetToGltfWritesTheBinBeside) {
  TempDir dir;
  const CliRun run = mocapblend("retarget " + sampleProject() + " --out " + quoted(dir / "take.gltf"), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json json = nlohmann::json::parse(readText(dir / "take.gltf"));
  EXPECT_EQ(json["asset"]["version"], "2.0");
  EXPECT_EQ(json["buffers"][0]["uri"], "take.bin");
  EXPECT_EQ(json["buffers"][0]["byteLength"].get<std::uintmax_t>(), fs::file_size(dir / "take.bin"));
}

TEST(CliGltf, UnwritableOutputIsOneLineError) {
  TempDir dir;
  const fs::path out = dir / "no-such-folder" / "take.glb";
  const CliRun run = mocapblend("retarget " + sampleProject() + " --out " + quoted(out), dir);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err, "mocapblend: error: " + out.string() + ": cannot open for writing: No such file or directory\n");
  EXPECT_FALSE(fs::exists(out.parent_path()));
}

} // namespace
