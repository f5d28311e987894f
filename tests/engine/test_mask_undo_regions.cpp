// Region operations on a MaskImage (add, remove, reorder) and undoing them with MaskSwapCommand, mixed with
// paint strokes recorded before and after the region count changed.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "engine/mask/add_mask_region.h"
#include "engine/mask/remove_mask_region.h"
#include "engine/mask/reorder_mask_regions.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_swap_command.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/paint_stroke.h"
#include "mask_paint_fixtures.h"

using engine::BrushMode;
using engine::MaskImage;
using mask_test::brush;
using mask_test::sample;

// [SECTION] Add

TEST(MaskRegions, AddInsertsAnEmptyRegionAndStaysNormalized) {
  MaskImage mask = mask_test::noiseMask(20, 10, 3, 1);
  const MaskImage before = mask;
  ASSERT_TRUE(engine::addMaskRegion(mask, 1).ok());
  ASSERT_EQ(mask.regions, 4);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      EXPECT_EQ(mask.at(0, x, y), before.at(0, x, y));
      EXPECT_EQ(mask.at(1, x, y), 0.0f);
      EXPECT_EQ(mask.at(2, x, y), before.at(1, x, y));
      EXPECT_EQ(mask.at(3, x, y), before.at(2, x, y));
    }
  EXPECT_LE(mask_test::maxSumError(mask), 1e-6);
  ASSERT_TRUE(engine::addMaskRegion(mask, 4).ok()); // append
  EXPECT_EQ(mask.regions, 5);
  EXPECT_EQ(mask.at(4, 3, 3), 0.0f);
}

TEST(MaskRegions, TheFirstRegionOwnsEverything) {
  MaskImage mask(8, 4, 0);
  ASSERT_TRUE(engine::addMaskRegion(mask, 0).ok());
  EXPECT_EQ(mask.regions, 1);
  EXPECT_EQ(mask.at(0, 7, 3), 1.0f);
}

TEST(MaskRegions, AddRejectsABadIndex) {
  MaskImage mask = mask_test::oneHotMask(4, 4, 2, 0);
  const engine::Status status = engine::addMaskRegion(mask, 3);
  EXPECT_NE(status.message.find("index 3: the mask has 2 regions, so the index must be in [0, 2]"), std::string::npos)
      << status.message;
  EXPECT_EQ(mask.regions, 2);
  EXPECT_FALSE(engine::addMaskRegion(mask, -1).ok());
}

// [SECTION] Remove

