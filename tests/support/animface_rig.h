#pragma once
// The AnimFace takes on the ICT-FaceKit rig as the project files of the tests and docs/RESULTS.md describe them: the
// rig with its L/R pairs merged into symmetric shapes (the actor's range of motion is symmetric), head markers on the
// nose bridge and the eye corners (as the data's README suggests), the other markers as face markers, the four takes.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "animface_markers.h"

namespace test_support {

inline const std::vector<std::string>& animFaceTakes() {
  static const std::vector<std::string> takes = {"EyebrowsMoCap.trc", "JawMoCap.trc", "CheeksMoCap.trc",
                                                 "NoseMoCap.trc"};
  return takes;
}

inline const std::vector<std::string>& animFaceHeadMarkers() {
  static const std::vector<std::string> head = {"NoseTop", "Leye_Inside", "Reye_Inside", "Leye_Outside",
                                                "Reye_Outside"};
  return head;
}

// The markers that are not head markers, in file order.
inline std::vector<std::string> animFaceFaceMarkers() {
  const auto& head = animFaceHeadMarkers();
  std::vector<std::string> face;
  for (const std::string& m : animFaceMarkers())
    if (std::find(head.begin(), head.end(), m) == head.end()) face.push_back(m);
  return face;
}

// The project's "rig" block: 10 merged L/R pairs and 5 single shapes of the ICT folder, painted on M_Face.
inline nlohmann::json animFaceRig(const std::filesystem::path& ict) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const char* pair : {"browDown", "browInnerUp", "browOuterUp", "cheekPuff", "cheekSquint", "eyeBlink",
                           "eyeSquint", "mouthFrown", "mouthSmile", "noseSneer"})
    shapes.push_back(
        {{"name", pair},
         {"mesh", {(ict / (std::string(pair) + "_L.obj")).string(), (ict / (std::string(pair) + "_R.obj")).string()}}});
  for (const char* single : {"jawOpen", "jawLeft", "jawRight", "mouthFunnel", "mouthPucker"})
    shapes.push_back({{"name", single}, {"mesh", (ict / (std::string(single) + ".obj")).string()}});
  return {{"neutral", (ict / "generic_neutral_mesh.obj").string()}, {"shapes", shapes}, {"mask_materials", {"M_Face"}}};
}

// The four takes' paths in `trc` (the AnimFace trc folder).
inline nlohmann::json animFaceTakePaths(const std::filesystem::path& trc) {
  nlohmann::json takes = nlohmann::json::array();
  for (const auto& t : animFaceTakes())
    takes.push_back((trc / t).string());
  return takes;
}

} // namespace test_support
