#pragma once
// The Maya time unit of a frame rate, for the `timeUnit` line of a .anim file.
#include <string>

namespace engine {

// Maya's name for `rate` frames per second: game (15), film (24), pal (25), ntsc (30), show (48), palf (50),
// ntscf (60), or one of the "<N>fps" units of Maya 2017 and later (2fps ... 6000fps, 23.976fps, 29.97fps,
// 47.952fps, 59.94fps). A rate matches when it is within 1e-4 relative of the unit's rate (24000/1001 for 23.976).
// @param[in]  rate  frames per second, > 0
// @param[out] unit  the unit's name when there is one
// @return false when Maya has no unit for this rate (the .anim then keys in seconds, unit "sec")
bool mayaTimeUnit(double rate, std::string& unit);

} // namespace engine
