#include "engine/export/region_shape_targets.h"

#include <cctype>
#include <set>

namespace engine {

std::string regionShapeTargetName(const std::string& shape, const std::string& region, bool global) {
  std::string name = global ? shape : shape + "_" + region;
  for (auto& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name.insert(name.begin(), '_');
  return name;
}

std::vector<RegionShapeTarget> allRegionShapeTargets(const std::vector<std::string>& region_names,
                                                     const std::vector<std::string>& shape_names, bool global) {
  std::vector<RegionShapeTarget> targets;
  std::set<std::string> taken = {"neutral"}; // export-rig's neutral.obj
  for (size_t k = 0; k < region_names.size(); ++k)
    for (size_t i = 0; i < shape_names.size(); ++i) {
      const std::string base = regionShapeTargetName(shape_names[i], region_names[k], global);
      std::string name = base;
      for (int suffix = 2; taken.count(name); ++suffix)
        name = base + "_" + std::to_string(suffix);
      taken.insert(name);
      targets.push_back({static_cast<int>(k), static_cast<int>(i), name});
    }
  return targets;
}

std::vector<RegionShapeTarget> nonZeroRegionShapeTargets(const RegionRig& rig, bool global) {
  std::vector<std::string> shape_names;
  for (const auto& s : rig.rig.shapes)
    shape_names.push_back(s.name);
  std::vector<RegionShapeTarget> kept;
  for (auto& target : allRegionShapeTargets(rig.region_names, shape_names, global)) {
    // the same product regionShapeDelta() forms, so "zero" means exactly what an exporter would write
    const auto& delta = rig.rig.shapes[static_cast<size_t>(target.shape)].delta;
    bool zero = true;
    for (Eigen::Index v = 0; v < delta.rows() && zero; ++v) {
      const Eigen::RowVector3f d = rig.region_weights(v, target.region) * delta.row(v);
      zero = d.x() == 0.0f && d.y() == 0.0f && d.z() == 0.0f;
    }
    if (!zero) kept.push_back(std::move(target));
  }
  return kept;
}

} // namespace engine
