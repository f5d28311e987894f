// Mask sets: export -> import round trips exactly (the loaded, normalized masks are bit for bit the same), 8-bit
// sources become exact 16-bit samples, import never overwrites a file, and bad sets are rejected with the project
// untouched.
#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/mask_png_reader.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/mask_set_export.h"
#include "engine/mask/mask_set_import.h"
#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

std::string projectAt(const fs::path& dir) {
  engine::SampleProjectSummary summary;
  EXPECT_TRUE(engine::writeSampleProject(dir, &summary).ok());
  return summary.project;
}

engine::MaskSet load(const std::string& project_file) {
  engine::Project project;
  EXPECT_TRUE(engine::readProject(project_file, project).ok());
  engine::MaskSet set;
  const engine::Status s = engine::loadMaskSet(project.masks, set);
  EXPECT_TRUE(s.ok()) << s.text();
  return set;
}

TEST(MaskSetExport, RoundTripIsExact) {
  TempDir dir;
  const std::string a = projectAt(dir / "a"), b = projectAt(dir / "b");
  engine::Project project_a;
  ASSERT_TRUE(engine::readProject(a, project_a).ok());
  engine::MaskSetManifest manifest;
  ASSERT_TRUE(engine::exportMaskSet(project_a.masks, dir / "set", &manifest).ok());
  EXPECT_EQ(manifest.regions.size(), 4u);
  EXPECT_TRUE(fs::exists(dir / "set" / "masks.json"));
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "set"))
    ++entries;
  EXPECT_EQ(entries, 5u); // four PNGs and masks.json, no staging left

  // masks.json says what the PNGs are
  std::ifstream in(dir / "set" / "masks.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["format"], "mocapblend-masks");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["width"], manifest.width);
  EXPECT_EQ(doc["height"], manifest.height);
  EXPECT_EQ(doc["bit_depth"], 16);
  EXPECT_EQ(doc["uv_convention"]["origin"], "bottom-left");
  ASSERT_EQ(doc["regions"].size(), 4u);
  EXPECT_EQ(doc["regions"][0]["name"], "left_upper");
  EXPECT_EQ(doc["regions"][0]["image"], "left_upper.png");
  EXPECT_EQ(doc["regions"][0]["colour"].size(), 3u);
  for (const auto& r : doc["regions"]) {
    engine::MaskPng png;
    ASSERT_TRUE(engine::readMaskPng(dir / "set" / r["image"].get<std::string>(), png).ok());
    EXPECT_EQ(png.bit_depth, 16);
    EXPECT_EQ(png.channels, 1);
  }

  // into project b (a second copy of the sample, whose masks/ already holds files of these names)
  engine::MaskSetImport info;
  ASSERT_TRUE(engine::importMaskSet(b, dir / "set", &info).ok());
  EXPECT_EQ(info.width, manifest.width);
  const engine::MaskSet original = load(a), imported = load(b);
  EXPECT_EQ(imported.region_names, original.region_names);
  EXPECT_EQ(imported.width(), original.width());
  EXPECT_TRUE(imported.image.data == original.image.data); // bit for bit

  // and out again: the same PNG bytes
  engine::Project project_b;
  ASSERT_TRUE(engine::readProject(b, project_b).ok());
  ASSERT_TRUE(engine::exportMaskSet(project_b.masks, dir / "set2").ok());
  for (const auto& r : manifest.regions)
    EXPECT_EQ(test_support::readText(dir / "set2" / r.image), test_support::readText(dir / "set" / r.image)) << r.image;
}

TEST(MaskSetExport, EightBitSourcesBecomeExactSixteenBitSamples) {
  TempDir dir;
  const std::vector<std::uint8_t> a = {0, 1, 51, 128, 254, 255}, b = {255, 7, 0, 200, 1, 0};
  ASSERT_NE(stbi_write_png((dir / "a.png").string().c_str(), 3, 2, 1, a.data(), 3), 0);
  ASSERT_NE(stbi_write_png((dir / "b.png").string().c_str(), 3, 2, 1, b.data(), 3), 0);
  const std::vector<engine::MaskSource> sources = {{"left", dir / "a.png"}, {"right/side", dir / "b.png"}};
  engine::MaskSetManifest manifest;
  ASSERT_TRUE(engine::exportMaskSet(sources, dir / "set", &manifest).ok());
  EXPECT_EQ(manifest.regions[1].image, "right_side.png");
  engine::MaskPng png;
  ASSERT_TRUE(engine::readMaskPng(dir / "set" / "left.png", png).ok());
  EXPECT_EQ(png.bit_depth, 16);
  for (size_t t = 0; t < a.size(); ++t)
    EXPECT_EQ(png.values[t], static_cast<float>(257 * a[t]) / 65535.0f) << t;
  engine::MaskSet from_8bit, from_set;
  ASSERT_TRUE(engine::loadMaskSet(sources, from_8bit).ok());
  ASSERT_TRUE(engine::loadMaskSet({{"left", dir / "set" / "left.png"}, {"right/side", dir / "set" / "right_side.png"}},
                                  from_set)
                  .ok());
  EXPECT_TRUE(from_set.image.data == from_8bit.image.data);
}

