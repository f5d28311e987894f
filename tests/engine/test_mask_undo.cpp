// Undo and redo of paint strokes: exact byte round trips, tile-only storage, the memory cap, cancel and rollback,
// the revision counter and the saved marker.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <span>
#include <vector>

#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_tile_command.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/paint_stroke.h"
#include "engine/paint/stroke_undo_scope.h"
#include "mask_paint_fixtures.h"

using engine::BrushMode;
using engine::MaskImage;
using engine::MaskPainter;
using engine::MaskUndoStack;
using mask_test::brush;
using mask_test::sample;

namespace {

// Bytes of one full 64x64 tile in every region.
std::size_t tileBytes(int regions) {
  return std::size_t{64} * 64 * regions * sizeof(float);
}

// A random short stroke somewhere on the image.
std::vector<engine::StrokeSample> randomStroke(std::mt19937& rng) {
  std::uniform_real_distribution<float> coordinate(0.05f, 0.95f);
  const float u = coordinate(rng), v = coordinate(rng);
  return mask_test::line(u, v, u + 0.1f * (coordinate(rng) - 0.5f), v + 0.1f * (coordinate(rng) - 0.5f), 4);
}

} // namespace

// [SECTION] Round trips

TEST(MaskUndo, UndoAndRedoRestoreTheExactBytesInEveryMode) {
  const BrushMode modes[] = {BrushMode::kPaint, BrushMode::kErase, BrushMode::kSmooth, BrushMode::kFill};
  for (BrushMode mode : modes) {
    MaskImage mask = mask_test::noiseMask(200, 130, 3, 21); // not a multiple of 64: edge tiles are partial
    MaskPainter painter(&mask);
    ASSERT_TRUE(painter.setMirror(true).ok());
    MaskUndoStack undo;
    const MaskImage before = mask;
    engine::Brush b = brush(mode, 1, 0.08f, 0.9f, 0.4f);
    b.fill_tolerance = 0.4f;
    const auto samples = mask_test::line(0.05f, 0.1f, 0.45f, 0.97f, 6);
    ASSERT_TRUE(engine::paintStroke(painter, &undo, b, samples).ok());
    const MaskImage after = mask;
    ASSERT_FALSE(mask_test::sameBytes(before, after)) << "mode " << static_cast<int>(mode);
    ASSERT_EQ(undo.undoCount(), 1);
    for (int round = 0; round < 3; ++round) {
      ASSERT_TRUE(undo.undo());
      EXPECT_TRUE(mask_test::sameBytes(mask, before)) << "mode " << static_cast<int>(mode) << " round " << round;
      ASSERT_TRUE(undo.redo());
      EXPECT_TRUE(mask_test::sameBytes(mask, after)) << "mode " << static_cast<int>(mode) << " round " << round;
    }
    EXPECT_FALSE(undo.redo());
  }
}

TEST(MaskUndo, UndoDirtyRectCoversTheRestoredTexels) {
  MaskImage mask = mask_test::noiseMask(256, 256, 2, 4);
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  const MaskImage before = mask;
  ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 0, 0.05f, 1.0f, 0.5f),
                                  mask_test::line(0.3f, 0.3f, 0.6f, 0.4f, 5))
                  .ok());
  const MaskImage after = mask;
  painter.takeDirtyRect();
  ASSERT_TRUE(undo.undo());
  const engine::TexelRect changed = mask_test::changedTexels(before, after);
  const engine::TexelRect dirty = undo.takeDirtyRect();
  EXPECT_TRUE(dirty.contains(changed.x0, changed.y0) && dirty.contains(changed.x1 - 1, changed.y1 - 1));
  EXPECT_EQ(dirty.x0 % 64, 0); // whole tiles
  EXPECT_TRUE(undo.takeDirtyRect().empty());
}

// [SECTION] Tiles

