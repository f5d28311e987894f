#include "engine/sample/sample_masks.h"

#include <cassert>

namespace engine {
namespace {

// Cubic smoothstep of (x - lo) / (hi - lo), exactly 0 below lo and 1 above hi.
float smoothStep(float lo, float hi, float x) {
  if (x <= lo) return 0.0f;
  if (x >= hi) return 1.0f;
  const float t = (x - lo) / (hi - lo);
  return t * t * (3.0f - 2.0f * t);
}

} // namespace

SampleMasks makeSampleMasks(int width, int height, float upper_lower_v, const SampleMaskOptions& options) {
  assert(width >= 1 && height >= 1 && "mask size must be at least 1 by 1");
  assert(upper_lower_v > 0.0f && upper_lower_v < 1.0f && "the upper/lower boundary must lie inside (0, 1)");
  assert(options.seam_width_u > 0.0f && options.seam_width_u < 1.0f && "seam_width_u in (0, 1)");
  assert(options.boundary_width_v > 0.0f && options.boundary_width_v < 1.0f && "boundary_width_v in (0, 1)");
  SampleMasks masks;
  masks.left_right = MaskImage(width, height, 2);
  masks.upper_lower = MaskImage(width, height, 2);
  const float u0 = 0.5f - 0.5f * options.seam_width_u, u1 = 0.5f + 0.5f * options.seam_width_u;
  const float v0 = upper_lower_v - 0.5f * options.boundary_width_v;
  const float v1 = upper_lower_v + 0.5f * options.boundary_width_v;
  for (int y = 0; y < height; ++y) {
    // The upper/lower split only depends on the row, the left/right split only on the column.
    const float upper = smoothStep(v0, v1, masks.upper_lower.texelCenterV(y));
    for (int x = 0; x < width; ++x) {
      const float left = smoothStep(u0, u1, masks.left_right.texelCenterU(x));
      masks.left_right.at(0, x, y) = left;
      masks.left_right.at(1, x, y) = 1.0f - left;
      masks.upper_lower.at(0, x, y) = upper;
      masks.upper_lower.at(1, x, y) = 1.0f - upper;
    }
  }
  return masks;
}

MaskImage sampleQuadrantMasks(const SampleMasks& sets) {
  const int width = sets.left_right.width, height = sets.left_right.height;
  MaskImage quadrants(width, height, 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < 4; ++k)
        quadrants.at(k, x, y) = sets.left_right.at(k % 2, x, y) * sets.upper_lower.at(k / 2, x, y);
  quadrants.normalize();
  return quadrants;
}

const std::vector<std::string>& sampleQuadrantNames() {
  static const std::vector<std::string> kNames = {"left_upper", "right_upper", "left_lower", "right_lower"};
  return kNames;
}

} // namespace engine
