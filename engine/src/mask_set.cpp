#include "engine/mask_set.h"

#include <algorithm>
#include <cstring>

#include "engine/mask_png_reader.h"

namespace engine {

Status loadMaskSet(const std::vector<MaskSource>& sources, MaskSet& out) {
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

  MaskSet result;
  for (size_t k = 0; k < sources.size(); ++k) {
    MaskPng png;
    if (k > 0) {
      // the header first: a mask of the wrong size is refused before it is decoded
      if (Status s = readMaskPngSize(sources[k].path, png.width, png.height); !s) return s;
      if (png.width != result.image.width || png.height != result.image.height)
        return Status::failure(sources[k].path.string(),
                               "is " + std::to_string(png.width) + "x" + std::to_string(png.height) + ", but " +
                                   sources[0].path.string() + " is " + std::to_string(result.image.width) + "x" +
                                   std::to_string(result.image.height) + "; all masks must have the same size");
    }
    if (Status s = readMaskPng(sources[k].path, png); !s) return s;
    if (k == 0) {
      result.image = MaskImage(png.width, png.height, static_cast<int>(sources.size()));
    } else if (png.width != result.image.width || png.height != result.image.height) {
      return Status::failure(sources[k].path.string(),
                             "is " + std::to_string(png.width) + "x" + std::to_string(png.height) + ", but " +
                                 sources[0].path.string() + " is " + std::to_string(result.image.width) + "x" +
                                 std::to_string(result.image.height) + "; all masks must have the same size");
    }
    std::memcpy(result.image.plane(static_cast<int>(k)), png.values.data(), png.values.size() * sizeof(float));
    result.region_names.push_back(sources[k].region);
  }
  result.image.normalize();
  out = std::move(result);
  return Status::success();
}

} // namespace engine
