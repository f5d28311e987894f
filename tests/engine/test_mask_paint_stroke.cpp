// Strokes as a whole: dab spacing along fast moves, mirror painting, dirty rectangles, clipping at the border.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "engine/paint/mask_painter.h"
#include "engine/paint/paint_stroke.h"
#include "engine/paint/stroke_undo_scope.h"
#include "mask_paint_fixtures.h"

using engine::BrushMode;
using engine::MaskImage;
using engine::MaskPainter;
using mask_test::brush;
using mask_test::sample;

namespace {

// Distance in UV from texel (x, y)'s centre to the segment (u0, v0) - (u1, v1).
float distanceToSegment(const MaskImage& mask, int x, int y, float u0, float v0, float u1, float v1) {
  const Eigen::Vector2f p(mask.texelCenterU(x), mask.texelCenterV(y)), a(u0, v0), b(u1, v1);
  const float f = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0f, 1.0f);
  return (p - (a + f * (b - a))).norm();
}

} // namespace

// [SECTION] Spacing

TEST(MaskPaintStroke, FastStrokeLeavesNoGaps) {
  // A fast flick: only two samples, 0.8 UV apart, with a radius of 0.02 UV (2.6 texels). The dabs between them
  // must cover everything within the radius of the segment:
  //
  //   ......................................     before: only the two sample dabs would be painted
  //   .oo..............................oo...
  //   ......................................
  //   ......................................     after: one continuous band
  //   .oooooooooooooooooooooooooooooooooooo.
  MaskImage mask = mask_test::oneHotMask(128, 128, 2, 0);
  MaskPainter painter(&mask);
  const float radius = 0.02f;
  const std::vector<engine::StrokeSample> flick{sample(0.1f, 0.5f), sample(0.9f, 0.3f)};
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, radius, 1.0f, 1.0f), flick).ok());
  int covered = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float d = distanceToSegment(mask, x, y, 0.1f, 0.5f, 0.9f, 0.3f);
      // Dabs every 0.25 radius cover all points within sqrt(1 - 0.125^2) = 0.992 radius of the path.
      if (d < 0.95f * radius) {
        ASSERT_EQ(mask.at(1, x, y), 1.0f) << "gap at texel " << x << ", " << y;
        ++covered;
      }
      if (d > 1.001f * radius) {
        ASSERT_EQ(mask.at(1, x, y), 0.0f) << "paint beyond the radius at " << x << ", " << y;
      }
    }
  EXPECT_GT(covered, 300); // the band is about 106 texels long and 4-5 wide
}

TEST(MaskPaintStroke, WideSpacingLeavesGapsSoTheCheckAboveCanFail) {
  MaskImage mask = mask_test::oneHotMask(128, 128, 2, 0);
  MaskPainter painter(&mask);
  const std::vector<engine::StrokeSample> flick{sample(0.1f, 0.5f), sample(0.9f, 0.5f)};
  // Spacing 5 radii: dabs 0.1 UV apart with a 0.02 radius.
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.02f, 1.0f, 1.0f, 5.0f), flick).ok());
  int gaps = 0;
  for (int x = mask.texelX(0.1f); x <= mask.texelX(0.9f); ++x)
    gaps += mask.at(1, x, 64) == 0.0f;
  EXPECT_GT(gaps, 50);
}

TEST(MaskPaintStroke, SplittingSamplesAcrossCallsGivesTheSameStroke) {
  // The leftover distance to the next dab carries across addSamples calls, so frames do not change the result.
  const auto samples = mask_test::line(0.15f, 0.2f, 0.85f, 0.75f, 17);
  const engine::Brush b = brush(BrushMode::kSmooth, 0, 0.05f, 0.8f, 0.3f, 0.3f);
  MaskImage whole = mask_test::noiseMask(128, 128, 3, 1);
  MaskImage split = whole;
  MaskPainter whole_painter(&whole);
  ASSERT_TRUE(engine::paintStroke(whole_painter, nullptr, b, samples).ok());
  MaskPainter split_painter(&split);
  engine::StrokeUndoScope stroke(split_painter, nullptr, b);
  for (const engine::StrokeSample& s : samples)
    ASSERT_TRUE(stroke.addSamples(std::span(&s, 1)).ok());
  stroke.endStroke();
  EXPECT_TRUE(mask_test::sameBytes(whole, split));
}