TEST(MaskUndo, AStepStoresOnlyTheTilesItChanged) {
  // 256 x 256 = 4 x 4 tiles of 64.
  //   +----+----+----+----+
  //   | o  |    |    |    |   one dab inside tile (0, 0): 1 tile
  //   +----+----+----o----+   one dab on the corner of tile columns 2..3 and rows 0..1: 4 tiles
  //   |    |    |    |    |
  MaskImage mask = mask_test::oneHotMask(256, 256, 3, 0);
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  const engine::Brush b = brush(BrushMode::kPaint, 1, 0.03f, 1.0f, 1.0f);
  ASSERT_TRUE(
      engine::paintStroke(painter, &undo, b, std::vector{sample(mask.texelCenterU(30), mask.texelCenterV(30))}).ok());
  EXPECT_GE(undo.bytes(), tileBytes(3));
  EXPECT_LT(undo.bytes(), tileBytes(3) + 1024); // plus bookkeeping, but not a second tile
  ASSERT_TRUE(engine::paintStroke(painter, &undo, b, std::vector{sample(0.75f, 0.75f)}).ok());
  EXPECT_GE(undo.bytes(), 5 * tileBytes(3));
  EXPECT_LT(undo.bytes(), 5 * tileBytes(3) + 2048);
  // Painting region 0 where it is already 1 changes nothing, so it stores nothing and pushes no step.
  ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 0, 0.03f, 1.0f, 1.0f),
                                  std::vector{sample(0.1f, 0.1f)})
                  .ok());
  EXPECT_EQ(undo.undoCount(), 2);
}

// [SECTION] Many steps

TEST(MaskUndo, HundredFiftyStrokesThenUndoHundred) {
  MaskImage mask = mask_test::noiseMask(128, 128, 3, 8);
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  std::mt19937 rng(99);
  std::vector<MaskImage> states{mask}; // states[i] = after i strokes
  const BrushMode modes[] = {BrushMode::kPaint, BrushMode::kErase, BrushMode::kSmooth};
  for (int i = 0; i < 150; ++i) {
    ASSERT_TRUE(
        engine::paintStroke(painter, &undo, brush(modes[i % 3], i % 3, 0.04f, 0.7f, 0.5f), randomStroke(rng)).ok());
    states.push_back(mask);
  }
  ASSERT_EQ(undo.undoCount(), 150);
  for (int i = 149; i >= 50; --i) {
    ASSERT_TRUE(undo.undo());
    ASSERT_TRUE(mask_test::sameBytes(mask, states[i])) << "after undoing back to stroke " << i;
  }
  EXPECT_EQ(undo.undoCount(), 50);
  EXPECT_EQ(undo.redoCount(), 100);
  // Redo half of them, then a new stroke: the rest of the redo history is gone.
  for (int i = 51; i <= 100; ++i) {
    ASSERT_TRUE(undo.redo());
    ASSERT_TRUE(mask_test::sameBytes(mask, states[i])) << "after redoing stroke " << i;
  }
  const MaskImage at100 = mask;
  ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 2, 0.1f, 1.0f, 0.5f),
                                  std::vector{sample(0.5f, 0.5f)})
                  .ok());
  EXPECT_FALSE(undo.canRedo());
  EXPECT_EQ(undo.undoCount(), 101);
  ASSERT_TRUE(undo.undo());
  EXPECT_TRUE(mask_test::sameBytes(mask, at100));
}

TEST(MaskUndo, MemoryCapDropsTheOldestSteps) {
  // Each stroke is one dab in a fresh tile of a 640 x 640 image (10 x 10 tiles), so each step is one tile. A cap
  // of 8.5 tiles keeps the newest 8 steps.
  MaskImage mask = mask_test::oneHotMask(640, 640, 2, 0);
  MaskPainter painter(&mask);
  const std::size_t cap = tileBytes(2) * 17 / 2;
  MaskUndoStack undo(cap);
  std::vector<MaskImage> states{mask};
  const engine::Brush b = brush(BrushMode::kPaint, 1, 0.01f, 1.0f, 1.0f);
  for (int i = 0; i < 30; ++i) {
    const int tx = i % 10, ty = i / 10;
    ASSERT_TRUE(
        engine::paintStroke(painter, &undo, b,
                            std::vector{sample(mask.texelCenterU(tx * 64 + 32), mask.texelCenterV(ty * 64 + 32))})
            .ok());
    states.push_back(mask);
    ASSERT_LE(undo.bytes(), cap) << "after stroke " << i;
  }
  EXPECT_EQ(undo.undoCount(), 8);
  EXPECT_EQ(undo.droppedCount(), 22);
  // Undoing everything that is left gets back to the state after stroke 22: the oldest steps went first.
  while (undo.undo()) {
  }
  EXPECT_TRUE(mask_test::sameBytes(mask, states[22]));
  EXPECT_LE(undo.bytes(), cap);
  // Lowering the cap trims again (the redo steps are history too).
  undo.setMemoryCap(tileBytes(2) * 3);
  EXPECT_LE(undo.bytes(), tileBytes(2) * 3);
  EXPECT_EQ(undo.redoCount(), 2);
}

