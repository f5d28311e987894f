#pragma once
// Writing one region of a MaskImage as a 16-bit grayscale PNG (for export; stb_image_write only writes 8-bit).
#include <filesystem>

#include "engine/core/status.h"
#include "engine/mask/mask_image.h"

namespace engine {

// Writes plane `region` of `image` as a 16-bit grayscale PNG, atomically (writeFileAtomically()).
//
// Each value is clamped to [0, 1] and stored as round(value * 65535); row 0 of the PNG is image row y = 0 (the top),
// so readMaskPng() of the result gives back the values to within 1 / 65535.
//
// @param[in] path    destination; its folder must exist
// @param[in] image   the masks (width, height >= 1)
// @param[in] region  plane to write, in [0, image.regions)
// @return ok, or a failure naming `path` (cannot write, encoder error); on failure the old file is untouched.
Status writeMaskPng16(const std::filesystem::path& path, const MaskImage& image, int region);

} // namespace engine
