#pragma once
// Basis suggestion for a project: stabilize range-of-motion takes against the project's basis neutral frame, predict
// each rig shape's marker displacement from the rig, and find where the actor holds each shape (basis_suggestion.h).
// With several takes, each shape takes the best hold of any of them.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/solve/retarget.h"
#include "engine/suggest/basis_suggestion.h"
#include "engine/suggest/rig_marker_poses.h"

namespace engine {

struct SearchedTake {
  std::filesystem::path path;
  int frames = 0;
  double rate = 0.0;
  int unstabilized_frames = 0; // frames without enough head markers (never chosen)
};

struct TakeBasisSuggestion {
  std::vector<SearchedTake> takes;      // BasisHold::take indexes this
  RigMarkerPoses rig_poses;             // the similarity rig -> take and its fit
  std::vector<std::string> shape_names; // the matched shapes, in rig order
  std::vector<ShapeSuggestion> shapes;  // one per shape_names entry (ShapeSuggestion::shape indexes the rig)
  BasisSuggestionOptions options;       // as used (rate: the first take's)
};

// @param[in] project  needs basis.neutral and every face marker's UV (place-markers)
// @param[in] rig      the project's loaded rig
// @param[in] takes    the takes to search (>= 1): the project's own, or other files
// @param[in] shapes   rig shape names to match; empty = every shape
// @param[out] out     the suggestions
// @return ok, or an error naming the file: an unknown shape, a missing UV, the neutral frame, a take.
Status suggestBasisFromTakes(const Project& project, const Rig& rig, const std::vector<std::filesystem::path>& takes,
                             const std::vector<std::string>& shapes, TakeCache& cache, TakeBasisSuggestion& out,
                             BasisSuggestionOptions options = {});

// The pose a hold stands for: its take and frames (a single frame or a range).
BasisFrames suggestedPose(const TakeBasisSuggestion& suggestion, const BasisHold& hold);

// Writes the confident suggestions into project.basis_shapes (others are left as they were).
// @return the names of the shapes written
std::vector<std::string> applyBasisSuggestion(const TakeBasisSuggestion& suggestion, Project& project);

} // namespace engine
