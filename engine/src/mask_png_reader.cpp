#include "engine/mask_png_reader.h"

#include <stb_image.h>

#include <array>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

namespace engine {

Status readMaskPng(const std::filesystem::path& path, MaskPng& out) {
  out = MaskPng{};
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Status::failure(name, "no such file");
  // stb_image would also decode JPEG, BMP, ... silently; masks must be PNG, so check the signature ourselves.
  {
    static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::array<unsigned char, 8> head{};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::failure(name, "cannot open for reading");
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    if (in.gcount() != static_cast<std::streamsize>(head.size()) || head != kSignature)
      return Status::failure(name, "is not a PNG file (the PNG signature is missing)");
  }
  const bool sixteen = stbi_is_16_bit(name.c_str()) != 0;
  int width = 0, height = 0, channels = 0;
  // Keep the file's channel count (req_comp 0) and read channel 0 of each pixel.
  std::unique_ptr<void, void (*)(void*)> pixels(
      sixteen ? static_cast<void*>(stbi_load_16(name.c_str(), &width, &height, &channels, 0))
              : static_cast<void*>(stbi_load(name.c_str(), &width, &height, &channels, 0)),
      stbi_image_free);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    return Status::failure(name, std::string("cannot decode the PNG: ") + (reason ? reason : "unknown error"));
  }
  if (width <= 0 || height <= 0 || channels <= 0)
    return Status::failure(name, "has an empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  out.width = width;
  out.height = height;
  out.channels = channels;
  out.bit_depth = sixteen ? 16 : 8;
  const size_t count = static_cast<size_t>(width) * height;
  out.values.resize(count);
  if (sixteen) {
    const auto* p = static_cast<const unsigned short*>(pixels.get());
    for (size_t i = 0; i < count; ++i)
      out.values[i] = static_cast<float>(p[i * channels]) / 65535.0f;
  } else {
    const auto* p = static_cast<const unsigned char*>(pixels.get());
    for (size_t i = 0; i < count; ++i)
      out.values[i] = static_cast<float>(p[i * channels]) / 255.0f;
  }
  return Status::success();
}

} // namespace engine
