#pragma once
// removeMaskRegion: deletes a region plane from a MaskImage, giving its share to the others (undo it with a
// MaskSwapCommand).
#include "engine/core/status.h"
#include "engine/mask/mask_image.h"

namespace engine {

// Removes region `region`; the regions after it move down by one. At each texel the removed value m is given to the
// remaining regions in proportion to their values, c_j <- c_j + m * c_j / sum_{i != region} c_i, or in equal parts
// m / (regions - 1) if they are all 0, so a normalized mask stays normalized.
// @param[in,out] mask    at least 2 regions; data holds regions * width * height values
// @param[in]     region  [0, regions)
// @return ok, or a failure naming the region and the region count (the mask is then unchanged); removing the last
//         region is refused
Status removeMaskRegion(MaskImage& mask, int region);

} // namespace engine
