// Brush modes on small inline masks: paint, erase, smooth, their normalization, and brush/sample validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "engine/paint/brush.h"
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

// One dab at the centre of texel (x, y).
engine::StrokeSample atTexel(const MaskImage& mask, int x, int y, float pressure = 1.0f) {
  return sample(mask.texelCenterU(x), mask.texelCenterV(y), pressure);
}

void paintOne(MaskImage& mask, const engine::Brush& b, const engine::StrokeSample& s) {
  MaskPainter painter(&mask);
  const std::vector<engine::StrokeSample> samples{s};
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, b, samples).ok());
}

} // namespace

// [SECTION] Falloff

TEST(BrushFalloff, HardnessShapesTheEdge) {
  engine::Brush b;
  b.hardness = 1.0f; // hard edge: full weight right up to the radius
  EXPECT_EQ(b.falloff(0.0f), 1.0f);
  EXPECT_EQ(b.falloff(0.999f), 1.0f);
  EXPECT_EQ(b.falloff(1.0f), 0.0f);
  b.hardness = 0.0f; // soft: 1 - smoothstep(t), 0.5 half way
  EXPECT_EQ(b.falloff(0.0f), 1.0f);
  EXPECT_NEAR(b.falloff(0.5f), 0.5f, 1e-6f);
  EXPECT_NEAR(b.falloff(0.25f), 1.0f - (0.0625f * 2.5f), 1e-6f); // 1 - (3 t^2 - 2 t^3)
  b.hardness = 0.5f;
  EXPECT_EQ(b.falloff(0.4f), 1.0f);
  EXPECT_NEAR(b.falloff(0.75f), 0.5f, 1e-6f);
  float previous = 2.0f;
  for (float t = 0.0f; t <= 1.2f; t += 0.01f) {
    EXPECT_LE(b.falloff(t), previous) << "falloff must not increase, t = " << t;
    previous = b.falloff(t);
  }
}

// [SECTION] Paint and erase

TEST(MaskPaint, PaintRaisesTargetAndLowersOthersProportionally) {
  // Every texel starts at (0.5, 0.3, 0.2); painting region 2 at strength 0.5 gives
  // (1 - 0.5) * (0.5, 0.3, 0.2) + 0.5 * (0, 0, 1) = (0.25, 0.15, 0.6): the others keep their 5:3 ratio.
  MaskImage mask = mask_test::constantMask(128, 128, {0.5f, 0.3f, 0.2f});
  paintOne(mask, brush(BrushMode::kPaint, 2, 0.05f, 0.5f, 1.0f), atTexel(mask, 64, 64));
  EXPECT_NEAR(mask.at(0, 64, 64), 0.25f, 1e-6f);
  EXPECT_NEAR(mask.at(1, 64, 64), 0.15f, 1e-6f);
  EXPECT_NEAR(mask.at(2, 64, 64), 0.60f, 1e-6f);
  // Radius 0.05 UV = 6.4 texels: 6 texels away is inside, 7 is outside and untouched.
  EXPECT_NEAR(mask.at(2, 70, 64), 0.60f, 1e-6f);
  EXPECT_EQ(mask.at(2, 71, 64), 0.2f);
  EXPECT_EQ(mask.at(0, 0, 0), 0.5f);
  EXPECT_LE(mask_test::maxSumError(mask), 1e-6);
}

TEST(MaskPaint, PressureScalesStrength) {
  MaskImage mask = mask_test::oneHotMask(64, 64, 2, 0);
  paintOne(mask, brush(BrushMode::kPaint, 1, 0.05f, 1.0f, 1.0f), atTexel(mask, 32, 32, 0.25f));
  EXPECT_NEAR(mask.at(1, 32, 32), 0.25f, 1e-6f);
  EXPECT_NEAR(mask.at(0, 32, 32), 0.75f, 1e-6f);
}

TEST(MaskPaint, SampleRadiusOverridesBrushRadius) {
  MaskImage mask = mask_test::oneHotMask(100, 100, 2, 0);
  MaskPainter painter(&mask);
  engine::StrokeSample s = sample(0.505f, 0.495f); // centre of texel (50, 50)
  s.radius = 0.1f;                                 // 10 texels, brush says 2
  const std::vector<engine::StrokeSample> samples{s};
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.02f, 1.0f, 1.0f), samples).ok());
  EXPECT_EQ(mask.at(1, 59, 50), 1.0f);
  EXPECT_EQ(mask.at(1, 61, 50), 0.0f); // 11 texels away
}

