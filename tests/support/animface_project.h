#pragma once
// The real-capture project of docs/RESULTS.md, set up as a new user would: the ICT-FaceKit rig with its L/R pairs
// merged into symmetric shapes, the four AnimFace range-of-motion takes (head markers on the nose bridge and the eye
// corners), four quadrant masks split at the face's mirror line and between the eyes and the mouth (feathered over
// 4% of the UV square), then `place-markers --landmarks` and `suggest-basis --take all --write --rest-from-rig`.
// Used by the CLI tests and by bench/animface_results (which draws the figures).
//
// Needs stb_image_write.h: include this header in one translation unit only (it defines the static stb writer).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "animface_rig.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace test_support {

// The quadrant masks as 8-bit PNGs of size x size in `dir`: left/right split at u = 0.5 (the ICT layout's mirror
// line: the image's left half is the face's right side), upper/lower at v = 0.55, each feathered by a linear ramp
// 0.04 wide, so the four sum to 1 at every texel (up to 8-bit rounding; the reader normalizes).
// @return the masks[] entries of the project, names "left_upper", "right_upper", "left_lower", "right_lower".
inline nlohmann::json writeQuadrantMasks(const std::filesystem::path& dir, int size = 512) {
  std::filesystem::create_directories(dir);
  const auto ramp = [](double x, double at) { return std::clamp((x - at) / 0.04 + 0.5, 0.0, 1.0); };
  nlohmann::json masks = nlohmann::json::array();
  for (const char* name : {"left_upper", "right_upper", "left_lower", "right_lower"}) {
    const bool left = name[0] == 'l', upper = std::string(name).find("upper") != std::string::npos;
    std::vector<unsigned char> pixels(static_cast<size_t>(size) * size);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const double u = (x + 0.5) / size, v = 1.0 - (y + 0.5) / size; // row 0 is the top of the image, v = 1
        const double side = left ? ramp(u, 0.5) : 1.0 - ramp(u, 0.5);  // the actor's left is u > 0.5
        const double height = upper ? ramp(v, 0.55) : 1.0 - ramp(v, 0.55);
        pixels[static_cast<size_t>(y) * size + x] = static_cast<unsigned char>(std::lround(255.0 * side * height));
      }
    const auto file = dir / (std::string(name) + ".png");
    stbi_write_png(file.string().c_str(), size, size, 1, pixels.data(), size);
    masks.push_back({{"name", name}, {"image", file.string()}});
  }
  return masks;
}

// Writes DIR/project.json (localized, quadrant masks) and completes it with the CLI.
// @param[in] data  ../shared/data
// @param[in] cli   runs `mocapblend <args>` (shell-quoted), returns its exit code
// @return "" or what failed
inline std::string writeAnimFaceProject(const std::filesystem::path& dir, const std::filesystem::path& data,
                                        const std::function<int(const std::string&)>& cli) {
  const auto ict = data / "ict-facekit", trc = data / "animface-facial-mocap/trc";
  std::filesystem::create_directories(dir);
  const nlohmann::json project = {
      {"format", "mocapblend-project"},
      {"version", 1},
      {"rig", animFaceRig(ict)},
      {"markers", {{"face", animFaceFaceMarkers()}, {"head", animFaceHeadMarkers()}}},
      {"basis", {{"neutral", {{"take", (trc / "EyebrowsMoCap.trc").string()}, {"frame", 0}}}}},
      {"masks", writeQuadrantMasks(dir / "masks")},
      {"solver", {{"mode", "localized"}, {"regularization", "relative"}}},
      {"takes", animFaceTakePaths(trc)}};
  const auto file = dir / "project.json";
  {
    std::FILE* out = std::fopen(file.string().c_str(), "w");
    if (!out) return "cannot write " + file.string();
    const std::string text = project.dump(2);
    std::fwrite(text.data(), 1, text.size(), out);
    std::fclose(out);
  }
  const std::string project_arg = "'" + file.string() + "'";
  if (cli("place-markers " + project_arg + " --landmarks '" +
          (data / "animface-facial-mocap/ict-landmarks.json").string() + "'") != 0)
    return "place-markers failed";
  if (cli("suggest-basis " + project_arg + " --take all --write --rest-from-rig") != 0) return "suggest-basis failed";
  return "";
}

} // namespace test_support
