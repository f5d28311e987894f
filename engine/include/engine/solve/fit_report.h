#pragma once
// The fit of a solved take as one line for people: overall and per region, in mm, saying which regions were not
// counted because they weight no marker. The CLI's retarget and batch and the studio print the same text.
#include <string>
#include <vector>

#include "engine/solve/retarget.h"

namespace engine {

// "fit 0.42 mm (left_upper 0.31, right_upper 0.35, ...; not counted: chin, which weights no marker)"
// @param[in] summary       from retargetTake (mean_fit_rms, region_fit_rms)
// @param[in] region_names  #regions, the setup's
std::string fitReport(const RetargetSummary& summary, const std::vector<std::string>& region_names);

} // namespace engine
