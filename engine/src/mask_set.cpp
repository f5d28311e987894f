#include "engine/mask/mask_set.h"

#include <algorithm>
#include <cstring>

#include "engine/io/mask_png_reader.h"

namespace engine {

Status loadMaskSet(const std::vector<MaskSource>& sources, MaskSet& out, std::vector<UnreadableMask>* unreadable) {
  out = MaskSet{};
  if (sources.empty()) return Status::failure("", "no region masks given: at least one region is needed");
  for (size_t i = 0; i < sources.size(); ++i) {
    if (sources[i].region.empty())
      return Status::failure(sources[i].path.string(), "region " + std::to_string(i) + " has an empty name");
    for (size_t j = 0; j < i; ++j)
      if (sources[j].region == sources[i].region)
        return Status::failure(sources[i].path.string(), "region " + std::to_string(i) + " is named '" +
                                                             sources[i].region + "', like region " + std::to_string(j) +
                                                             "; region names must be unique");
  }

  // Read every file (a file of another size than the first readable one is refused from its header, before it is
  // decoded); with `unreadable`, a file that fails leaves its region empty instead of failing the set.
  std::vector<MaskPng> pngs(sources.size());
  std::vector<bool> read(sources.size(), false);
  int width = -1, height = -1, first = -1;
  for (size_t k = 0; k < sources.size(); ++k) {
    MaskPng& png = pngs[k];
    const auto size_problem = [&]() -> Status {
      if (first < 0 || (png.width == width && png.height == height)) return Status::success();
      return Status::failure(sources[k].path.string(),
                             "is " + std::to_string(png.width) + "x" + std::to_string(png.height) + ", but " +
                                 sources[first].path.string() + " is " + std::to_string(width) + "x" +
                                 std::to_string(height) + "; all masks must have the same size");
    };
    Status s;
    if (first >= 0 && (s = readMaskPngSize(sources[k].path, png.width, png.height))) s = size_problem();
    if (s) s = readMaskPng(sources[k].path, png);
    if (s) s = size_problem();
    if (!s) {
      if (unreadable == nullptr) return s;
      unreadable->push_back({static_cast<int>(k), s});
      png = MaskPng{};
      continue;
    }
    if (first < 0) first = static_cast<int>(k), width = png.width, height = png.height;
    read[k] = true;
  }
  if (first < 0) return (*unreadable)[0].status; // no file gives the size (only reached with `unreadable`)

  MaskSet result;
  result.image = MaskImage(width, height, static_cast<int>(sources.size()));
  for (size_t k = 0; k < sources.size(); ++k) {
    if (read[k])
      std::memcpy(result.image.plane(static_cast<int>(k)), pngs[k].values.data(),
                  pngs[k].values.size() * sizeof(float));
    result.region_names.push_back(sources[k].region);
  }
  result.image.normalize();
  out = std::move(result);
  return Status::success();
}

} // namespace engine
