#pragma once
// The 52 ARKit blendshape names in the column order of a Live Link Face CSV.
#include <string>
#include <vector>

#include "engine/mask/region_side.h"

namespace engine {

struct ArkitShape {
  std::string name; // as Live Link Face writes it in its CSV header ("EyeBlinkLeft"; ARKit itself says eyeBlinkLeft)
  std::string base; // the name without its side ("EyeBlink"); the name itself for shapes without a side
  FaceSide side = FaceSide::none; // JawLeft, MouthRight, ... are directions, not sides: none
};

// The 52 shapes, in Live Link Face's column order (EyeBlinkLeft ... TongueOut).
const std::vector<ArkitShape>& arkitShapes();

// The 9 head and eye rotation columns Live Link Face writes after the shapes (HeadYaw ... RightEyeRoll).
const std::vector<std::string>& liveLinkRotationColumns();

} // namespace engine