TEST(MaskUndo, DefaultCapHoldsAtLeastHundredTypicalStrokes) {
  // A 1024 x 1024 mask with 4 regions; a stroke across a tenth of it touches a handful of tiles.
  MaskImage mask = mask_test::oneHotMask(1024, 1024, 4, 0);
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  EXPECT_EQ(undo.memoryCap(), std::size_t{256} << 20);
  std::mt19937 rng(3);
  for (int i = 0; i < 120; ++i)
    ASSERT_TRUE(
        engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 1 + i % 3, 0.03f, 0.8f, 0.5f), randomStroke(rng))
            .ok());
  EXPECT_EQ(undo.undoCount(), 120);
  EXPECT_EQ(undo.droppedCount(), 0);
}

TEST(MaskUndo, StepLimitDropsTheOldest) {
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  MaskPainter painter(&mask);
  MaskUndoStack undo(MaskUndoStack::kDefaultMemoryCap, 5);
  for (int i = 0; i < 8; ++i)
    ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 1, 0.1f, 0.5f, 0.5f),
                                    std::vector{sample(0.1f * i + 0.1f, 0.5f)})
                    .ok());
  EXPECT_EQ(undo.undoCount(), 5);
  EXPECT_EQ(undo.droppedCount(), 3);
}

TEST(MaskUndo, ACommandLargerThanTheCapIsNotKept) {
  MaskImage mask = mask_test::oneHotMask(256, 256, 2, 0);
  MaskPainter painter(&mask);
  MaskUndoStack undo(tileBytes(2) * 2);
  ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 1, 0.01f, 1.0f, 1.0f),
                                  std::vector{sample(0.1f, 0.1f)})
                  .ok());
  ASSERT_EQ(undo.undoCount(), 1);
  // A stroke over the whole image touches 16 tiles: too big to keep, but the paint itself stays.
  ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 1, 1.0f, 1.0f, 1.0f),
                                  std::vector{sample(0.5f, 0.5f)})
                  .ok());
  EXPECT_EQ(undo.undoCount(), 0);
  EXPECT_EQ(undo.bytes(), 0u);
  EXPECT_EQ(mask.at(1, 200, 200), 1.0f);
  EXPECT_TRUE(undo.isModified());
}

// [SECTION] Cancel and rollback

TEST(MaskUndo, CancelRollsBackExactlyAndPushesNothing) {
  MaskImage mask = mask_test::noiseMask(150, 100, 3, 2);
  const MaskImage before = mask;
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  engine::StrokeUndoScope stroke(painter, &undo, brush(BrushMode::kSmooth, 0, 0.1f, 1.0f, 0.5f));
  ASSERT_TRUE(stroke.addSamples(mask_test::line(0.1f, 0.1f, 0.9f, 0.9f, 10)).ok());
  ASSERT_FALSE(mask_test::sameBytes(mask, before));
  painter.takeDirtyRect();
  stroke.cancelStroke();
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
  EXPECT_FALSE(painter.inStroke());
  EXPECT_FALSE(stroke.active());
  EXPECT_EQ(undo.undoCount(), 0);
  EXPECT_EQ(undo.revision(), 0u);
  EXPECT_FALSE(stroke.endStroke());              // ending a cancelled stroke does nothing
  EXPECT_FALSE(painter.takeDirtyRect().empty()); // the rolled-back texels must be re-uploaded
}

TEST(MaskUndo, ScopeDestroyedWithoutEndRollsBack) {
  MaskImage mask = mask_test::noiseMask(128, 128, 2, 6);
  const MaskImage before = mask;
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  {
    engine::StrokeUndoScope stroke(painter, &undo, brush(BrushMode::kPaint, 1, 0.2f, 1.0f, 0.5f));
    ASSERT_TRUE(stroke.addSamples(mask_test::line(0.2f, 0.5f, 0.8f, 0.5f, 5)).ok());
    ASSERT_TRUE(painter.inStroke());
    // e.g. an early return on an error path: no endStroke()
  }
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
  EXPECT_FALSE(painter.inStroke());
  EXPECT_EQ(undo.undoCount(), 0);
  // The painter is usable again.
  ASSERT_TRUE(engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 1, 0.2f, 1.0f, 0.5f),
                                  std::vector{sample(0.5f, 0.5f)})
                  .ok());
  EXPECT_EQ(undo.undoCount(), 1);
}

