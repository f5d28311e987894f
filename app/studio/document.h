#pragma once
// Document: the studio's name for the open project, an engine::ProjectSession (the project, the masks, every edit and
// its undo, what changed), and the studio's readings of it: the timeline's takes, the project a background solve
// gets, the Regions panel's shape rows.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/project/project.h"
#include "engine/project/project_session.h"

namespace studio {

using Document = engine::ProjectSession;
using MarkerSurfacePoint = engine::MarkerLayoutPoint;

// The takes the timeline lists: the project's takes, then the takes its basis poses come from (a training take), each
// once. The timeline's take index counts in this list.
std::vector<std::filesystem::path> timelineTakes(const engine::Project& project);

// The project as the background solves get it: the document's project with takes = timelineTakes() (the take index
// counts there), and the mask path of each unreadable region replaced by a readable one of the same size
// (engine::prepareRetarget reads the mask files; the solve then uses the live m_k(q) of the masks as painted, so
// the substitute's content never reaches the result).
engine::Project projectForSolve(const Document& document);

// One row of the Regions panel's shape list: a shape, its region influence in the region, whether the region solves
// it (the panel greys the others).
struct RegionShapeRow {
  std::string name;
  double influence = 0.0;
  bool solved = true;
};
// The rows for region `region`, in rig order; empty when the influence is not known.
std::vector<RegionShapeRow> regionShapeRows(const Document& document, int region);

} // namespace studio
