#include "engine/mask/mask_recovery.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "engine/io/atomic_file.h"

namespace engine {
namespace {

constexpr char kMagic[8] = {'M', 'B', 'M', 'A', 'S', 'K', 'R', '1'};
constexpr std::uint32_t kMaxText = 1u << 16;
constexpr int kMaxSide = 16384, kMaxRegions = 64;

template <typename T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

void putText(std::ostream& out, const std::string& text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

template <typename T>
bool get(std::istream& in, T& value) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&value), sizeof value));
}

bool getText(std::istream& in, std::string& text) {
  std::uint32_t size = 0;
  if (!get(in, size) || size > kMaxText) return false;
  text.resize(size);
  return static_cast<bool>(in.read(text.data(), size));
}

} // namespace

std::filesystem::path maskRecoveryPath(const std::filesystem::path& config_dir, const std::filesystem::path& project) {
  if (config_dir.empty()) return {};
  std::error_code ec;
  const std::string key = std::filesystem::absolute(project, ec).lexically_normal().string();
  std::uint64_t hash = 14695981039346656037ull; // FNV-1a 64: stable across runs and builds, unlike std::hash
  for (const unsigned char c : key)
    hash = (hash ^ c) * 1099511628211ull;
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.masks", static_cast<unsigned long long>(hash));
  return config_dir / "recovery" / name;
}

Status writeMaskRecovery(const std::filesystem::path& file, const std::filesystem::path& project,
                         const MaskSet& masks) {
  const MaskImage& image = masks.image;
  if (image.width < 1 || image.height < 1 || image.regions < 1 ||
      static_cast<int>(masks.region_names.size()) != image.regions ||
      image.data.size() != image.texelCount() * static_cast<size_t>(image.regions))
    return Status::failure(file.string(), "the masks to recover are empty or inconsistent (" +
                                              std::to_string(masks.region_names.size()) + " names, " +
                                              std::to_string(image.regions) + " planes)");
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) return Status::failure(file.parent_path().string(), "cannot create the folder: " + ec.message());
  const std::string project_text = std::filesystem::absolute(project, ec).lexically_normal().string();
  return writeFileAtomically(
      file,
      [&](std::ostream& out) {
        out.write(kMagic, sizeof kMagic);
        putText(out, project_text);
        put(out, static_cast<std::int32_t>(image.width));
        put(out, static_cast<std::int32_t>(image.height));
        put(out, static_cast<std::int32_t>(image.regions));
        for (const std::string& name : masks.region_names)
          putText(out, name);
        out.write(reinterpret_cast<const char*>(image.data.data()),
                  static_cast<std::streamsize>(image.data.size() * sizeof(float)));
        return std::string();
      },
      true);
}

Status readMaskRecovery(const std::filesystem::path& file, std::filesystem::path& project, MaskSet& out) {
  out = MaskSet{};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Status::failure(file.string(), "cannot open for reading");
  char magic[sizeof kMagic] = {};
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    return Status::failure(file.string(), "not a mask recovery file (bad signature)");
  std::string project_text;
  std::int32_t width = 0, height = 0, regions = 0;
  if (!getText(in, project_text) || !get(in, width) || !get(in, height) || !get(in, regions))
    return Status::failure(file.string(), "truncated header");
  if (width < 1 || width > kMaxSide || height < 1 || height > kMaxSide || regions < 1 || regions > kMaxRegions)
    return Status::failure(file.string(), "implausible mask size " + std::to_string(width) + "x" +
                                              std::to_string(height) + " with " + std::to_string(regions) + " regions");
  MaskSet masks;
  for (int k = 0; k < regions; ++k) {
    std::string name;
    if (!getText(in, name)) return Status::failure(file.string(), "truncated region name " + std::to_string(k));
    masks.region_names.push_back(std::move(name));
  }
  masks.image = MaskImage(width, height, regions);
  const std::streamsize bytes = static_cast<std::streamsize>(masks.image.data.size() * sizeof(float));
  if (!in.read(reinterpret_cast<char*>(masks.image.data.data()), bytes))
    return Status::failure(file.string(), "truncated: expected " + std::to_string(bytes) + " bytes of mask values");
  if (in.peek() != std::char_traits<char>::eof())
    return Status::failure(file.string(), "unexpected bytes after the mask values");
  project = project_text;
  out = std::move(masks);
  return Status::success();
}

} // namespace engine
