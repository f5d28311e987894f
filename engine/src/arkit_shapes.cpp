#include "engine/export/arkit_shapes.h"

namespace engine {

const std::vector<ArkitShape>& arkitShapes() {
  static const std::vector<ArkitShape> kShapes = [] {
    // Live Link Face's header order (it differs from ARKit's enum order for JawLeft/JawRight and MouthLeft/Right).
    const char* names[] = {
        "EyeBlinkLeft",
        "EyeLookDownLeft",
        "EyeLookInLeft",
        "EyeLookOutLeft",
        "EyeLookUpLeft",
        "EyeSquintLeft",
        "EyeWideLeft",
        "EyeBlinkRight",
        "EyeLookDownRight",
        "EyeLookInRight",
        "EyeLookOutRight",
        "EyeLookUpRight",
        "EyeSquintRight",
        "EyeWideRight",
        "JawForward",
        "JawRight",
        "JawLeft",
        "JawOpen",
        "MouthClose",
        "MouthFunnel",
        "MouthPucker",
        "MouthRight",
        "MouthLeft",
        "MouthSmileLeft",
        "MouthSmileRight",
        "MouthFrownLeft",
        "MouthFrownRight",
        "MouthDimpleLeft",
        "MouthDimpleRight",
        "MouthStretchLeft",
        "MouthStretchRight",
        "MouthRollLower",
        "MouthRollUpper",
        "MouthShrugLower",
        "MouthShrugUpper",
        "MouthPressLeft",
        "MouthPressRight",
        "MouthLowerDownLeft",
        "MouthLowerDownRight",
        "MouthUpperUpLeft",
        "MouthUpperUpRight",
        "BrowDownLeft",
        "BrowDownRight",
        "BrowInnerUp",
        "BrowOuterUpLeft",
        "BrowOuterUpRight",
        "CheekPuff",
        "CheekSquintLeft",
        "CheekSquintRight",
        "NoseSneerLeft",
        "NoseSneerRight",
        "TongueOut",
    };
    // directions of the jaw and mouth, not left/right variants of one shape
    const std::string kDirections[] = {"JawRight", "JawLeft", "MouthRight", "MouthLeft"};
    std::vector<ArkitShape> shapes;
    for (const char* name : names) {
      ArkitShape s{name, name, FaceSide::none};
      bool direction = false;
      for (const auto& d : kDirections)
        direction = direction || s.name == d;
      const auto endsWith = [&](const std::string& suffix) {
        return s.name.size() > suffix.size() &&
               s.name.compare(s.name.size() - suffix.size(), suffix.size(), suffix) == 0;
      };
      if (!direction && endsWith("Left")) {
        s.side = FaceSide::left;
        s.base = s.name.substr(0, s.name.size() - 4);
      } else if (!direction && endsWith("Right")) {
        s.side = FaceSide::right;
        s.base = s.name.substr(0, s.name.size() - 5);
      }
      shapes.push_back(std::move(s));
    }
    return shapes;
  }();
  return kShapes;
}

const std::vector<std::string>& liveLinkRotationColumns() {
  static const std::vector<std::string> kColumns = {"HeadYaw",     "HeadPitch",     "HeadRoll",
                                                    "LeftEyeYaw",  "LeftEyePitch",  "LeftEyeRoll",
                                                    "RightEyeYaw", "RightEyePitch", "RightEyeRoll"};
  return kColumns;
}

} // namespace engine
