#pragma once
// StudioSettings: what the studio remembers across launches - the brush (mode, radius, strength, hardness, fill
// tolerance; not the region, which belongs to a project), mirror painting, and the playback speed and loop - in
// <config folder>/studio.json: {"format": "mocapblend-studio-settings", "version": 1, "brush": {...}, ...}.
#include <filesystem>

#include "engine/core/status.h"
#include "engine/paint/brush.h"

namespace studio {

struct StudioSettings {
  engine::BrushMode brush_mode = engine::BrushMode::kPaint;
  float brush_radius = 0.03f;  // UV units, [0.002, 0.5]
  float brush_strength = 0.8f; // [0, 1]
  float brush_hardness = 0.4f; // [0, 1]
  float fill_tolerance = 0.1f; // [0, 1]
  bool mirror = false;
  double playback_speed = 1.0; // 0.25, 0.5, 1 or 2 (the timeline's choices)
  bool loop = true;

  bool operator==(const StudioSettings&) const = default;
};

// Reads the settings. A missing file gives the defaults; a field that is missing, of the wrong type or out of range
// keeps its default (the others are still read).
// @param[in]  file  usually configDirectory() / "studio.json"
// @param[out] out   the settings (the defaults where the file says nothing usable)
// @return ok, or a failure naming the file when it is not JSON or not a settings file (`out` then holds defaults)
engine::Status loadStudioSettings(const std::filesystem::path& file, StudioSettings& out);

// Writes the settings atomically, creating the folder. @return ok, or the failure naming the file or folder
engine::Status saveStudioSettings(const std::filesystem::path& file, const StudioSettings& settings);

} // namespace studio
