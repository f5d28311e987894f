#pragma once
// The 41 marker names of the AnimFace takes, in file order (../shared/data/animface-facial-mocap/README.md; the
// spelling is upstream's, including the lower-case "Rcheek_up").
#include <string>
#include <vector>

namespace test_support {

inline const std::vector<std::string>& animFaceMarkers() {
  static const std::vector<std::string> names = {
      "ForeHead_M",     "ForeHead_L", "ForeHead_R",      "Leyebrow_M",       "Leyebrow_Inside", "Leyebrow_Outside",
      "Eyebrow_Center", "Reyebrow_M", "Reyebrow_Inside", "Reyebrow_Outside", "NoseTop",         "NoseHead",
      "NoseHead_L",     "NoseHead_R", "Leye_Up",         "Leye_Down",        "Leye_Inside",     "Leye_Outside",
      "Reye_Up",        "Reye_Down",  "Reye_Inside",     "Reye_Outside",     "Lcheek_Up",       "Lcheek_Down",
      "Lcheek_Outside", "Rcheek_up",  "Rcheek_Down",     "Rcheek_Outside",   "Mouth_Up",        "Mouth_Down",
      "Mouth_UpL1",     "Mouth_Lend", "Mouth_UpR1",      "Mouth_Rend",       "Mouth_DownL",     "Mouth_DownR",
      "Chin",           "Chin_R1",    "Chin_R2",         "Chin_L1",          "Chin_L2"};
  return names;
}

} // namespace test_support
