// The weights JSON: its metadata, exact values, and the key-reduced form, read back with nlohmann::json.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/export/weights_json_writer.h"
#include "export_fixtures.h"
#include "temp_dir.h"

namespace {

using nlohmann::json;
using test_support::TempDir;

json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

TEST(WeightsJson, MetadataAndExactValues) {
  TempDir dir;
  auto w = test_support::syntheticWeights(90, 60.0, {"left_upper", "right_upper", "lower"}, {"jawOpen", "smile"}, 1);
  w.settings.constraint = solver::Constraint::box;
  w.settings.damping = 0.25;
  ASSERT_TRUE(engine::writeWeightsJson(dir / "w.json", w).ok());
  const json doc = readJson(dir / "w.json");
  EXPECT_EQ(doc["format"], "mocapblend-weights");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["project"], w.project_file);
  EXPECT_EQ(doc["take"], w.take_file);
  EXPECT_EQ(doc["rate"], 60.0);
  EXPECT_EQ(doc["first_frame"], 1);
  EXPECT_EQ(doc["frame_count"], 90);
  EXPECT_EQ(doc["mode"], "localized");
  EXPECT_EQ(doc["solver"]["constraint"], "box");
  EXPECT_EQ(doc["solver"]["damping"], 0.25);
  EXPECT_EQ(doc["solver"]["smoothing"], 0.0);
  EXPECT_EQ(doc["regions"], json({"left_upper", "right_upper", "lower"}));
  EXPECT_EQ(doc["shapes"], json({"jawOpen", "smile"}));
  EXPECT_EQ(doc["unsolved_frames"], json({3, 4}));
  EXPECT_EQ(doc["summary"]["unsolved_frames"], 2);
  EXPECT_EQ(doc["summary"]["too_few_head_marker_frames"], 2);
  EXPECT_EQ(doc["summary"]["mean_fit_rms_mm"], 0.125);
  EXPECT_TRUE(doc["key_reduction"].is_null());
  ASSERT_EQ(doc["curves"].size(), 6u);
  for (size_t c = 0; c < 6; ++c) {
    const json& curve = doc["curves"][c];
    const int k = static_cast<int>(c) / 2, i = static_cast<int>(c) % 2;
    EXPECT_EQ(curve["region"], w.region_names[static_cast<size_t>(k)]);
    EXPECT_EQ(curve["shape"], w.shape_names[static_cast<size_t>(i)]);
    EXPECT_FALSE(curve.contains("frames"));
    ASSERT_EQ(curve["values"].size(), 90u);
    for (int j = 0; j < 90; ++j)
      EXPECT_EQ(curve["values"][static_cast<size_t>(j)].get<double>(), w.weight(k, i, j));
  }
  EXPECT_EQ(doc["curves"][0]["name"], "jawOpen_left_upper");
  EXPECT_EQ(doc["curves"][5]["name"], "smile_lower");
}

TEST(WeightsJson, KeyReductionHoldsOnEveryCurve) {
  TempDir dir;
  const auto w = test_support::syntheticWeights(400, 120.0, {"left", "right"}, {"a", "b", "c"}, 0);
  const double tolerance = 0.002;
  engine::KeyCount keys;
  ASSERT_TRUE(engine::writeWeightsJson(dir / "r.json", w, tolerance, &keys).ok());
  const json doc = readJson(dir / "r.json");
  EXPECT_EQ(doc["key_reduction"]["tolerance"], tolerance);
  EXPECT_EQ(doc["key_reduction"]["kept_keys"], keys.kept);
  EXPECT_EQ(doc["key_reduction"]["total_keys"], 400 * 6);
  long kept = 0;
  for (size_t c = 0; c < doc["curves"].size(); ++c) {
    const json& curve = doc["curves"][c];
    const auto frames = curve["frames"].get<std::vector<int>>();
    const auto values = curve["values"].get<std::vector<double>>();
    ASSERT_EQ(frames.size(), values.size());
    ASSERT_GE(frames.size(), 2u);
    EXPECT_EQ(frames.front(), 0);
    EXPECT_EQ(frames.back(), 399);
    kept += static_cast<long>(frames.size());
    const int k = static_cast<int>(c) / 3, i = static_cast<int>(c) % 3;
    size_t s = 0;
    for (int j = 0; j < 400; ++j) {
      while (s + 2 < frames.size() && frames[s + 1] <= j)
        ++s;
      const double t = static_cast<double>(j - frames[s]) / (frames[s + 1] - frames[s]);
      EXPECT_LE(std::abs(values[s] + (values[s + 1] - values[s]) * t - w.weight(k, i, j)), tolerance);
      if (j == frames[s]) {
        EXPECT_EQ(values[s], w.weight(k, i, j)); // kept keys are exact
      }
    }
  }
  EXPECT_EQ(kept, keys.kept);
  EXPECT_LT(keys.kept, keys.total);
}

TEST(WeightsJson, NonFiniteWeightIsAnError) {
  TempDir dir;
  auto w = test_support::syntheticWeights(10, 30.0, {"global"}, {"jawOpen", "smile"});
  w.W(1, 4) = INFINITY;
  const engine::Status s = engine::writeWeightsJson(dir / "bad.json", w);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.text(), (dir / "bad.json").string() + ": curve \"smile\" has a non-finite weight at frame 4");
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.json"));
}

} // namespace
