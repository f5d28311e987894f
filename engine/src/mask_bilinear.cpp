#include "engine/mask/mask_bilinear.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace engine {

void maskBilinear(const MaskImage& masks, float u, float v, float* out) {
  assert(masks.width >= 1 && masks.height >= 1 && masks.regions >= 1 && "empty mask image");
  // Clamp the continuous coordinates first: this repeats the border and keeps floor() in int range.
  const double s = std::clamp(double(u) * masks.width - 0.5, 0.0, masks.width - 1.0);
  const double t = std::clamp((1.0 - double(v)) * masks.height - 0.5, 0.0, masks.height - 1.0);
  const int x0 = static_cast<int>(std::floor(s)), y0 = static_cast<int>(std::floor(t));
  const int x1 = std::min(x0 + 1, masks.width - 1), y1 = std::min(y0 + 1, masks.height - 1);
  const float fx = static_cast<float>(s - x0), fy = static_cast<float>(t - y0);
  const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  for (int k = 0; k < masks.regions; ++k)
    out[k] =
        w00 * masks.at(k, x0, y0) + w10 * masks.at(k, x1, y0) + w01 * masks.at(k, x0, y1) + w11 * masks.at(k, x1, y1);
}

} // namespace engine
