// Key reduction: the kept keys reproduce every dropped sample to within the tolerance (checked with an interpolation
// written differently from the reducer's), the ends are kept, and smooth curves shrink.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/export/key_reduction.h"

namespace {

// The largest deviation of any sample from the piecewise linear curve through the kept keys, evaluated as
// y_a (1 - t) + y_b t (not the reducer's y_a + (y_b - y_a) t).
double maxDeviation(const std::vector<double>& y, const std::vector<int>& kept) {
  double worst = 0.0;
  for (size_t s = 0; s + 1 < kept.size(); ++s) {
    const int a = kept[s], b = kept[s + 1];
    for (int j = a; j <= b; ++j) {
      const double t = static_cast<double>(j - a) / (b - a);
      worst = std::max(worst, std::abs(y[a] * (1.0 - t) + y[b] * t - y[j]));
    }
  }
  return worst;
}

void expectWellFormed(const std::vector<double>& y, const std::vector<int>& kept) {
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front(), 0);
  EXPECT_EQ(kept.back(), static_cast<int>(y.size()) - 1);
  for (size_t s = 1; s < kept.size(); ++s)
    EXPECT_LT(kept[s - 1], kept[s]);
}

TEST(KeyReduction, HandCases) {
  // a constant keeps its two ends, even at tolerance 0 (the fit is exact)
  EXPECT_EQ(engine::reduceKeys(std::vector<double>(100, 0.25), 0.0), (std::vector<int>{0, 99}));
  // a triangle  /\  keeps its peak
  std::vector<double> tri;
  for (int j = 0; j <= 20; ++j)
    tri.push_back(j <= 10 ? j * 0.1 : (20 - j) * 0.1);
  EXPECT_EQ(engine::reduceKeys(tri, 1e-9), (std::vector<int>{0, 10, 20}));
  // a step  _|-  needs both corners
  std::vector<double> step(10, 0.0);
  for (int j = 5; j < 10; ++j)
    step[j] = 1.0;
  EXPECT_EQ(engine::reduceKeys(step, 0.01), (std::vector<int>{0, 4, 5, 9}));
  // a tolerance as large as the curve's range keeps only the ends
  EXPECT_EQ(engine::reduceKeys(step, 1.0), (std::vector<int>{0, 9}));
  EXPECT_TRUE(engine::reduceKeys({}, 0.1).empty());
  EXPECT_EQ(engine::reduceKeys({0.5}, 0.1), (std::vector<int>{0}));
  EXPECT_EQ(engine::reduceKeys({0.5, 0.7}, 0.1), (std::vector<int>{0, 1}));
}

TEST(KeyReduction, ToleranceZeroKeepsEveryKeyOfNoise) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> y(500);
  for (auto& v : y)
    v = u(rng);
  const auto kept = engine::reduceKeys(y, 0.0);
  EXPECT_EQ(kept.size(), y.size());
}

TEST(KeyReduction, TheBoundHoldsOnEveryCurveAndSmoothCurvesShrink) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int curve = 0; curve < 40; ++curve) {
    // smooth weight-like curves (blinks, slow drifts) plus some noise; some flat-zero stretches
    const int n = 200 + 37 * curve;
    std::vector<double> y(static_cast<size_t>(n));
    const double amp = 0.5 + 0.01 * curve, freq = 0.01 + 0.002 * curve, noise_level = (curve % 4) * 1e-4;
    for (int j = 0; j < n; ++j) {
      double v = amp * (0.5 + 0.5 * std::sin(freq * j)) + noise_level * noise(rng);
      if (curve % 5 == 0 && j > n / 3 && j < n / 2) v = 0.0;
      y[static_cast<size_t>(j)] = v;
    }
    for (double tolerance : {1e-6, 1e-4, 1e-3, 1e-2, 0.05}) {
      const auto kept = engine::reduceKeys(y, tolerance);
      expectWellFormed(y, kept);
      EXPECT_LE(maxDeviation(y, kept), tolerance) << "curve " << curve << " tolerance " << tolerance;
      if (tolerance >= 1e-2 && noise_level < 1e-3) {
        EXPECT_LT(kept.size() * 4, y.size()) << "curve " << curve << " tolerance " << tolerance;
      }
    }
  }
}

TEST(KeyReduction, BorderlineSamplesStayWithinTheToleranceUnderAnotherEvaluation) {
  // samples placed exactly at +-tolerance from a line: the cone admits them, the margin keeps the guarantee robust
  const double tolerance = 0.001;
  std::vector<double> y;
  for (int j = 0; j < 300; ++j)
    y.push_back(0.3 + 0.001 * j + ((j % 2) ? tolerance : -tolerance));
  const auto kept = engine::reduceKeys(y, tolerance);
  expectWellFormed(y, kept);
  EXPECT_LE(maxDeviation(y, kept), tolerance);
}

TEST(KeyCount, Ratio) {
  EXPECT_DOUBLE_EQ((engine::KeyCount{25, 100}).ratio(), 0.25);
  EXPECT_DOUBLE_EQ((engine::KeyCount{}).ratio(), 1.0);
}

} // namespace
