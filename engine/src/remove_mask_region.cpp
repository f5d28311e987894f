#include "engine/mask/remove_mask_region.h"

#include <cassert>
#include <string>

namespace engine {

Status removeMaskRegion(MaskImage& mask, int region) {
  assert(mask.data.size() == mask.texelCount() * static_cast<std::size_t>(mask.regions) &&
         "mask data must hold width * height * regions values");
  if (region < 0 || region >= mask.regions)
    return Status::failure("", "cannot remove region " + std::to_string(region) + ": the mask has " +
                                   std::to_string(mask.regions) + " regions");
  if (mask.regions == 1) return Status::failure("", "cannot remove region 0: it is the mask's only region");

  const std::size_t plane = mask.texelCount();
  const int remaining = mask.regions - 1;
  float* removed = mask.plane(region);
  for (std::size_t t = 0; t < plane; ++t) {
    const float m = removed[t];
    float others = 0.0f;
    for (int j = 0; j < mask.regions; ++j)
      if (j != region) others += mask.data[j * plane + t];
    // Proportional redistribution keeps the ratios between the remaining regions, as an artist expects.
    for (int j = 0; j < mask.regions; ++j) {
      if (j == region) continue;
      float& c = mask.data[j * plane + t];
      c = others > 0.0f ? c + m * c / others : c + m / static_cast<float>(remaining);
    }
  }
  mask.data.erase(mask.data.begin() + static_cast<std::ptrdiff_t>(plane * region),
                  mask.data.begin() + static_cast<std::ptrdiff_t>(plane * (region + 1)));
  mask.regions = remaining;
  return Status::success();
}

} // namespace engine
