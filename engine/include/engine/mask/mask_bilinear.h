#pragma once
// Bilinear sampling of every region of a MaskImage at one UV.
#include "engine/mask/mask_image.h"

namespace engine {

// Samples all regions of `masks` bilinearly at (u, v), with texel centres at ((x + 0.5) / W, 1 - (y + 0.5) / H).
//
// With s = u * W - 0.5 and t = (1 - v) * H - 0.5, the four texels (floor(s) + {0,1}, floor(t) + {0,1}) are mixed
// with weights from the fractional parts; indices are clamped to the image, so outside the centres of the border
// texels the border value is repeated. A mix of normalized texels is normalized too.
//
// @param[in]  masks  width, height, regions >= 1
// @param[in]  u, v   UV (u right, v up); any finite value (clamped)
// @param[out] out    masks.regions values, out[k] = mask k at (u, v)
void maskBilinear(const MaskImage& masks, float u, float v, float* out);

} // namespace engine
