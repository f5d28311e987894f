#pragma once
// Mask sets: a project's region masks as a self-describing folder (one 16-bit PNG per region plus masks.json) that
// another project can import. See docs/EXPORT_FORMATS.md for masks.json.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/mask_image.h"
#include "engine/mask/mask_set.h"

namespace engine {

struct MaskSetRegion {
  std::string name;              // the region name, unique, non-empty
  std::string image;             // the PNG's file name inside the set's folder
  std::array<float, 3> colour{}; // display colour, linear RGB in [0, 1] (regionPaletteColour() on export)
};

struct MaskSetManifest {
  int width = 0; // every PNG's size
  int height = 0;
  std::vector<MaskSetRegion> regions; // in project order
};

// Writes `dir`/<region>.png for every mask of the project (region names with characters other than letters, digits,
// '-', '_' and '.' get '_' there) and `dir`/masks.json. Each PNG is 16-bit grayscale and holds the region's raw
// (unnormalized) mask exactly: a 16-bit source is copied sample for sample, an 8-bit one is scaled by 257 (v/255 ==
// 257v/65535), so loadMaskSet() of the exported set equals loadMaskSet() of the project's masks bit for bit. The
// files are staged and moved into `dir` together (FileTransaction: all or nothing, even across kill -9).
// @param[in]  masks     the project's masks (Project::masks), >= 1, all the same size
// @param[in]  dir       the folder, created if needed; files of the same names are replaced
// @param[out] manifest  optional: what masks.json says
// @return ok, or the first problem naming the file (a mask that cannot be read, a size mismatch, a write error)
Status exportMaskSet(const std::vector<MaskSource>& masks, const std::filesystem::path& dir,
                     MaskSetManifest* manifest = nullptr);

// The same folder layout from masks held in memory (suggested masks): plane k of `masks` becomes region
// `names[k]`'s 16-bit PNG (values clamped to [0, 1], round(v * 65535)), all staged and moved in together.
// @return ok, or a failure naming the file that could not be written
Status exportMaskImage(const MaskImage& masks, const std::vector<std::string>& names, const std::filesystem::path& dir,
                       MaskSetManifest* manifest = nullptr);

// Reads and checks `dir`/masks.json: format "mocapblend-masks", version 1, width and height >= 1, at least one
// region, each with a unique non-empty name, an image that is a plain file name, and an optional colour of three
// numbers in [0, 1].
// @return ok, or a failure naming masks.json and the key that is wrong
Status readMaskSetManifest(const std::filesystem::path& dir, MaskSetManifest& out);

} // namespace engine
