// The fill (paint bucket) brush on hand-drawn masks. In the sketches each character is one texel, the first row is
// the top of the image: '.' = region 0, '#' = region 1, '2' = region 2, 'S' = region 0 and the seed texel,
// 'T' = region 1 and the seed texel, 'a' = (0.95, 0.05, 0), a soft region-0 texel.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/paint/mask_painter.h"
#include "engine/paint/paint_stroke.h"
#include "mask_paint_fixtures.h"

using engine::BrushMode;
using engine::MaskImage;
using engine::MaskPainter;
using mask_test::brush;
using mask_test::sample;

namespace {

struct Sketch {
  MaskImage mask;
  std::vector<engine::StrokeSample> seeds; // one sample at the centre of each 'S'
};

Sketch fromAscii(const std::vector<std::string>& rows) {
  Sketch sketch;
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  sketch.mask = MaskImage(w, h, 3, 0.0f);
  for (int y = 0; y < h; ++y) {
    EXPECT_EQ(static_cast<int>(rows[y].size()), w) << "sketch row " << y;
    for (int x = 0; x < w; ++x) {
      switch (rows[y][x]) {
      case '#':
        sketch.mask.at(1, x, y) = 1.0f;
        break;
      case '2':
        sketch.mask.at(2, x, y) = 1.0f;
        break;
      case 'a':
        sketch.mask.at(0, x, y) = 0.95f;
        sketch.mask.at(1, x, y) = 0.05f;
        break;
      case 'S':
      case 'T':
        sketch.seeds.push_back(sample(sketch.mask.texelCenterU(x), sketch.mask.texelCenterV(y)));
        sketch.mask.at(rows[y][x] == 'S' ? 0 : 1, x, y) = 1.0f;
        break;
      default:
        sketch.mask.at(0, x, y) = 1.0f;
        break;
      }
    }
  }
  return sketch;
}

// Fills region 2 from every 'S' of `before` and checks the result against `after` ('S' reads as '.').
void expectFill(const std::vector<std::string>& before, const std::vector<std::string>& after, float tolerance = 0.1f,
                bool mirror = false) {
  Sketch sketch = fromAscii(before);
  Sketch expected = fromAscii(after);
  MaskPainter painter(&sketch.mask);
  ASSERT_TRUE(painter.setMirror(mirror).ok());
  engine::Brush b = brush(BrushMode::kFill, 2, 0.01f, 1.0f, 1.0f);
  b.fill_tolerance = tolerance;
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, b, sketch.seeds).ok());
  for (int y = 0; y < sketch.mask.height; ++y)
    for (int x = 0; x < sketch.mask.width; ++x)
      for (int r = 0; r < 3; ++r)
        EXPECT_NEAR(sketch.mask.at(r, x, y), expected.mask.at(r, x, y), 1e-6f)
            << "texel " << x << ", " << y << " region " << r << " (sketch '" << before[y][x] << "' -> '" << after[y][x]
            << "')";
}

} // namespace

TEST(MaskPaintFill, FillsAClosedRegionAndStopsAtItsBoundary) {
  expectFill(
      {
          "............",
          ".######.....",
          ".#....#.....",
          ".#.S..#.....",
          ".#....#.....",
          ".######.....",
          "............",
      },
      {
          "............",
          ".######.....",
          ".#2222#.....",
          ".#2222#.....",
          ".#2222#.....",
          ".######.....",
          "............",
      });
}

TEST(MaskPaintFill, LeaksThroughAGapInTheBoundary) {
  expectFill(
      {
          "........",
          ".######.",
          ".#....#.",
          ".#.S....",
          ".######.",
          "........",
      },
      {
          "22222222",
          "2######2",
          "2#2222#2",
          "2#222222",
          "2######2",
          "22222222",
      });
}

TEST(MaskPaintFill, ADiagonalLineStopsTheFill) {
  // The fill spreads to the 4 neighbours only, so a one-texel 8-connected diagonal is a closed wall.
  expectFill(
      {
          "S..#....",
          "..#.....",
          ".#......",
          "#.......",
      },
      {
          "222#....",
          "22#.....",
          "2#......",
          "#.......",
      });
}

TEST(MaskPaintFill, FillingTheBoundaryRegionFillsOnlyTheWall) {
  // Seeding on the wall fills the wall (the connected texels like the seed), not what it encloses.
  expectFill(
      {
          "......",
          ".#T##.",
          ".#..#.",
          ".####.",
          "......",
      },
      {
          "......",
          ".2222.",
          ".2..2.",
          ".2222.",
          "......",
      });
}

TEST(MaskPaintFill, ToleranceDecidesWhetherSoftTexelsJoin) {
  const std::vector<std::string> before{
      "S.aa.",
      "..aa.",
      "#####",
      ".....",
  };
  // |0.95 - 1| = 0.05 per region: inside a tolerance of 0.1, outside 0.01 (and then the '.' column on the right is
  // cut off from the seed by the soft texels and the wall).
  expectFill(before,
             {
                 "22222",
                 "22222",
                 "#####",
                 ".....",
             },
             0.1f);
  expectFill(before,
             {
                 "22aa.",
                 "22aa.",
                 "#####",
                 ".....",
             },
             0.01f);
}

TEST(MaskPaintFill, MirroredFillFillsTheMirroredCell) {
  expectFill(
      {
          ".###....###.",
          ".#S#....#.#.",
          ".###....###.",
      },
      {
          ".###....###.",
          ".#2#....#2#.",
          ".###....###.",
      },
      0.1f, true);
}

TEST(MaskPaintFill, PartialStrengthBlendsAndDraggingDoesNotBuildUp) {
  // Strength 0.5 moves each texel half way to region 2; dragging the bucket around inside the same area (many
  // samples) judges similarity on the values before the stroke, so it stays at 0.5.
  Sketch sketch = fromAscii({
      "......",
      ".####.",
      ".#..#.",
      ".####.",
  });
  MaskPainter painter(&sketch.mask);
  std::vector<engine::StrokeSample> drag;
  for (int i = 0; i < 6; ++i)
    drag.push_back(sample(sketch.mask.texelCenterU(i % 6), sketch.mask.texelCenterV(0)));
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kFill, 2, 0.01f, 0.5f, 1.0f), drag).ok());
  EXPECT_NEAR(sketch.mask.at(2, 0, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(sketch.mask.at(0, 0, 3), 0.5f, 1e-6f); // the outside ring of '.' is one connected area
  EXPECT_NEAR(sketch.mask.at(2, 2, 2), 0.0f, 1e-6f); // the enclosed cell is not connected to it
  EXPECT_NEAR(sketch.mask.at(1, 1, 1), 1.0f, 1e-6f); // the wall is untouched
}

TEST(MaskPaintFill, SeedOutsideTheImageFillsNothing) {
  Sketch sketch = fromAscii({"....", "...."});
  const MaskImage before = sketch.mask;
  MaskPainter painter(&sketch.mask);
  const std::vector<engine::StrokeSample> outside{sample(1.2f, 0.5f), sample(-0.1f, 0.5f)};
  ASSERT_TRUE(engine::paintStroke(painter, nullptr, brush(BrushMode::kFill, 2, 0.01f, 1.0f, 1.0f), outside).ok());
  EXPECT_TRUE(mask_test::sameBytes(sketch.mask, before));
}
