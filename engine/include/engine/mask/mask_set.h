#pragma once
// MaskSet: the region masks of a rig, loaded from one grayscale PNG per region and normalized across regions.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/mask_image.h"

namespace engine {

// One region and the PNG that holds its mask.
struct MaskSource {
  MaskSource() = default;
  MaskSource(std::string region_name, std::filesystem::path image)
      : region(std::move(region_name)), path(std::move(image)) {}

  std::string region;         // region name, unique and non-empty
  std::filesystem::path path; // 8- or 16-bit PNG; for non-gray colour types the first channel is used
  // Rig shapes this region always solves, or never, whatever their region influence ("include" / "exclude" in the
  // project's masks[] entry; see region_influence.h).
  std::vector<std::string> include_shapes;
  std::vector<std::string> exclude_shapes;
};

struct MaskSet {
  std::vector<std::string> region_names; // #regions, in the order of the sources
  MaskImage image;                       // regions = #regions planes of width x height, normalized

  int width() const { return image.width; }
  int height() const { return image.height; }
  int regionCount() const { return image.regions; }
};

// Loads and normalizes the region masks.
//
// Each file's first channel is divided by its bit depth's maximum (255 or 65535) and then every texel is normalized
// so that its values sum to 1 over the regions: m_k(t) = raw_k(t) / sum_j raw_j(t). A texel where every region is 0
// gets equal shares 1 / #regions (MaskImage::normalize()).
//
// @param[in]  sources     >= 1 regions with their PNG files; all files must have the same width and height
// @param[out] out         the normalized masks; left empty on failure
// @param[out] unreadable  null: any file that cannot be read fails the set. Otherwise such a file (missing,
//                         corrupt, another size than the first readable one) leaves its region's raw plane at 0 and
//                         its problem is appended here; the set then fails only when no file can be read.
// @return ok, or the first problem, naming the file: anything readMaskPng() reports, "is 512x256, but
//         <first file> is 1024x1024", an empty or duplicate region name, no sources at all.
struct UnreadableMask {
  int region = 0; // index into sources
  Status status;  // why, naming the file
};
Status loadMaskSet(const std::vector<MaskSource>& sources, MaskSet& out,
                   std::vector<UnreadableMask>* unreadable = nullptr);

// A region whose mask file could not be read (ProjectSession::unreadable_masks): a save leaves the file as it is and
// the project keeps naming it for the region, under whatever name the region has then.
struct KeptMaskFile {
  std::string region;         // the region's current name (a rename follows it)
  std::filesystem::path file; // the file the project names for it
  bool operator==(const KeptMaskFile&) const = default;
};

} // namespace engine
