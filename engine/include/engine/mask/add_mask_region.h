#pragma once
// addMaskRegion: inserts an empty region plane into a MaskImage (undo it with a MaskSwapCommand).
#include "engine/core/status.h"
#include "engine/mask/mask_image.h"

namespace engine {

// Inserts a new region at `index`; existing regions at index and after move up by one. The new plane is all 0, so
// a normalized mask stays normalized; on a mask with no regions yet the new (only) region is all 1.
// @param[in,out] mask   width, height >= 0; data holds regions * width * height values
// @param[in]     index  position of the new region, [0, regions]; `regions` appends
// @return ok, or a failure naming the index and the region count (the mask is then unchanged)
Status addMaskRegion(MaskImage& mask, int index);

} // namespace engine