TEST(MaskPaint, DabIsACircleInUvOnANonSquareImage) {
  // 200 x 100 texels: radius 0.1 UV spans 20 texels across and 10 down from the centre.
  MaskImage mask = mask_test::oneHotMask(200, 100, 2, 0);
  paintOne(mask, brush(BrushMode::kPaint, 1, 0.1f, 1.0f, 1.0f), sample(0.5f, 0.5f));
  int across = 0, down = 0;
  for (int x = 0; x < 200; ++x)
    across += mask.at(1, x, 50) > 0.5f;
  for (int y = 0; y < 100; ++y)
    down += mask.at(1, 100, y) > 0.5f;
  EXPECT_EQ(across, 40);
  EXPECT_EQ(down, 20);
}

TEST(MaskPaint, OverlappingDabsDoNotBuildUpWithinAStroke) {
  // Three passes over the same line at strength 0.5 still give 0.5 on the line: strength is an opacity.
  MaskImage mask = mask_test::oneHotMask(128, 128, 2, 0);
  MaskPainter painter(&mask);
  std::vector<engine::StrokeSample> samples = mask_test::line(0.2f, 0.5f, 0.8f, 0.5f, 10);
  const std::vector<engine::StrokeSample> back = mask_test::line(0.8f, 0.5f, 0.2f, 0.5f, 10);
  samples.insert(samples.end(), back.begin(), back.end());
  samples.insert(samples.end(), samples.begin(), samples.begin() + 10);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.03f, 0.5f, 0.8f), samples).ok());
  for (int x = 30; x < 98; ++x)
    EXPECT_NEAR(mask.at(1, x, 64), 0.5f, 1e-6f) << "x = " << x;
  // A second stroke is a new opacity pass: 0.5 + 0.5 * 0.5.
  const std::vector<engine::StrokeSample> again = mask_test::line(0.2f, 0.5f, 0.8f, 0.5f, 10);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.03f, 0.5f, 0.8f), again).ok());
  EXPECT_NEAR(mask.at(1, 64, 64), 0.75f, 1e-6f);
}

TEST(MaskPaint, EraseGivesTheShareToTheOthersProportionally) {
  // (0.5, 0.3, 0.2), erase region 0 at strength 1: (0, 0.3 / 0.5, 0.2 / 0.5) = (0, 0.6, 0.4).
  MaskImage mask = mask_test::constantMask(64, 64, {0.5f, 0.3f, 0.2f});
  paintOne(mask, brush(BrushMode::kErase, 0, 0.05f, 1.0f, 1.0f), atTexel(mask, 32, 32));
  EXPECT_NEAR(mask.at(0, 32, 32), 0.0f, 1e-6f);
  EXPECT_NEAR(mask.at(1, 32, 32), 0.6f, 1e-6f);
  EXPECT_NEAR(mask.at(2, 32, 32), 0.4f, 1e-6f);
  // At strength 0.5: region 0 halves to 0.25 and the removed 0.25 splits 3:2, giving (0.25, 0.45, 0.3).
  MaskImage half = mask_test::constantMask(64, 64, {0.5f, 0.3f, 0.2f});
  paintOne(half, brush(BrushMode::kErase, 0, 0.05f, 0.5f, 1.0f), atTexel(half, 32, 32));
  EXPECT_NEAR(half.at(0, 32, 32), 0.25f, 1e-6f);
  EXPECT_NEAR(half.at(1, 32, 32), 0.45f, 1e-6f);
  EXPECT_NEAR(half.at(2, 32, 32), 0.30f, 1e-6f);
}

TEST(MaskPaint, EraseWhereAllOthersAreZeroSharesEqually) {
  // (1, 0, 0): nothing to be proportional to, so regions 1 and 2 get half each.
  MaskImage mask = mask_test::oneHotMask(64, 64, 3, 0);
  paintOne(mask, brush(BrushMode::kErase, 0, 0.05f, 1.0f, 1.0f), atTexel(mask, 10, 10));
  EXPECT_NEAR(mask.at(0, 10, 10), 0.0f, 1e-6f);
  EXPECT_NEAR(mask.at(1, 10, 10), 0.5f, 1e-6f);
  EXPECT_NEAR(mask.at(2, 10, 10), 0.5f, 1e-6f);
}

