#include "engine/suggest/region_preview.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <vector>

#include "engine/io/atomic_file.h"
#include "engine/mask/region_palette.h"

namespace engine {

Status writeRegionPreview(const std::filesystem::path& path, const MaskImage& masks, const UvCoverage* coverage) {
  if (masks.width < 1 || masks.height < 1 || masks.regions < 1)
    return Status::failure(path.string(), "there are no masks to draw");
  const size_t n = masks.texelCount();
  std::vector<unsigned char> pixels(n * 3);
  std::vector<std::array<float, 3>> colours;
  for (int k = 0; k < masks.regions; ++k)
    colours.push_back(regionPaletteColour(k));
  const bool with_coverage = coverage && coverage->width == masks.width && coverage->height == masks.height;
  for (size_t t = 0; t < n; ++t) {
    std::array<float, 3> rgb{0.0f, 0.0f, 0.0f};
    for (int k = 0; k < masks.regions; ++k)
      for (int c = 0; c < 3; ++c)
        rgb[static_cast<size_t>(c)] += masks.plane(k)[t] * colours[static_cast<size_t>(k)][static_cast<size_t>(c)];
    const bool outside = with_coverage && !coverage->covered[t];
    for (int c = 0; c < 3; ++c) {
      // linear to sRGB-ish (gamma 2.2), outside the layout a dimmed copy on grey
      const float linear = std::clamp(rgb[static_cast<size_t>(c)], 0.0f, 1.0f);
      const float shown = std::pow(linear, 1.0f / 2.2f);
      pixels[t * 3 + static_cast<size_t>(c)] =
          static_cast<unsigned char>(std::lround((outside ? 0.15f + 0.2f * shown : shown) * 255.0f));
    }
  }
  return writeFileAtomically(
      path,
      [&](std::ostream& stream) -> std::string {
        const auto sink = [](void* context, void* data, int size) {
          static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
        };
        if (!stbi_write_png_to_func(sink, &stream, masks.width, masks.height, 3, pixels.data(), masks.width * 3))
          return "the PNG encoder failed";
        return stream ? "" : writeFailure();
      },
      true);
}

} // namespace engine
