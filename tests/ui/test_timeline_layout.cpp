// The scrub bar's layout: the legend, the curves and the tick numbers in bands of their own (before, the numbers and
// the legend were drawn over the curves), and tick numbers that never overlap or run past the right edge (before,
// one tick a second at any width: on a narrow timeline or a long take the numbers ran into each other, and the last
// one was cut off at the edge).
#include <gtest/gtest.h>

#include <cmath>

#include "panels/timeline_layout.h"

namespace {

TEST(TimelineLayout, LegendCurvesAndNumbersHaveBandsOfTheirOwn) {
  const studio::ScrubBarLayout layout = studio::scrubBarLayout(100.0f, 120.0f, 15.0f);
  EXPECT_EQ(layout.legend.top, 100.0f);
  EXPECT_GE(layout.legend.height(), 15.0f);
  EXPECT_EQ(layout.curves.top, layout.legend.bottom);
  EXPECT_EQ(layout.labels.top, layout.curves.bottom);
  EXPECT_GE(layout.labels.height(), 15.0f);
  EXPECT_EQ(layout.labels.bottom, 220.0f);
  EXPECT_GT(layout.curves.height(), 120.0f - 2.0f * 20.0f);
}

TEST(TimelineLayout, AShortBarKeepsItAllForTheCurves) {
  const studio::ScrubBarLayout layout = studio::scrubBarLayout(100.0f, 40.0f, 15.0f);
  EXPECT_EQ(layout.curves.top, 100.0f);
  EXPECT_EQ(layout.curves.bottom, 140.0f);
  EXPECT_EQ(layout.legend.height(), 0.0f);
  EXPECT_EQ(layout.labels.height(), 0.0f);
}

// The numbers of drawn ticks leave a gap between them and end before the right edge; ticks fall on whole seconds.
void expectReadableTicks(int frames, double rate, float width, float label_width) {
  SCOPED_TRACE(testing::Message() << frames << " frames at " << rate << " fps, " << width << " px");
  const float left = 50.0f;
  const std::vector<studio::Tick> ticks = studio::frameTicks(frames, rate, left, width, label_width);
  ASSERT_GE(ticks.size(), 1u);
  EXPECT_EQ(ticks.front().frame, 0);
  EXPECT_EQ(ticks.front().x, left);
  for (size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_LT(ticks[i].frame, frames);
    EXPECT_NEAR(ticks[i].x, left + width * ticks[i].frame / (frames - 1), 1e-3);
    if (ticks[i].label) {
      EXPECT_LE(ticks[i].x + 3.0f + label_width, left + width);
    }
    if (i == 0) continue;
    EXPECT_GE(ticks[i].x - ticks[i - 1].x, label_width + 8.0f);
    const double seconds = (ticks[i].frame - ticks[i - 1].frame) / rate;
    EXPECT_NEAR(seconds, std::round(seconds), 1e-9);
  }
}

TEST(TimelineLayout, TickNumbersNeverOverlapAndStayInside) {
  // The AnimFace Jaw take (1590 frames at 60 Hz) across the default window's timeline, a narrow one, and a long
  // take; the widest number is 4 digits (about 30 px in the studio's font).
  expectReadableTicks(1590, 60.0, 1290.0f, 30.0f);
  expectReadableTicks(1590, 60.0, 300.0f, 30.0f);
  expectReadableTicks(216000, 60.0, 1290.0f, 45.0f);
  expectReadableTicks(600, 60.0, 1290.0f, 22.0f);
}

TEST(TimelineLayout, TicksAreOneSecondApartWhenTheNumbersFitAndWiderWhenNot) {
  const auto spacing = [](float width) {
    const std::vector<studio::Tick> ticks = studio::frameTicks(1590, 60.0, 0.0f, width, 30.0f);
    return ticks.size() > 1 ? ticks[1].frame - ticks[0].frame : 0;
  };
  EXPECT_EQ(spacing(1290.0f), 60); // 48.7 px a second: the numbers fit
  EXPECT_EQ(spacing(600.0f), 120); // 22.6 px a second: every 2 s
  EXPECT_EQ(spacing(150.0f), 600); // 5.7 px a second: every 10 s
  // the last number (1560 at 1290 px) would end past the edge: its tick stays, its number does not
  const std::vector<studio::Tick> ticks = studio::frameTicks(1590, 60.0, 0.0f, 1290.0f, 30.0f);
  EXPECT_EQ(ticks.back().frame, 1560);
  EXPECT_FALSE(ticks.back().label);
  EXPECT_TRUE(ticks[ticks.size() - 2].label);
}

TEST(TimelineLayout, NoTicksWithoutFramesOrWidth) {
  EXPECT_TRUE(studio::frameTicks(1, 60.0, 0.0f, 500.0f, 30.0f).empty());
  EXPECT_TRUE(studio::frameTicks(100, 0.0, 0.0f, 500.0f, 30.0f).empty());
  EXPECT_TRUE(studio::frameTicks(100, 60.0, 0.0f, 0.0f, 30.0f).empty());
}

} // namespace
