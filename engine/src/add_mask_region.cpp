#include "engine/mask/add_mask_region.h"

#include <cassert>
#include <string>
#include <vector>

namespace engine {

Status addMaskRegion(MaskImage& mask, int index) {
  assert(mask.data.size() == mask.texelCount() * static_cast<std::size_t>(mask.regions) &&
         "mask data must hold width * height * regions values");
  if (index < 0 || index > mask.regions)
    return Status::failure("", "cannot add a region at index " + std::to_string(index) + ": the mask has " +
                                   std::to_string(mask.regions) + " regions, so the index must be in [0, " +
                                   std::to_string(mask.regions) + "]");
  const std::size_t plane = mask.texelCount();
  // The only region of a mask must own every texel, or the mask would not be normalized.
  const float fill = mask.regions == 0 ? 1.0f : 0.0f;
  mask.data.insert(mask.data.begin() + static_cast<std::ptrdiff_t>(plane * index), plane, fill);
  ++mask.regions;
  return Status::success();
}

} // namespace engine