TEST(MaskPaintStroke, ResultDoesNotDependOnSpacingInsideTheBand) {
  // Opacity semantics: with a hard brush every texel well inside the band gets exactly the strength, whatever
  // the spacing (as long as dabs overlap).
  for (float spacing : {0.05f, 0.25f, 1.0f}) {
    MaskImage mask = mask_test::oneHotMask(128, 128, 2, 0);
    MaskPainter painter(&mask);
    const std::vector<engine::StrokeSample> flick{sample(0.2f, 0.5f), sample(0.8f, 0.5f)};
    ASSERT_TRUE(
        engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.04f, 0.6f, 1.0f, spacing), flick).ok());
    for (int x = mask.texelX(0.2f); x <= mask.texelX(0.8f); ++x)
      ASSERT_NEAR(mask.at(1, x, 64), 0.6f, 1e-6f) << "spacing " << spacing << ", x " << x;
  }
}

// [SECTION] Mirror

TEST(MaskPaintStroke, MirrorPaintingIsExactlySymmetricAboutTheMiddle) {
  MaskImage mask = mask_test::oneHotMask(128, 128, 3, 0);
  MaskPainter painter(&mask);
  ASSERT_TRUE(painter.setMirror(true).ok());
  // A stroke on the left half, and one that crosses the axis so the two copies overlap.
  const auto left = mask_test::line(0.1f, 0.2f, 0.4f, 0.7f, 9);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.05f, 0.8f, 0.3f), left).ok());
  const auto across = mask_test::line(0.35f, 0.85f, 0.58f, 0.8f, 5);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 2, 0.04f, 0.6f, 0.7f), across).ok());
  int painted_right = 0;
  for (int r = 0; r < 3; ++r)
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) {
        ASSERT_EQ(mask.at(r, x, y), mask.at(r, 127 - x, y)) << "region " << r << " texel " << x << ", " << y;
        painted_right += r == 1 && x >= 64 && mask.at(1, x, y) > 0.0f;
      }
  EXPECT_GT(painted_right, 200);
}

TEST(MaskPaintStroke, WithoutMirrorTheOtherHalfIsUntouched) {
  MaskImage mask = mask_test::oneHotMask(128, 128, 2, 0);
  MaskPainter painter(&mask);
  const auto left = mask_test::line(0.1f, 0.2f, 0.4f, 0.7f, 9);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.05f, 0.8f, 0.3f), left).ok());
  for (int y = 0; y < 128; ++y)
    for (int x = 64; x < 128; ++x)
      ASSERT_EQ(mask.at(1, x, y), 0.0f);
}

TEST(MaskPaintStroke, MirrorAboutAnotherAxis) {
  // Axis u = 0.25 on 128 texels: column x mirrors to column 63 - x. Off the central axis the mirrored dab is
  // placed geometrically, so the match is up to float rounding (a soft brush keeps the edge continuous).
  MaskImage mask = mask_test::oneHotMask(128, 64, 2, 0);
  MaskPainter painter(&mask);
  ASSERT_TRUE(painter.setMirror(true, 0.25f).ok());
  const auto stroke = mask_test::line(0.05f, 0.3f, 0.2f, 0.6f, 6);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.06f, 1.0f, 0.0f), stroke).ok());
  float painted = 0.0f;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_NEAR(mask.at(1, x, y), mask.at(1, 63 - x, y), 1e-4f) << x << ", " << y;
      painted += mask.at(1, 63 - x, y) * (63 - x >= 32);
    }
  EXPECT_GT(painted, 20.0f);
  for (int y = 0; y < 64; ++y)
    for (int x = 80; x < 128; ++x)
      ASSERT_EQ(mask.at(1, x, y), 0.0f); // beyond both copies
}

// [SECTION] Dirty rects

