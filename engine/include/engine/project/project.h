#pragma once
// Project: the JSON project file (format "mocapblend-project", version 1). See docs/PROJECT_FORMAT.md.
// Paths are stored relative to the project file (or absolute) and held here as absolute paths. Unknown keys survive a
// save.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/mask_set.h"
#include "engine/project/rig.h"
#include "solver/settings.h"

namespace engine {

// One basis pose: a take and a 0-based frame, or an inclusive frame range to average; or, for a shape, taken from the
// rig ("rig" in the file): the basis neutral frame's markers plus the rig's delta at each marker's surface point.
struct BasisFrames {
  std::filesystem::path take; // empty when from_rig
  int first = 0;
  int last = 0; // == first for a single frame
  bool from_rig = false;

  static BasisFrames rig() { return {{}, 0, 0, true}; }
  bool operator==(const BasisFrames&) const = default;
};

enum class SolveMode { localized, global };
const char* solveModeName(SolveMode mode);
bool parseSolveMode(const std::string& text, SolveMode& out);

// The solver settings of a new project: relative regularization, damping 0, smoothing 1 (chosen on the AnimFace
// takes: docs/RESULTS.md).
solver::Settings defaultSolverSettings();

struct Project {
  std::filesystem::path file; // the project file itself (absolute); paths below are absolute too

  RigDescription rig;

  std::vector<std::string> face_markers;            // solved, in project order
  std::vector<std::string> head_markers;            // rigid, for stabilization: none, or at least 3
  std::map<std::string, Eigen::Vector2d> marker_uv; // face marker -> UV in [0,1]^2 (may be incomplete before
                                                    // place-markers)

  BasisFrames basis_neutral;
  std::map<std::string, BasisFrames> basis_shapes; // rig shape name -> its pose

  std::vector<MaskSource> masks; // one region per mask, in project order

  SolveMode mode = SolveMode::localized;
  // New projects: damping and smoothing relative to each region's data term, with the defaults of
  // docs/PROJECT_FORMAT.md. A file without "solver.regularization" reads as absolute (its numbers keep their meaning).
  solver::Settings solver = defaultSolverSettings();
  // A region solves only the shapes whose region influence reaches this (region_influence.h); 0 solves every shape.
  double min_influence = 0.05;

  std::vector<std::filesystem::path> takes;

  std::string document; // the JSON as read (or last written): keys this version does not know are kept from it

  // Rig shapes without a basis pose, in rig order. Such a project loads (to be completed in the studio or with
  // `mocapblend suggest-basis`), but cannot be retargeted.
  std::vector<std::string> shapesWithoutPose() const;
  bool anyPoseFromRig() const;

  // UVs of the face markers in project order; false (and `missing` names the first) when one has none.
  bool faceMarkerUvs(std::vector<Eigen::Vector2d>& out, std::string* missing = nullptr) const;
};

// Reads and validates a project file: JSON syntax, format and version, types, and the rules of docs/PROJECT_FORMAT.md
// that need no other file (marker lists, UV range, basis frames >= 0, solver settings). Rig shapes without a basis
// pose are not an error here (see Project::shapesWithoutPose); projectProblems lists them.
// @return ok, or a Status naming the project file and the first problem (with the JSON key path).
Status readProject(const std::filesystem::path& path, Project& out);

// Every problem readProject would find in the file, not just the first (for `mocapblend info`).
std::vector<std::string> projectProblems(const std::filesystem::path& path);

// Writes the project to `path` atomically, with paths relative to `path`'s folder, except those that project.document
// (the file as read) spelled absolute: they stay absolute. Keys in project.document that this version does not know
// are kept. Updates project.file and project.document on success.
// @param[in] write_to  where the bytes go, if not `path` (a FileTransaction's staging path for `path`); the paths
//                      inside are still relative to `path`'s folder
Status writeProject(const std::filesystem::path& path, Project& project, const std::filesystem::path& write_to = {});

} // namespace engine
