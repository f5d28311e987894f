#pragma once
// Small inline masks and strokes for the painting and undo tests (test_mask_paint*.cpp, test_mask_undo*.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "engine/core/texel_rect.h"
#include "engine/mask/mask_image.h"
#include "engine/paint/brush.h"
#include "engine/paint/stroke_sample.h"

namespace mask_test {

// A width x height mask where region `owner` holds every texel.
inline engine::MaskImage oneHotMask(int width, int height, int regions, int owner) {
  engine::MaskImage mask(width, height, regions, 0.0f);
  std::fill(mask.plane(owner), mask.plane(owner) + mask.texelCount(), 1.0f);
  return mask;
}

// A mask whose texels all hold the same region values (which must sum to 1).
inline engine::MaskImage constantMask(int width, int height, const std::vector<float>& values) {
  engine::MaskImage mask(width, height, static_cast<int>(values.size()), 0.0f);
  for (int r = 0; r < mask.regions; ++r)
    std::fill(mask.plane(r), mask.plane(r) + mask.texelCount(), values[r]);
  return mask;
}

// A normalized mask of seeded uniform noise.
inline engine::MaskImage noiseMask(int width, int height, int regions, unsigned seed) {
  engine::MaskImage mask(width, height, regions, 0.0f);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  for (float& v : mask.data)
    v = value(rng);
  mask.normalize();
  return mask;
}

// Largest |sum over regions - 1| over all texels.
inline double maxSumError(const engine::MaskImage& mask) {
  double worst = 0.0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      double sum = 0.0;
      for (int r = 0; r < mask.regions; ++r)
        sum += mask.at(r, x, y);
      worst = std::max(worst, std::fabs(sum - 1.0));
    }
  return worst;
}

// True when both images have the same shape and bit-identical values.
inline bool sameBytes(const engine::MaskImage& a, const engine::MaskImage& b) {
  return a.width == b.width && a.height == b.height && a.regions == b.regions && a.data.size() == b.data.size() &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

// Bounding rectangle of the texels where any region differs between two images of the same shape.
inline engine::TexelRect changedTexels(const engine::MaskImage& a, const engine::MaskImage& b) {
  engine::TexelRect rect;
  for (int r = 0; r < a.regions; ++r)
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x)
        if (a.at(r, x, y) != b.at(r, x, y)) rect.unite({x, y, x + 1, y + 1});
  return rect;
}

inline engine::StrokeSample sample(float u, float v, float pressure = 1.0f, float radius = 0.0f, double time = 0.0) {
  engine::StrokeSample s;
  s.uv = Eigen::Vector2f(u, v);
  s.pressure = pressure;
  s.radius = radius;
  s.time = time;
  return s;
}

// `count` samples evenly from (u0, v0) to (u1, v1), 1/60 s apart.
inline std::vector<engine::StrokeSample> line(float u0, float v0, float u1, float v1, int count) {
  std::vector<engine::StrokeSample> samples;
  for (int i = 0; i < count; ++i) {
    const float f = count > 1 ? static_cast<float>(i) / static_cast<float>(count - 1) : 0.0f;
    samples.push_back(sample(u0 + f * (u1 - u0), v0 + f * (v1 - v0), 1.0f, 0.0f, i / 60.0));
  }
  return samples;
}

inline engine::Brush brush(engine::BrushMode mode, int region, float radius, float strength, float hardness,
                           float spacing = 0.25f) {
  engine::Brush b;
  b.mode = mode;
  b.region = region;
  b.radius = radius;
  b.strength = strength;
  b.hardness = hardness;
  b.spacing = spacing;
  return b;
}

} // namespace mask_test
