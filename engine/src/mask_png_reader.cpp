#include "engine/mask_png_reader.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "engine/input_file.h"

namespace engine {

namespace {

// Masks larger than this are refused before decoding (16384^2 pixels is 1 GiB of float mask per region).
constexpr int64_t kMaxMaskPixels = int64_t(16384) * 16384;
constexpr uintmax_t kMaxPngBytes = uintmax_t(1) << 30;

// The whole file, after checking it is a regular file of sane size with the PNG signature.
Status readPngBytes(const std::filesystem::path& path, std::string& bytes) {
  const std::string name = path.string();
  const InputFile input = inputFile(path);
  if (!input.error.empty()) return Status::failure(name, input.error);
  if (input.size > kMaxPngBytes)
    return Status::failure(name, "is " + std::to_string(input.size) + " bytes; a mask PNG is at most 1 GiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::failure(name, "cannot open for reading: " + systemReason());
  bytes.resize(static_cast<size_t>(input.size));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
    return Status::failure(name, "cannot read the file: " + systemReason());
  // stb_image would also decode JPEG, BMP, ... silently; masks must be PNG, so check the signature ourselves.
  static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < kSignature.size() || std::memcmp(bytes.data(), kSignature.data(), kSignature.size()) != 0)
    return Status::failure(name, "is not a PNG file (the PNG signature is missing)");
  return Status::success();
}

// The size from the PNG header (IHDR), without decoding the pixels; rejects empty and absurd sizes.
Status headerSize(const std::filesystem::path& path, const std::string& bytes, int& width, int& height, int& channels) {
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(std::min<size_t>(bytes.size(), INT32_MAX));
  if (!stbi_info_from_memory(data, length, &width, &height, &channels)) {
    const char* reason = stbi_failure_reason();
    return Status::failure(path.string(),
                           std::string("cannot decode the PNG header: ") + (reason ? reason : "corrupt"));
  }
  if (width <= 0 || height <= 0 || channels <= 0)
    return Status::failure(path.string(),
                           "has an empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  if (int64_t(width) * height > kMaxMaskPixels)
    return Status::failure(path.string(), "is " + std::to_string(width) + "x" + std::to_string(height) +
                                              " pixels; masks are at most 16384x16384 (refused before decoding)");
  return Status::success();
}

} // namespace

Status readMaskPngSize(const std::filesystem::path& path, int& width, int& height) {
  std::string bytes;
  if (Status s = readPngBytes(path, bytes); !s) return s;
  int channels = 0;
  return headerSize(path, bytes, width, height, channels);
}

Status readMaskPng(const std::filesystem::path& path, MaskPng& out) {
  out = MaskPng{};
  const std::string name = path.string();
  std::string bytes;
  if (Status s = readPngBytes(path, bytes); !s) return s;
  int width = 0, height = 0, channels = 0;
  if (Status s = headerSize(path, bytes, width, height, channels); !s) return s;
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(std::min<size_t>(bytes.size(), INT32_MAX));
  const bool sixteen = stbi_is_16_bit_from_memory(data, length) != 0;
  // Keep the file's channel count (req_comp 0) and read channel 0 of each pixel.
  std::unique_ptr<void, void (*)(void*)> pixels(
      sixteen ? static_cast<void*>(stbi_load_16_from_memory(data, length, &width, &height, &channels, 0))
              : static_cast<void*>(stbi_load_from_memory(data, length, &width, &height, &channels, 0)),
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
