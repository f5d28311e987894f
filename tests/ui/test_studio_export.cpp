// File > Export in the studio: the current take, solved as the studio shows it, written by the same code as
// `mocapblend retarget --out`, on a worker thread; the result and its errors reach the UI.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/export/gltf_tinygltf.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;
using test_support::TempDir;

studio::StudioOptions exportTestOptions() {
  studio::StudioOptions options;
  options.popups = false;
  options.keep_user_state = false;
  return options;
}

// Opens the sample and waits for its first take to be solved.
void openSolvedSample(studio::Studio& app, const TempDir& dir) {
  ASSERT_TRUE(app.openProject(test_support::writeSample(dir))) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  app.frameTick(1.0 / 60.0);
  ASSERT_TRUE(app.hasSolve());
}

void finishExport(studio::Studio& app) {
  ASSERT_TRUE(app.waitForExport(test_support::kJobWaitSeconds));
  app.frameTick(1.0 / 60.0);
}

TEST(StudioExport, CsvHoldsTheWeightsTheStudioShows) {
  TempDir dir;
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, exportTestOptions());
  openSolvedSample(app, dir);
  const auto out = dir / "weights.csv";
  ASSERT_TRUE(app.exportTake(out)) << app.error();
  EXPECT_TRUE(app.exporting() || std::filesystem::exists(out));
  finishExport(app);
  EXPECT_TRUE(app.error().empty()) << app.error();
  EXPECT_NE(app.exportMessage().find("exported weights.csv"), std::string::npos) << app.exportMessage();

  // every row's weights equal the studio's solve (float) to float precision
  const studio::SolveResult& solve = *app.solve();
  std::ifstream in(out);
  std::string line;
  std::getline(in, line); // header
  int frame = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string field;
    std::getline(row, field, ','); // frame
    std::getline(row, field, ','); // time
    for (int r = 0; std::getline(row, field, ','); ++r)
      worst = std::max(worst, std::abs(std::stod(field) - solve.weights(r, frame)));
    ++frame;
  }
  EXPECT_EQ(frame, solve.frame_count);
  EXPECT_LT(worst, 1e-5);
}

TEST(StudioExport, GlbCarriesTheRegionSplitTargetsAndOneKeyPerFrame) {
  TempDir dir;
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, exportTestOptions());
  openSolvedSample(app, dir);
  const auto out = dir / "take.glb";
  ASSERT_TRUE(app.exportTake(out)) << app.error();
  finishExport(app);
  ASSERT_TRUE(app.error().empty()) << app.error();
  EXPECT_NE(app.exportMessage().find("morph targets"), std::string::npos) << app.exportMessage();

  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, out.string())) << error;
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& names = model.meshes[0].extras.Get("targetNames");
  ASSERT_TRUE(names.IsArray());
  EXPECT_GT(names.ArrayLen(), 0u);
  EXPECT_NE(names.Get(0).Get<std::string>().find('.'), std::string::npos) << "names are <shape>.<region>";
  ASSERT_EQ(model.animations.size(), 1u);
  const auto& input = model.accessors.at(static_cast<size_t>(model.animations[0].samplers[0].input));
  EXPECT_EQ(static_cast<int>(input.count), app.solve()->frame_count);
}

TEST(StudioExport, BadPathShowsTheErrorAndKeepsTheStudioRunning) {
  TempDir dir;
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, exportTestOptions());
  openSolvedSample(app, dir);
  const auto out = dir / "no such folder" / "take.anim";
  ASSERT_TRUE(app.exportTake(out));
  finishExport(app);
  EXPECT_NE(app.error().find(out.string()), std::string::npos) << app.error();
  EXPECT_EQ(app.exportMessage(), "export failed");
  EXPECT_FALSE(std::filesystem::exists(out));
  // an unknown format is refused by the writer, like on the command line
  ASSERT_TRUE(app.exportTake(dir / "take.xyz"));
  finishExport(app);
  EXPECT_NE(app.error().find("unsupported output format"), std::string::npos) << app.error();
  app.frameTick(1.0 / 60.0);
}

TEST(StudioExport, RefusedBeforeASolve) {
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, exportTestOptions());
  EXPECT_FALSE(app.exportTake("/tmp/never.glb"));
  EXPECT_NE(app.error().find("nothing to export"), std::string::npos) << app.error();
}

} // namespace
