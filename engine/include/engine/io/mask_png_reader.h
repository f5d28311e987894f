#pragma once
// Reading one region mask from a PNG file (8- or 16-bit), as raw values scaled to [0, 1].
#include <filesystem>
#include <vector>

#include "engine/core/status.h"

namespace engine {

// One mask PNG as read from disk, before normalization across regions.
struct MaskPng {
  int width = 0;
  int height = 0;
  int bit_depth = 0; // 8 or 16, the file's sample depth
  int channels = 0;  // channels in the file (1 gray, 2 gray+alpha, 3 RGB, 4 RGBA); only the first one is used
  // width * height values, row-major from the top row: first channel / (2^bit_depth - 1), so in [0, 1].
  std::vector<float> values;
};

// Reads a mask PNG: the first channel of every pixel, divided by the maximum of the bit depth (255 or 65535).
//
// @param[in]  path  a PNG file (checked by its 8-byte signature, not by its extension)
// @param[out] out   the mask; left empty on failure
// @return ok, or a failure naming `path`: no such file (or a folder, a FIFO), not a PNG file (wrong signature), a
//         size above 16384x16384 (refused from the header, before decoding), or the decoder's reason.
Status readMaskPng(const std::filesystem::path& path, MaskPng& out);

// The width and height of a mask PNG from its header (IHDR), without decoding it: callers that know the size a
// mask must have check it first, so a wrong-sized 20000x20000 PNG is refused at once instead of decoded (7.8 GB).
//
// @param[in]  path    a PNG file
// @param[out] width   pixels (> 0)
// @param[out] height  pixels (> 0); width*height <= 16384^2
// @return ok, or the same failures as readMaskPng (but no decoder error: the pixels are not read)
Status readMaskPngSize(const std::filesystem::path& path, int& width, int& height);

} // namespace engine