TEST(MaskRegions, RemoveGivesTheShareToTheOthersProportionally) {
  // Texel 0: (0.5, 0.3, 0.2), remove region 0 -> (0.6, 0.4).
  // Texel 1: (1, 0, 0), nothing to be proportional to -> (0.5, 0.5).
  // Texel 2: (0, 0.25, 0.75), nothing to give -> (0.25, 0.75).
  MaskImage mask(3, 1, 3);
  const float values[3][3] = {{0.5f, 0.3f, 0.2f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.25f, 0.75f}};
  for (int x = 0; x < 3; ++x)
    for (int r = 0; r < 3; ++r)
      mask.at(r, x, 0) = values[x][r];
  ASSERT_TRUE(engine::removeMaskRegion(mask, 0).ok());
  ASSERT_EQ(mask.regions, 2);
  EXPECT_NEAR(mask.at(0, 0, 0), 0.6f, 1e-6f);
  EXPECT_NEAR(mask.at(1, 0, 0), 0.4f, 1e-6f);
  EXPECT_NEAR(mask.at(0, 1, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(mask.at(1, 1, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(mask.at(0, 2, 0), 0.25f, 1e-6f);
  EXPECT_NEAR(mask.at(1, 2, 0), 0.75f, 1e-6f);
  EXPECT_LE(mask_test::maxSumError(mask), 1e-6);
}

TEST(MaskRegions, RemoveRejectsTheLastRegionAndBadIndices) {
  MaskImage mask = mask_test::oneHotMask(4, 4, 1, 0);
  engine::Status status = engine::removeMaskRegion(mask, 0);
  EXPECT_NE(status.message.find("only region"), std::string::npos) << status.message;
  EXPECT_EQ(mask.regions, 1);
  MaskImage three = mask_test::oneHotMask(4, 4, 3, 0);
  status = engine::removeMaskRegion(three, 5);
  EXPECT_NE(status.message.find("cannot remove region 5: the mask has 3 regions"), std::string::npos) << status.message;
}

// [SECTION] Reorder

TEST(MaskRegions, ReorderMovesPlanes) {
  MaskImage mask = mask_test::noiseMask(6, 5, 3, 2);
  const MaskImage before = mask;
  const std::vector<int> order{2, 0, 1};
  ASSERT_TRUE(engine::reorderMaskRegions(mask, order).ok());
  for (int i = 0; i < 3; ++i)
    for (int t = 0; t < 30; ++t)
      EXPECT_EQ(mask.plane(i)[t], before.plane(order[i])[t]);
}

TEST(MaskRegions, ReorderRejectsWhatIsNotAPermutation) {
  MaskImage mask = mask_test::noiseMask(6, 5, 3, 2);
  const MaskImage before = mask;
  engine::Status status = engine::reorderMaskRegions(mask, std::vector<int>{0, 1});
  EXPECT_NE(status.message.find("region order has 2 entries for a mask with 3 regions"), std::string::npos)
      << status.message;
  status = engine::reorderMaskRegions(mask, std::vector<int>{0, 3, 1});
  EXPECT_NE(status.message.find("region order entry 1 is 3, outside [0, 3)"), std::string::npos) << status.message;
  status = engine::reorderMaskRegions(mask, std::vector<int>{1, 0, 1});
  EXPECT_NE(status.message.find("region order entries 0 and 2 both name region 1"), std::string::npos)
      << status.message;
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
}

// [SECTION] Undo

TEST(MaskRegions, RegionEditsAndStrokesUndoAndRedoExactly) {
  // paint (3 regions) -> add region 3 -> paint region 3 -> remove region 0 -> reorder -> paint; then undo all
  // five steps and redo them, comparing bytes with the state after each step.
  MaskImage mask = mask_test::noiseMask(130, 70, 3, 12);
  engine::MaskPainter painter(&mask);
  engine::MaskUndoStack undo;
  std::vector<MaskImage> states{mask};
  auto swapStep = [&](auto edit, const char* label) {
    MaskImage before = mask;
    ASSERT_TRUE(edit().ok());
    undo.pushCommand(std::make_unique<engine::MaskSwapCommand>(&mask, std::move(before), label));
    states.push_back(mask);
  };
  auto stroke = [&](int region, float u) {
    ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, region, 0.1f, 0.8f, 0.5f),
                                    mask_test::line(u, 0.2f, u + 0.2f, 0.8f, 4))
                    .ok());
    states.push_back(mask);
  };
  stroke(1, 0.1f);
  swapStep([&] { return engine::addMaskRegion(mask, 3); }, "Add region");
  stroke(3, 0.4f);
  swapStep([&] { return engine::removeMaskRegion(mask, 0); }, "Remove region");
  swapStep([&] { return engine::reorderMaskRegions(mask, std::vector<int>{2, 0, 1}); }, "Reorder regions");
  stroke(0, 0.6f);
  ASSERT_EQ(undo.undoCount(), 6);
  ASSERT_EQ(states.size(), 7u);
  for (int i = 5; i >= 0; --i) {
    ASSERT_TRUE(undo.undo());
    ASSERT_TRUE(mask_test::sameBytes(mask, states[i])) << "undo to state " << i;
    ASSERT_LE(undo.bytes(), undo.memoryCap());
  }
  for (int i = 1; i <= 6; ++i) {
    ASSERT_TRUE(undo.redo());
    ASSERT_TRUE(mask_test::sameBytes(mask, states[i])) << "redo to state " << i;
  }
  EXPECT_EQ(undo.undoLabel(), "Paint region 0");
  EXPECT_LE(mask_test::maxSumError(mask), 1e-6);
}

TEST(MaskRegions, SwapCommandBytesFollowTheStoredImage) {
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  engine::MaskUndoStack undo;
  MaskImage before = mask;
  ASSERT_TRUE(engine::addMaskRegion(mask, 2).ok());
  undo.pushCommand(std::make_unique<engine::MaskSwapCommand>(&mask, std::move(before), "Add region"));
  const std::size_t plane_bytes = 64 * 64 * sizeof(float);
  // Applied: it stores the 2-region before-state; undone: the 3-region after-state.
  EXPECT_GE(undo.bytes(), 2 * plane_bytes);
  EXPECT_LT(undo.bytes(), 3 * plane_bytes);
  undo.undo();
  EXPECT_EQ(mask.regions, 2);
  EXPECT_GE(undo.bytes(), 3 * plane_bytes);
  const engine::TexelRect dirty = undo.takeDirtyRect();
  EXPECT_EQ(dirty.width(), 64);
  EXPECT_EQ(dirty.height(), 64);
}
