#pragma once
// The bundled sample's region masks: a left/right set and an upper/lower set, with soft boundaries.
#include <string>
#include <vector>

#include "engine/mask/mask_image.h"

namespace engine {

struct SampleMaskOptions {
  float seam_width_u = 0.04f;     // the left/right blend spans u in [0.5 - w/2, 0.5 + w/2]; in (0, 1)
  float boundary_width_v = 0.04f; // the upper/lower blend spans v in [v0 - w/2, v0 + w/2]; in (0, 1)
};

struct SampleMasks {
  // Two planes: 0 = "left" (the subject's left, +X, u > 0.5 in the sample head's layout), 1 = "right".
  MaskImage left_right;
  std::vector<std::string> left_right_names{"left", "right"};
  // Two planes: 0 = "upper" (v above the boundary: eyes, brows, nose, cranium), 1 = "lower" (mouth, chin, jaw).
  MaskImage upper_lower;
  std::vector<std::string> upper_lower_names{"upper", "lower"};
};

// Builds the sample's two mask sets for the sample head's M_Face layout (see sample_head.h).
//
// left(u)  = smoothstep((u - (0.5 - w/2)) / w), right = 1 - left, w = seam_width_u;
// upper(v) = smoothstep((v - (v0 - h/2)) / h), lower = 1 - upper, h = boundary_width_v, v0 = upper_lower_v;
// smoothstep(x) = 3x^2 - 2x^3 on [0, 1], clamped outside. Texel (x, y), y from the top row, is evaluated at its
// UV centre ((x + 0.5) / width, 1 - (y + 0.5) / height), the MaskImage convention. Each set sums to 1 per texel.
//
// @param[in] width, height  texels, >= 1 each (the sample uses 1024 by 1024)
// @param[in] upper_lower_v  v of the upper/lower boundary, in (0, 1); the sample uses SampleHead::nose_base_v
//                           (the boundary then runs just below the nose)
// @param[in] options        blend widths
// @return both mask sets, each width by height with two planes
SampleMasks makeSampleMasks(int width, int height, float upper_lower_v, const SampleMaskOptions& options = {});

// The sample project's four regions: the products of the two sets, in the order left_upper, right_upper, left_lower,
// right_lower (region k = left_right plane k % 2 times upper_lower plane k / 2), normalized.
MaskImage sampleQuadrantMasks(const SampleMasks& sets);
// Their names, in that order.
const std::vector<std::string>& sampleQuadrantNames();

} // namespace engine
