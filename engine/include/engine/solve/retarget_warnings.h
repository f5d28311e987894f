#pragma once
// What `info`, `retarget`, `batch` and the studio tell the user about a prepared solve and a solved take: the basis
// diagnostics (near-duplicate poses, shapes given the same frames, what each region observes) and the head-marker
// fit after stabilization (basis_diagnostics.h, head_fit.h).
#include <string>
#include <vector>

#include "engine/io/take.h"
#include "engine/project/project.h"
#include "engine/solve/head_fit.h"
#include "engine/solve/retarget.h"
#include "engine/suggest/basis_diagnostics.h"

namespace engine {

// The diagnostics of a prepared set-up: its S and A, and the project's poses in rig order.
BasisDiagnostics setupDiagnostics(const Project& project, const RetargetSetup& setup);

// The warnings of a set-up: near-duplicate poses and shapes sharing frames (basisWarnings). The per-region
// observation report is not among them: a region that does not see the jaw is normal, and `info` and the studio show
// it (observationReport).
std::vector<std::string> setupWarnings(const Project& project, const RetargetSetup& setup);

// The head fit of a take under a set-up's stabilizer, frame by frame (for `info` and the studio's timeline curve).
// @param[out] head_rms  #frames head-marker RMS after alignment (mm), NaN where a frame is not aligned
// @return ok, or the binding error
Status takeHeadFit(const RetargetSetup& setup, const Take& take, const std::string& file, std::vector<float>& head_rms);

// The warnings of a solved take: the head-marker fit when frames exceed the threshold, and head markers that are not
// rigid over the take. Empty without head markers.
std::vector<std::string> takeHeadWarnings(const RetargetSetup& setup, const Take& take, const std::string& file,
                                          const RetargetSummary& summary);

} // namespace engine
