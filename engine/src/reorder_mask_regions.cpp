#include "engine/mask/reorder_mask_regions.h"

#include <algorithm>
#include <cassert>
#include <string>
#include <vector>

namespace engine {

Status reorderMaskRegions(MaskImage& mask, std::span<const int> order) {
  assert(mask.data.size() == mask.texelCount() * static_cast<std::size_t>(mask.regions) &&
         "mask data must hold width * height * regions values");
  if (order.size() != static_cast<std::size_t>(mask.regions))
    return Status::failure("", "region order has " + std::to_string(order.size()) + " entries for a mask with " +
                                   std::to_string(mask.regions) + " regions");
  std::vector<int> first_use(mask.regions, -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int old = order[i];
    if (old < 0 || old >= mask.regions)
      return Status::failure("", "region order entry " + std::to_string(i) + " is " + std::to_string(old) +
                                     ", outside [0, " + std::to_string(mask.regions) + ")");
    if (first_use[old] >= 0)
      return Status::failure("", "region order entries " + std::to_string(first_use[old]) + " and " +
                                     std::to_string(i) + " both name region " + std::to_string(old));
    first_use[old] = static_cast<int>(i);
  }
  const std::size_t plane = mask.texelCount();
  std::vector<float> reordered(mask.data.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    std::copy_n(mask.plane(order[i]), plane, reordered.data() + i * plane);
  mask.data.swap(reordered);
  return Status::success();
}

} // namespace engine