TEST(MaskUndo, FailedReplayLeavesTheMaskUntouched) {
  MaskImage mask = mask_test::noiseMask(64, 64, 2, 6);
  const MaskImage before = mask;
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  // paintStroke validates the whole batch first, so nothing is painted and nothing is pushed.
  const std::vector<engine::StrokeSample> samples{sample(0.5f, 0.5f), sample(0.6f, 0.5f, -1.0f)};
  const engine::Status status =
      engine::paintStroke(painter, &undo, brush(BrushMode::kPaint, 1, 0.2f, 1.0f, 0.5f), samples);
  EXPECT_FALSE(status.ok());
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
  EXPECT_EQ(undo.undoCount(), 0);

  engine::StrokeUndoScope stroke(painter, &undo, brush(BrushMode::kPaint, 1, 0.2f, 1.0f, 0.5f));
  ASSERT_TRUE(stroke.addSamples(std::span(samples).first(1)).ok());
  EXPECT_FALSE(stroke.addSamples(std::span(samples).subspan(1)).ok());
  stroke.cancelStroke();
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
}

// [SECTION] Revision and saved marker

TEST(MaskUndo, RevisionAndSavedMarkerFollowTheHistory) {
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  int callbacks = 0;
  undo.setChangeCallback([&] { ++callbacks; });
  EXPECT_FALSE(undo.isModified());
  const engine::Brush b = brush(BrushMode::kPaint, 1, 0.1f, 1.0f, 0.5f);
  ASSERT_TRUE(engine::paintStroke(painter, &undo, b, std::vector{sample(0.3f, 0.3f)}).ok());
  EXPECT_EQ(undo.revision(), 1u);
  EXPECT_TRUE(undo.isModified());
  undo.markSaved();
  EXPECT_FALSE(undo.isModified());
  ASSERT_TRUE(engine::paintStroke(painter, &undo, b, std::vector{sample(0.7f, 0.7f)}).ok());
  EXPECT_TRUE(undo.isModified());
  undo.undo(); // back to the saved state
  EXPECT_FALSE(undo.isModified());
  undo.undo(); // before the saved state
  EXPECT_TRUE(undo.isModified());
  undo.redo();
  EXPECT_FALSE(undo.isModified());
  EXPECT_EQ(undo.revision(), 5u);
  EXPECT_EQ(callbacks, 5);
  EXPECT_EQ(undo.undoLabel(), "Paint region 1");
  // Undo past the saved state, then a new stroke: the saved state is unreachable, the document stays modified.
  undo.undo();
  ASSERT_TRUE(engine::paintStroke(painter, &undo, b, std::vector{sample(0.5f, 0.5f)}).ok());
  EXPECT_TRUE(undo.isModified());
  undo.undo();
  EXPECT_TRUE(undo.isModified());
  EXPECT_FALSE(undo.canUndo());
}

TEST(MaskUndo, GenericCommandsShareTheHistory) {
  // An app command (e.g. renaming a region) between two strokes.
  struct Rename final : engine::UndoCommand {
    std::string* name;
    std::string other;
    Rename(std::string* n, std::string before) : name(n), other(std::move(before)) {}
    void undo() override { std::swap(*name, other); }
    void redo() override { std::swap(*name, other); }
    std::size_t bytes() const override { return 1000; }
    std::string label() const override { return "Rename region"; }
  };
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  MaskPainter painter(&mask);
  MaskUndoStack undo;
  std::string name = "jaw";
  const engine::Brush b = brush(BrushMode::kPaint, 1, 0.1f, 1.0f, 0.5f);
  ASSERT_TRUE(engine::paintStroke(painter, &undo, b, std::vector{sample(0.3f, 0.3f)}).ok());
  const MaskImage after_first = mask;
  const std::size_t stroke_bytes = undo.bytes();
  name = "chin";
  undo.pushCommand(std::make_unique<Rename>(&name, "jaw"));
  EXPECT_EQ(undo.bytes(), stroke_bytes + 1000);
  ASSERT_TRUE(engine::paintStroke(painter, &undo, b, std::vector{sample(0.7f, 0.7f)}).ok());
  undo.undo();
  EXPECT_TRUE(mask_test::sameBytes(mask, after_first));
  EXPECT_EQ(undo.undoLabel(), "Rename region");
  undo.undo();
  EXPECT_EQ(name, "jaw");
  EXPECT_TRUE(undo.takeDirtyRect().x1 > 0); // the stroke's tiles; the rename adds nothing
  undo.redo();
  EXPECT_EQ(name, "chin");
}
