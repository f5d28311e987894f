#pragma once
// reorderMaskRegions: permutes the region planes of a MaskImage (undo it with a MaskSwapCommand).
#include <span>

#include "engine/core/status.h"
#include "engine/mask/mask_image.h"

namespace engine {

// Reorders the regions: new region i is old region order[i]. Texel values are moved, not changed.
// @param[in,out] mask   data holds regions * width * height values
// @param[in]     order  #regions entries, a permutation of 0 .. regions-1
// @return ok, or a failure naming the wrong count, the out-of-range entry (index and value) or the repeated entry
//         (both indices and the value); the mask is then unchanged
Status reorderMaskRegions(MaskImage& mask, std::span<const int> order);

} // namespace engine
