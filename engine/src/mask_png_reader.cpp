#include "engine/io/mask_png_reader.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "engine/core/printable.h"
#include "engine/io/input_file.h"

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

uint32_t bigEndian32(const std::string& bytes, size_t at) {
  const auto b = [&](size_t i) { return static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + i])); };
  return (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3);
}

// Walks the chunks before stb_image does, so that no header can make it allocate more than the file backs:
// stb_image grows its IDAT buffer to a chunk's claimed length before reading it (a 4 KB file claiming a 1 GiB
// IDAT made it ask for 2 GiB), and sizes its inflate buffer from IHDR alone. Each chunk must fit in the file, and
// the pixel rows IHDR implies must fit in what the IDAT chunks can inflate to (deflate expands at most 1032:1).
Status checkChunks(const std::filesystem::path& path, const std::string& bytes, int width, int height) {
  const std::string name = path.string();
  constexpr size_t kSignatureBytes = 8, kChunkOverhead = 12; // length, type, CRC
  uint64_t compressed = 0;
  uint32_t depth = 0, samples = 0;
  size_t at = kSignatureBytes;
  for (int index = 1; at + kChunkOverhead <= bytes.size(); ++index) {
    const uint64_t length = bigEndian32(bytes, at);
    const std::string type = printable(bytes.substr(at + 4, 4));
    if (length > bytes.size() - at - kChunkOverhead)
      return Status::failure(name, "chunk " + std::to_string(index) + " (" + type + ") claims " +
                                       std::to_string(length) + " bytes, but the file has only " +
                                       std::to_string(bytes.size() - at - kChunkOverhead) + " left after it");
    if (type == "IHDR" && length >= 13) {
      depth = static_cast<unsigned char>(bytes[at + 16]);
      static constexpr std::array<uint32_t, 7> kSamplesPerColourType = {1, 0, 3, 1, 2, 0, 4};
      const auto colour = static_cast<unsigned char>(bytes[at + 17]);
      samples = colour < kSamplesPerColourType.size() ? kSamplesPerColourType[colour] : 0;
    }
    if (type == "IDAT") compressed += length;
    if (type == "IEND") break;
    at += kChunkOverhead + length;
  }
  if (depth == 0 || samples == 0) return Status::success(); // stb_image reports the bad header itself
  // Each row is one filter byte plus its packed samples (interlaced images need slightly more: this is a floor).
  const uint64_t row_bytes = 1 + (uint64_t(width) * samples * depth + 7) / 8;
  const uint64_t pixel_bytes = row_bytes * uint64_t(height);
  constexpr uint64_t kMaxDeflateRatio = 1032, kZlibOverhead = 64;
  if (pixel_bytes > compressed * kMaxDeflateRatio + kZlibOverhead)
    return Status::failure(name, "has " + std::to_string(compressed) + " bytes of compressed pixels, too few for " +
                                     std::to_string(width) + "x" + std::to_string(height) +
                                     " pixels (refused before decoding)");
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
  if (Status s = checkChunks(path, bytes, width, height); !s) return s;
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
