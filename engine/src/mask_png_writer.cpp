#include "engine/io/mask_png_writer.h"

#include <png.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <vector>

#include "engine/io/atomic_file.h"

namespace engine {

Status writeMaskPng16(const std::filesystem::path& path, const MaskImage& image, int region) {
  assert(region >= 0 && region < image.regions && "region out of range");
  assert(image.width > 0 && image.height > 0 && "empty image");
  // 16-bit samples in native byte order, as libpng's simplified API expects for PNG_FORMAT_FLAG_LINEAR.
  const size_t count = image.texelCount();
  std::vector<png_uint_16> samples(count);
  const float* values = image.plane(region);
  for (size_t i = 0; i < count; ++i) {
    const float v = std::isnan(values[i]) ? 0.0f : std::clamp(values[i], 0.0f, 1.0f);
    samples[i] = static_cast<png_uint_16>(std::lround(v * 65535.0f));
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_LINEAR_Y; // one 16-bit gray channel, written without any conversion
  // Encode into memory first (size query, then write) so the file write itself can go through writeFileAtomically.
  png_alloc_size_t size = 0;
  const png_int_32 stride = image.width;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, samples.data(), stride, nullptr)) {
    const std::string reason = png.message;
    png_image_free(&png);
    return Status::failure(path.string(), "cannot encode the 16-bit PNG: " + reason);
  }
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, samples.data(), stride, nullptr)) {
    const std::string reason = png.message;
    png_image_free(&png);
    return Status::failure(path.string(), "cannot encode the 16-bit PNG: " + reason);
  }
  png_image_free(&png);
  return writeFileAtomically(
      path,
      [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
        return std::string();
      },
      true);
}

} // namespace engine