TEST(MaskSetImport, NeverOverwritesAndReusesIdenticalFiles) {
  TempDir dir;
  const std::string a = projectAt(dir / "a");
  engine::Project project;
  ASSERT_TRUE(engine::readProject(a, project).ok());
  ASSERT_TRUE(engine::exportMaskSet(project.masks, dir / "set").ok());
  // a file of another content where the import would put left_upper.png
  const std::string b = projectAt(dir / "b");
  const auto taken = dir / "b/masks/left_upper.png";
  std::ofstream(taken, std::ios::binary) << "someone else's file";
  engine::MaskSetImport info;
  ASSERT_TRUE(engine::importMaskSet(b, dir / "set", &info).ok());
  EXPECT_EQ(test_support::readText(taken), "someone else's file");
  EXPECT_TRUE(fs::exists(dir / "b/masks/left_upper-1.png"));
  engine::Project imported;
  ASSERT_TRUE(engine::readProject(b, imported).ok());
  EXPECT_EQ(imported.masks[0].path.filename(), "left_upper-1.png");
  // the other three names hold the sample's own masks: reused when byte-identical, else written beside them
  EXPECT_GE(info.written.size(), 1u);
  EXPECT_LE(info.written.size(), 4u);
  for (size_t k = 0; k < imported.masks.size(); ++k)
    EXPECT_EQ(test_support::readText(imported.masks[k].path),
              test_support::readText(dir / "set" / (imported.masks[k].region + ".png")));
  // importing the same set again reuses every file it already copied
  ASSERT_TRUE(engine::importMaskSet(b, dir / "set", &info).ok());
  EXPECT_TRUE(info.written.empty());
  engine::Project again;
  ASSERT_TRUE(engine::readProject(b, again).ok());
  for (size_t k = 0; k < again.masks.size(); ++k)
    EXPECT_EQ(again.masks[k].path, imported.masks[k].path);
}

TEST(MaskSetImport, BadSetsAreRejectedAndTheProjectIsUnchanged) {
  TempDir dir;
  const std::string a = projectAt(dir / "a");
  engine::Project project;
  ASSERT_TRUE(engine::readProject(a, project).ok());
  ASSERT_TRUE(engine::exportMaskSet(project.masks, dir / "set").ok());
  const std::string before = test_support::readText(a);
  const auto masks_before = std::distance(fs::directory_iterator(dir / "a/masks"), {});

  engine::Status s = engine::importMaskSet(a, dir / "nowhere");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.file, (dir / "nowhere" / "masks.json").string());

  const auto manifest = dir / "set" / "masks.json";
  const std::string good = test_support::readText(manifest);
  const auto tryManifest = [&](const std::string& text) {
    std::ofstream(manifest, std::ios::binary) << text;
    return engine::importMaskSet(a, dir / "set");
  };
  s = tryManifest("{not json");
  EXPECT_EQ(s.message, "is not valid JSON");
  nlohmann::json doc = nlohmann::json::parse(good);
  doc["version"] = 2;
  EXPECT_EQ(tryManifest(doc.dump()).message, "version: expected 1");
  doc = nlohmann::json::parse(good);
  doc["regions"][1]["name"] = "left_upper";
  EXPECT_EQ(tryManifest(doc.dump()).message, "regions[1].name: \"left_upper\" appears twice");
  doc = nlohmann::json::parse(good);
  doc["regions"][0]["image"] = "../escape.png";
  EXPECT_NE(tryManifest(doc.dump()).message.find("must be a file name inside the set's folder"), std::string::npos);
  doc = nlohmann::json::parse(good);
  doc["width"] = doc["width"].get<int>() * 2;
  s = tryManifest(doc.dump());
  EXPECT_EQ(s.file, (dir / "set" / "left_upper.png").string());
  EXPECT_NE(s.message.find("but masks.json says"), std::string::npos) << s.message;

  EXPECT_EQ(test_support::readText(a), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "a/masks"), {}), masks_before);
}

} // namespace
