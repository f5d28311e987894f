#include "document.h"

#include <algorithm>

#include "engine/project/take_lookup.h"

namespace studio {

std::vector<std::filesystem::path> timelineTakes(const engine::Project& project) {
  return engine::projectTakes(project);
}

engine::Project projectForSolve(const Document& doc) {
  engine::Project project = doc.project;
  project.takes = timelineTakes(doc.project);
  if (doc.unreadable_masks.empty()) return project;
  const auto unreadable = [&](const engine::MaskSource& m) { return doc.keptMaskFile(m.region) != nullptr; };
  const auto readable = std::find_if_not(project.masks.begin(), project.masks.end(), unreadable);
  if (readable == project.masks.end()) return project;
  const std::filesystem::path substitute = readable->path;
  for (engine::MaskSource& m : project.masks)
    if (unreadable(m)) m.path = substitute;
  return project;
}

std::vector<RegionShapeRow> regionShapeRows(const Document& doc, int k) {
  const int shapes = doc.rig.shapeCount();
  std::vector<RegionShapeRow> rows;
  if (k < 0 || k >= doc.influence.rows() || doc.influence.cols() != shapes) return rows;
  for (int i = 0; i < shapes; ++i)
    rows.push_back({doc.rig.shapes[static_cast<size_t>(i)].name, doc.influence(k, i),
                    doc.solved_shapes.size() == 0 || doc.solved_shapes(i, k) != 0});
  return rows;
}

} // namespace studio