TEST(MaskPaint, EraseOnAOneRegionMaskChangesNothing) {
  MaskImage mask = mask_test::oneHotMask(32, 32, 1, 0);
  const MaskImage before = mask;
  paintOne(mask, brush(BrushMode::kErase, 0, 0.2f, 1.0f, 1.0f), sample(0.5f, 0.5f));
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
}

// [SECTION] Smooth

namespace {

// Variance of region `r` over the texels within `reach` UV of the segment v = 0.5, u in [u0, u1].
double varianceNearLine(const MaskImage& mask, int r, float u0, float u1, float reach) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      const float u = mask.texelCenterU(x), v = mask.texelCenterV(y);
      if (u < u0 || u > u1 || std::fabs(v - 0.5f) > reach) continue;
      sum += mask.at(r, x, y);
      sum2 += mask.at(r, x, y) * mask.at(r, x, y);
      ++n;
    }
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

} // namespace

TEST(MaskPaint, SmoothReducesVarianceAndLeavesTheRestAlone) {
  MaskImage mask = mask_test::noiseMask(128, 128, 3, 7);
  const MaskImage before = mask;
  MaskPainter painter(&mask);
  const float radius = 0.08f;
  const auto samples = mask_test::line(0.3f, 0.5f, 0.7f, 0.5f, 8);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kSmooth, 0, radius, 1.0f, 0.5f), samples).ok());
  for (int r = 0; r < 3; ++r) {
    const double var_before = varianceNearLine(before, r, 0.3f, 0.7f, 0.5f * radius);
    const double var_after = varianceNearLine(mask, r, 0.3f, 0.7f, 0.5f * radius);
    EXPECT_LT(var_after, 0.25 * var_before) << "region " << r;
  }
  EXPECT_LE(mask_test::maxSumError(mask), 1e-6);
  // Texels farther than the radius from the stroke keep their exact values.
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float u = mask.texelCenterU(x), v = mask.texelCenterV(y);
      const float du = std::max({0.3f - u, u - 0.7f, 0.0f}), dv = v - 0.5f;
      if (std::sqrt(du * du + dv * dv) <= radius + 1e-4f) continue;
      for (int r = 0; r < 3; ++r)
        ASSERT_EQ(mask.at(r, x, y), before.at(r, x, y)) << x << ", " << y;
    }
}

TEST(MaskPaint, SmoothOfAConstantMaskChangesNothingMeasurable) {
  MaskImage mask = mask_test::constantMask(64, 64, {0.5f, 0.25f, 0.25f});
  paintOne(mask, brush(BrushMode::kSmooth, 0, 0.2f, 1.0f, 0.0f), sample(0.5f, 0.5f));
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 64 * 64; ++i)
      ASSERT_NEAR(mask.plane(r)[i], r == 0 ? 0.5f : 0.25f, 1e-6f);
}

// [SECTION] Normalization in every mode

TEST(MaskPaint, EveryModeKeepsTheMaskNormalized) {
  const BrushMode modes[] = {BrushMode::kPaint, BrushMode::kErase, BrushMode::kSmooth, BrushMode::kFill};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coordinate(-0.1f, 1.1f);
  for (BrushMode mode : modes) {
    MaskImage mask = mask_test::noiseMask(128, 96, 3, 3);
    MaskPainter painter(&mask);
    ASSERT_TRUE(painter.setMirror(true).ok());
    for (int stroke = 0; stroke < 6; ++stroke) {
      std::vector<engine::StrokeSample> samples;
      for (int i = 0; i < 5; ++i)
        samples.push_back(sample(coordinate(rng), coordinate(rng), 0.3f + 0.1f * i));
      engine::Brush b = brush(mode, stroke % 3, 0.04f + 0.02f * stroke, 0.9f, 0.2f * stroke);
      b.fill_tolerance = 0.5f; // noise: a wide tolerance so the bucket spreads
      ASSERT_TRUE(engine::paintStroke(painter, nullptr, b, samples).ok());
      ASSERT_LE(mask_test::maxSumError(mask), 1e-6) << "mode " << static_cast<int>(mode) << ", stroke " << stroke;
    }
    for (float value : mask.data)
      ASSERT_TRUE(value >= 0.0f && value <= 1.0f) << value;
  }
}

// [SECTION] Validation

