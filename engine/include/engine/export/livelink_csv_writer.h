#pragma once
// Writing solved weights as a Live Link Face CSV (the layout of Epic's Live Link Face app, which Unreal's
// LiveLinkFaceImporter and many Blender/Maya scripts read).
#include <filesystem>
#include <string>

#include "engine/core/status.h"
#include "engine/export/livelink_mapping.h"
#include "engine/solve/take_weights.h"

namespace engine {

// The Live Link Face timecode of a moment `seconds` after the start of the take: HH:MM:SS:FF.mmm, where FF counts
// frames at 60 fps (the app's default rate) and .mmm is the thousandths of a frame (rounded to the nearest), so any
// take rate is represented. Hours wrap at 24. Example: 1.5 s -> "00:00:01:30.000", 1/120 s -> "00:00:00:00.500".
std::string liveLinkTimecode(double seconds);

// Writes `Timecode,BlendShapeCount,<52 ARKit names>,<9 head/eye rotations>`, then one row per frame: the timecode of
// frame j (j / rate), BlendShapeCount 61 (52 shapes + 9 rotations, as the app writes it), the 52 columns of `mapping`
// (0 where no rig shape feeds them), and 0 for the 9 rotations (a marker solve has no eye gaze; head motion is
// removed by stabilization). Shortest round-trip digits, no exponent. Atomic.
// @return ok, or a failure naming `path` (a write error); on failure the old file is untouched.
Status writeLiveLinkCsv(const std::filesystem::path& path, const TakeWeights& weights, const LiveLinkMapping& mapping);

} // namespace engine