TEST(MaskPaintStroke, DirtyRectCoversEveryChangedTexel) {
  const BrushMode modes[] = {BrushMode::kPaint, BrushMode::kErase, BrushMode::kSmooth, BrushMode::kFill};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coordinate(0.0f, 1.0f);
  for (BrushMode mode : modes)
    for (bool mirror : {false, true}) {
      MaskImage mask = mask_test::noiseMask(200, 150, 3, 9);
      MaskPainter painter(&mask);
      ASSERT_TRUE(painter.setMirror(mirror, mirror ? 0.4f : 0.5f).ok());
      for (int stroke = 0; stroke < 4; ++stroke) {
        const MaskImage before = mask;
        const auto samples = mask_test::line(coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng), 3);
        engine::Brush b = brush(mode, stroke % 3, 0.05f, 0.9f, 0.5f);
        b.fill_tolerance = 0.3f;
        ASSERT_TRUE(engine::paintStroke(painter, nullptr, b, samples).ok());
        const engine::TexelRect changed = mask_test::changedTexels(before, mask);
        const engine::TexelRect dirty = painter.takeDirtyRect();
        if (mode != BrushMode::kFill) {
          ASSERT_FALSE(changed.empty()) << "mode " << static_cast<int>(mode);
        }
        if (changed.empty()) continue;
        EXPECT_TRUE(dirty.contains(changed.x0, changed.y0) && dirty.contains(changed.x1 - 1, changed.y1 - 1))
            << "mode " << static_cast<int>(mode) << " mirror " << mirror << ": dirty [" << dirty.x0 << ", " << dirty.x1
            << ") x [" << dirty.y0 << ", " << dirty.y1 << ") misses changed [" << changed.x0 << ", " << changed.x1
            << ") x [" << changed.y0 << ", " << changed.y1 << ")";
        EXPECT_TRUE(painter.takeDirtyRect().empty()); // taking resets it
      }
    }
}

TEST(MaskPaintStroke, DirtyRectOfOneDabIsTheDab) {
  // Radius 0.05 on 256 texels is 12.8 texels, so one dab at texel (100, 40) dirties x, y within +-12 of it.
  MaskImage mask = mask_test::oneHotMask(256, 256, 2, 0);
  MaskPainter painter(&mask);
  const std::vector<engine::StrokeSample> dab{sample(mask.texelCenterU(100), mask.texelCenterV(40))};
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.05f, 1.0f, 1.0f), dab).ok());
  const engine::TexelRect dirty = painter.takeDirtyRect();
  EXPECT_EQ(dirty.x0, 88);
  EXPECT_EQ(dirty.x1, 113);
  EXPECT_EQ(dirty.y0, 28);
  EXPECT_EQ(dirty.y1, 53);
}

TEST(MaskPaintStroke, RevisionCountsChangesDuringAStroke) {
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  MaskPainter painter(&mask);
  engine::StrokeUndoScope stroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.05f, 1.0f, 1.0f));
  const std::uint64_t start = painter.revision();
  ASSERT_TRUE(stroke.addSamples(std::vector<engine::StrokeSample>{sample(0.5f, 0.5f)}).ok());
  EXPECT_EQ(painter.revision(), start + 1);
  ASSERT_TRUE(stroke.addSamples(std::vector<engine::StrokeSample>{sample(2.0f, 2.0f)}).ok());
  // The path from (0.5, 0.5) toward (2, 2) still crosses the image, so it paints; a sample far away alone does not.
  EXPECT_EQ(painter.revision(), start + 2);
  ASSERT_TRUE(stroke.addSamples(std::vector<engine::StrokeSample>{sample(3.0f, 3.0f)}).ok());
  EXPECT_EQ(painter.revision(), start + 2);
  stroke.endStroke();
}

// [SECTION] Border

TEST(MaskPaintStroke, DabsAreClippedAtTheImageBorder) {
  // Dabs centred just outside each corner paint only the corner texels; a dab far outside paints nothing.
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  MaskPainter painter(&mask);
  const std::vector<engine::StrokeSample> corners{sample(-0.01f, -0.01f), sample(1.01f, 1.01f)};
  for (const engine::StrokeSample& s : corners)
    ASSERT_TRUE(
        engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.05f, 1.0f, 1.0f), std::span(&s, 1)).ok());
  EXPECT_EQ(mask.at(1, 0, 63), 1.0f); // u = 0, v = 0 is the bottom-left texel
  EXPECT_EQ(mask.at(1, 63, 0), 1.0f);
  EXPECT_EQ(mask.at(1, 0, 0), 0.0f);
  EXPECT_EQ(mask.at(1, 32, 32), 0.0f);
  const MaskImage before = mask;
  engine::StrokeUndoScope far(painter, nullptr, brush(BrushMode::kPaint, 1, 0.05f, 1.0f, 1.0f));
  ASSERT_TRUE(far.addSamples(std::vector<engine::StrokeSample>{sample(5.0f, -3.0f), sample(1e30f, 7.0f)}).ok());
  EXPECT_FALSE(far.endStroke()); // nothing changed, nothing to undo
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
}
