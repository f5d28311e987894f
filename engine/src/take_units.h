#pragma once
// Private: length units of mocap files (C3D POINT:UNITS, TRC Units) to millimetres.
#include <optional>
#include <string_view>

namespace engine::detail {

// Millimetres per `units` (case-insensitive, surrounding spaces ignored): "mm"/"millimeter(s)"/"millimetre(s)" 1,
// "cm"/"centimeter..." 10, "dm"/"decimeter..." 100, "m"/"meter(s)"/"metre(s)" and truncated forms starting with
// "met" (Peak's 4-character "mete") 1000, "in"/"inch(es)" 25.4. nullopt for anything else (including "").
std::optional<double> millimetresPerUnit(std::string_view units);

} // namespace engine::detail
