#include "studio_settings.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>
#include <utility>

#include "engine/io/atomic_file.h"

namespace studio {
namespace {

constexpr const char* kFormat = "mocapblend-studio-settings";

// The brush modes as the file names them.
constexpr std::pair<engine::BrushMode, const char*> kModes[] = {{engine::BrushMode::kPaint, "paint"},
                                                                {engine::BrushMode::kErase, "erase"},
                                                                {engine::BrushMode::kSmooth, "smooth"},
                                                                {engine::BrushMode::kFill, "fill"}};

const char* modeName(engine::BrushMode mode) {
  for (const auto& [m, name] : kModes)
    if (m == mode) return name;
  return "paint";
}

// Reads `object[key]` into `value` when it is a number in [lo, hi].
template <typename T>
void readNumber(const nlohmann::json& object, const char* key, double lo, double hi, T& value) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return;
  const double v = it->get<double>();
  if (v >= lo && v <= hi) value = static_cast<T>(v);
}

void readBool(const nlohmann::json& object, const char* key, bool& value) {
  const auto it = object.find(key);
  if (it != object.end() && it->is_boolean()) value = it->get<bool>();
}

} // namespace

engine::Status loadStudioSettings(const std::filesystem::path& file, StudioSettings& out) {
  out = StudioSettings{};
  std::error_code ec;
  if (file.empty() || !std::filesystem::exists(file, ec)) return engine::Status::success(); // first run
  std::ifstream in(file, std::ios::binary);
  if (!in) return engine::Status::failure(file.string(), "cannot open for reading");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return engine::Status::failure(file.string(), std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || root.value("format", std::string()) != kFormat)
    return engine::Status::failure(file.string(), std::string("not a studio settings file (expected \"format\": \"") +
                                                      kFormat + "\")");
  if (const auto brush = root.find("brush"); brush != root.end() && brush->is_object()) {
    if (const auto mode = brush->find("mode"); mode != brush->end() && mode->is_string())
      for (const auto& [m, name] : kModes)
        if (mode->get<std::string>() == name) out.brush_mode = m;
    readNumber(*brush, "radius", 0.002, 0.5, out.brush_radius);
    readNumber(*brush, "strength", 0.0, 1.0, out.brush_strength);
    readNumber(*brush, "hardness", 0.0, 1.0, out.brush_hardness);
    readNumber(*brush, "fill_tolerance", 0.0, 1.0, out.fill_tolerance);
  }
  readBool(root, "mirror", out.mirror);
  if (const auto playback = root.find("playback"); playback != root.end() && playback->is_object()) {
    readNumber(*playback, "speed", 0.25, 2.0, out.playback_speed);
    readBool(*playback, "loop", out.loop);
  }
  return engine::Status::success();
}

engine::Status saveStudioSettings(const std::filesystem::path& file, const StudioSettings& settings) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) return engine::Status::failure(file.parent_path().string(), "cannot create the folder: " + ec.message());
  const nlohmann::json root = {{"format", kFormat},
                               {"version", 1},
                               {"brush",
                                {{"mode", modeName(settings.brush_mode)},
                                 {"radius", settings.brush_radius},
                                 {"strength", settings.brush_strength},
                                 {"hardness", settings.brush_hardness},
                                 {"fill_tolerance", settings.fill_tolerance}}},
                               {"mirror", settings.mirror},
                               {"playback", {{"speed", settings.playback_speed}, {"loop", settings.loop}}}};
  const std::string text = root.dump(2) + "\n";
  return engine::writeFileAtomically(file, [&](std::ostream& out) {
    out << text;
    return std::string();
  });
}

} // namespace studio
