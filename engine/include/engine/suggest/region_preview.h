#pragma once
// A colour picture of a mask set in UV (each texel the regions' palette colours mixed by their mask values), for a
// quick look at suggested masks without the studio and for the docs.
#include <filesystem>

#include "engine/core/status.h"
#include "engine/mask/mask_image.h"
#include "engine/mask/uv_coverage.h"

namespace engine {

// Writes an 8-bit RGB PNG of masks.width x masks.height, atomically. Texels outside `coverage` (when given, same
// size) are drawn dark grey, so the paintable layout stands out.
// @param[in] masks     normalized masks
// @param[in] coverage  optional: the paintable layout (uvCoverage())
// @return ok, or a failure naming `path`
Status writeRegionPreview(const std::filesystem::path& path, const MaskImage& masks,
                          const UvCoverage* coverage = nullptr);

} // namespace engine
