#pragma once
// The ICT-FaceKit fixture shared by the export benchmark (bench/export_bench.cpp) and the glTF consumer tests
// (tests/js/gltf_fixture.cpp): 25 of the rig's expression shapes, its rig description with the paintable face
// material, and four soft quadrant masks of the face tile.
#include <algorithm>
#include <array>
#include <filesystem>
#include <string>

#include "engine/mask/mask_image.h"
#include "engine/project/rig.h"

namespace test_support {

// The brow, cheek, nose, eye and mouth left/right pairs plus the jaw and two mouth shapes.
inline constexpr std::array<const char*, 25> kIctShapes = {
    "browDown_L",  "browDown_R",    "browInnerUp_L", "browInnerUp_R", "browOuterUp_L", "browOuterUp_R", "cheekPuff_L",
    "cheekPuff_R", "cheekSquint_L", "cheekSquint_R", "noseSneer_L",   "noseSneer_R",   "eyeBlink_L",    "eyeBlink_R",
    "eyeSquint_L", "eyeSquint_R",   "mouthSmile_L",  "mouthSmile_R",  "mouthFrown_L",  "mouthFrown_R",  "jawOpen",
    "jawLeft",     "jawRight",      "mouthPucker",   "mouthFunnel"};

// The regions of ictQuadrantMasks, in layer order.
inline constexpr std::array<const char*, 4> kIctQuadrants = {"left_upper", "right_upper", "left_lower", "right_lower"};

// The neutral and kIctShapes from the ICT-FaceKit folder, painted on the M_Face material.
inline engine::RigDescription ictRigDescription(const std::filesystem::path& ict) {
  engine::RigDescription description{ict / "generic_neutral_mesh.obj", {}, {"M_Face"}};
  for (const char* name : kIctShapes)
    description.shapes.push_back({name, {ict / (std::string(name) + ".obj")}});
  return description;
}

// Four soft quadrants of the face tile (left/right, upper/lower), with 0.08-wide seams at u, v = 0.5.
inline engine::MaskImage ictQuadrantMasks(int size) {
  engine::MaskImage masks(size, size, static_cast<int>(kIctQuadrants.size()));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float left = std::clamp((masks.texelCenterU(x) - 0.46f) / 0.08f, 0.0f, 1.0f);
      const float upper = std::clamp((masks.texelCenterV(y) - 0.46f) / 0.08f, 0.0f, 1.0f);
      masks.at(0, x, y) = left * upper;
      masks.at(1, x, y) = (1 - left) * upper;
      masks.at(2, x, y) = left * (1 - upper);
      masks.at(3, x, y) = (1 - left) * (1 - upper);
    }
  return masks;
}

} // namespace test_support
