#pragma once
// Brush: the settings a MaskPainter applies along a stroke (mode, target region, radius, strength, hardness,
// spacing). The studio edits a Brush with sliders; a stroke keeps the Brush it began with.
#include "engine/core/status.h"

namespace engine {

// What a brush does to the region masks. Every mode keeps each texel's region values summing to 1.
enum class BrushMode {
  // Raise `region`: c <- (1 - a) c + a e_region, so the other regions lose share in proportion to their values.
  kPaint,
  // Lower `region` by a factor (1 - a); the removed share goes to the other regions in proportion to their values,
  // or in equal parts if they are all 0. Does nothing on a one-region mask.
  kErase,
  // Blend every region toward its 3x3 neighbourhood average: c <- (1 - a) c + a mean3x3(c). Builds up dab by dab.
  kSmooth,
  // Paint bucket: set `region` to `strength` blend (1 = exactly one-hot) on the 4-connected texels around the
  // texel under the sample whose region values all lie within `fill_tolerance` of the seed texel's values, as
  // they were when the stroke began. Ignores radius, hardness, spacing and pressure.
  kFill,
};

struct Brush {
  BrushMode mode = BrushMode::kPaint;
  int region = 0;              // target region index in [0, #regions); unused by kSmooth
  float radius = 0.02f;        // dab radius in UV units, (0, 1]; a StrokeSample's own radius overrides it
  float strength = 0.5f;       // opacity in [0, 1]: within one stroke a texel moves at most this far toward the
                               // target (kPaint, kErase, kFill) however many dabs cover it; per dab for kSmooth
  float hardness = 0.5f;       // [0, 1]: full strength out to hardness * radius, then a smoothstep down to 0 at the
                               // radius; 0 = soft everywhere, 1 = hard edge
  float spacing = 0.25f;       // distance between dabs as a fraction of the radius, [0.01, 10]; <= 1 leaves no gaps
  float fill_tolerance = 0.1f; // kFill: largest per-region difference from the seed texel, [0, 1]

  // Dab weight at a distance from the dab centre.
  // f(t) = 1 for t <= h, 1 - smoothstep((t - h) / (1 - h)) for h < t < 1, 0 for t >= 1, with h = hardness.
  // @param[in] t  distance from the centre divided by the radius, >= 0
  // @return weight in [0, 1], non-increasing in t
  float falloff(float t) const {
    if (t >= 1.0f) return 0.0f;
    if (t <= hardness) return 1.0f;
    const float s = (t - hardness) / (1.0f - hardness); // hardness < t < 1, so the denominator is positive
    return 1.0f - s * s * (3.0f - 2.0f * s);
  }

  // Checks every field against its range.
  // @param[in] region_count  #regions of the mask the brush will paint (>= 1)
  // @return ok, or a failure naming the first bad field and its value, e.g. "brush strength 1.5 is outside [0, 1]"
  Status validate(int region_count) const;
};

} // namespace engine