TEST(MaskPaint, BadBrushIsRejectedWithTheFieldAndValue) {
  MaskImage mask = mask_test::oneHotMask(32, 32, 3, 0);
  MaskPainter painter(&mask);
  struct Case {
    engine::Brush b;
    const char* text;
  };
  std::vector<Case> cases;
  engine::Brush b;
  b.strength = 1.5f;
  cases.push_back({b, "brush strength 1.5 is outside [0, 1]"});
  b = {};
  b.region = 3;
  cases.push_back({b, "brush region 3 is outside [0, 3)"});
  b = {};
  b.radius = 0.0f;
  cases.push_back({b, "brush radius 0 is outside (0, 1]"});
  b = {};
  b.hardness = NAN;
  cases.push_back({b, "brush hardness nan"});
  b = {};
  b.spacing = 0.0f;
  cases.push_back({b, "brush spacing 0 is outside [0.01, 10]"});
  b = {};
  b.fill_tolerance = -0.5f;
  cases.push_back({b, "brush fill_tolerance -0.5"});
  for (const Case& c : cases) {
    engine::StrokeUndoScope stroke(painter, nullptr, c.b);
    EXPECT_FALSE(stroke.status().ok());
    EXPECT_NE(stroke.status().message.find(c.text), std::string::npos) << stroke.status().message;
    EXPECT_FALSE(stroke.active());
    EXPECT_FALSE(painter.inStroke());
    EXPECT_FALSE(stroke.addSamples(std::vector<engine::StrokeSample>{sample(0.5f, 0.5f)}).ok());
  }
  // Smooth has no target region, so any region index is fine for it.
  engine::Brush smooth = brush(BrushMode::kSmooth, 7, 0.1f, 1.0f, 0.5f);
  EXPECT_TRUE(smooth.validate(3).ok());
}

TEST(MaskPaint, BadSampleIsRejectedAndNothingOfTheBatchIsPainted) {
  MaskImage mask = mask_test::oneHotMask(32, 32, 2, 0);
  const MaskImage before = mask;
  MaskPainter painter(&mask);
  engine::StrokeUndoScope stroke(painter, nullptr, brush(BrushMode::kPaint, 1, 0.1f, 1.0f, 1.0f));
  std::vector<engine::StrokeSample> samples{sample(0.5f, 0.5f), sample(0.6f, 0.5f, 1.5f)};
  engine::Status status = stroke.addSamples(samples);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message.find("stroke sample 1 has pressure 1.5 outside [0, 1]"), std::string::npos)
      << status.message;
  samples = {sample(0.5f, NAN)};
  status = stroke.addSamples(samples);
  EXPECT_NE(status.message.find("stroke sample 0 has a non-finite uv"), std::string::npos) << status.message;
  samples = {sample(0.5f, 0.5f, 1.0f, -0.1f)};
  status = stroke.addSamples(samples);
  EXPECT_NE(status.message.find("stroke sample 0 has radius -0.1"), std::string::npos) << status.message;
  EXPECT_TRUE(mask_test::sameBytes(mask, before));
  EXPECT_TRUE(stroke.active()); // the stroke stays open for good samples
  EXPECT_TRUE(stroke.samples().empty());
}

TEST(MaskPaint, BadMirrorAxisIsRejected) {
  MaskImage mask = mask_test::oneHotMask(8, 8, 2, 0);
  MaskPainter painter(&mask);
  const engine::Status status = painter.setMirror(true, 1.5f);
  EXPECT_NE(status.message.find("mirror axis u = 1.5 is outside [0, 1]"), std::string::npos) << status.message;
  EXPECT_FALSE(painter.mirrorEnabled());
}

TEST(MaskPaint, RecordedStrokeReplaysIdentically) {
  MaskImage live = mask_test::noiseMask(96, 96, 3, 5);
  MaskImage replay = live;
  const engine::Brush b = brush(BrushMode::kPaint, 2, 0.05f, 0.7f, 0.4f);
  std::vector<engine::StrokeSample> recorded;
  {
    MaskPainter painter(&live);
    engine::StrokeUndoScope stroke(painter, nullptr, b);
    // The studio adds a few samples per frame.
    const auto samples = mask_test::line(0.1f, 0.2f, 0.9f, 0.7f, 12);
    for (std::size_t i = 0; i < samples.size(); i += 3)
      ASSERT_TRUE(stroke.addSamples(std::span(samples).subspan(i, std::min<std::size_t>(3, samples.size() - i))).ok());
    recorded = stroke.samples();
    stroke.endStroke();
  }
  MaskPainter painter(&replay);
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, b, recorded).ok());
  EXPECT_TRUE(mask_test::sameBytes(live, replay));
}
