#pragma once
// A project with its masks replaced by suggested ones (engine/mask_suggestion.h), written as a mask set: used to
// compare suggested masks with hand-made ones on the same project (tests/engine/test_ict_suggested_masks.cpp,
// bench/results/figure2_results.cpp, bench/results/animface_results.cpp).
#include <filesystem>
#include <string>
#include <vector>

#include "engine/mask/mask_set_export.h"
#include "engine/project/project.h"
#include "engine/suggest/mask_suggestion.h"

namespace test_support {

// @param[in]  size  the suggested masks' resolution (width and height)
// @param[in]  dir   the mask set's folder (created)
// @param[out] out   `project` with the suggested masks
// @return "" or what failed
inline std::string withSuggestedMasks(const engine::Project& project, const engine::Rig& rig, int regions, int size,
                                      const std::filesystem::path& dir, engine::Project& out) {
  engine::MaskSuggestionOptions options;
  options.regions = regions;
  options.width = options.height = size;
  engine::MaskSuggestion suggestion;
  engine::Status s =
      engine::suggestMasks(rig, engine::vertexMaskSampling(rig.neutral, rig.paintable_faces), options, suggestion);
  std::vector<std::string> names;
  for (const auto& r : suggestion.regions)
    names.push_back(r.name);
  engine::MaskSetManifest manifest;
  if (s) s = engine::exportMaskImage(suggestion.masks, names, dir, &manifest);
  if (!s) return s.text();
  out = project;
  out.masks.clear();
  for (const auto& r : manifest.regions)
    out.masks.emplace_back(r.name, dir / r.image);
  return "";
}

} // namespace test_support
