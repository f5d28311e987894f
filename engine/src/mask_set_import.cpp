#include "engine/mask/mask_set_import.h"

#include <fstream>
#include <iterator>
#include <system_error>

#include "engine/io/atomic_file.h"
#include "engine/io/mask_png_reader.h"
#include "engine/mask/mask_set_export.h"
#include "engine/project/project.h"

namespace engine {
namespace {

bool readBytes(const std::filesystem::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

} // namespace

Status importMaskSet(const std::filesystem::path& project_file, const std::filesystem::path& dir, MaskSetImport* info) {
  namespace fs = std::filesystem;
  Project project;
  if (Status s = readProject(project_file, project); !s) return s;
  MaskSetManifest manifest;
  if (Status s = readMaskSetManifest(dir, manifest); !s) return s;

  MaskSetImport result;
  result.width = manifest.width;
  result.height = manifest.height;
  if (!project.masks.empty()) {
    MaskPng old;
    if (readMaskPng(project.masks.front().path, old).ok()) {
      result.previous_width = old.width;
      result.previous_height = old.height;
    }
  }
  // every PNG must be a readable mask of the declared size before anything is written
  std::vector<std::string> bytes(manifest.regions.size());
  for (size_t k = 0; k < manifest.regions.size(); ++k) {
    const fs::path image = dir / manifest.regions[k].image;
    MaskPng png;
    // the header first: a PNG of the wrong size is refused before it is decoded
    if (Status s = readMaskPngSize(image, png.width, png.height); !s) return s;
    if (png.width == manifest.width && png.height == manifest.height)
      if (Status s = readMaskPng(image, png); !s) return s;
    if (png.width != manifest.width || png.height != manifest.height)
      return Status::failure(image.string(), "is " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                                                 ", but masks.json says " + std::to_string(manifest.width) + "x" +
                                                 std::to_string(manifest.height));
    if (!readBytes(image, bytes[k])) return Status::failure(image.string(), "cannot read the file");
  }

  const fs::path masks_dir = project.file.parent_path() / "masks";
  std::error_code ec;
  fs::create_directories(masks_dir, ec);
  if (!fs::is_directory(masks_dir))
    return Status::failure(masks_dir.string(), "cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  std::vector<fs::path> written;
  const auto undo = [&] {
    for (const auto& p : written)
      fs::remove(p, ec);
  };
  std::vector<MaskSource> sources;
  for (size_t k = 0; k < manifest.regions.size(); ++k) {
    const fs::path name(manifest.regions[k].image);
    fs::path target = masks_dir / name;
    // never overwrite a file: the project's current masks (or anything else) may live there; reuse an identical one
    bool reuse = false;
    for (int n = 1; fs::exists(target); ++n) {
      std::string existing;
      if (readBytes(target, existing) && existing == bytes[k]) {
        reuse = true;
        break;
      }
      target = masks_dir / (name.stem().string() + "-" + std::to_string(n) + name.extension().string());
    }
    if (!reuse) {
      const std::string& data = bytes[k];
      if (Status s = writeFileAtomically(
              target,
              [&](std::ostream& out) -> std::string {
                out.write(data.data(), static_cast<std::streamsize>(data.size()));
                return out ? "" : writeFailure();
              },
              true);
          !s) {
        undo();
        return s;
      }
      written.push_back(target);
    }
    sources.push_back({manifest.regions[k].name, fs::absolute(target)});
  }
  project.masks = sources;
  if (Status s = writeProject(project.file, project); !s) {
    undo();
    return s;
  }
  result.written = written;
  if (info) *info = std::move(result);
  return Status::success();
}

} // namespace engine
