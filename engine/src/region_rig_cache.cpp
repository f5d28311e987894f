#include "engine/solve/region_rig_cache.h"

namespace engine {

const RegionRig* RegionRigCache::get(const Project& project, SolveMode mode, Status& status) {
  // one lock for the load too: a second take waits for the first load instead of loading the rig again
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = rigs_.find(mode); it != rigs_.end()) return it->second.get();
  if (auto it = failures_.find(mode); it != failures_.end()) {
    status = it->second;
    return nullptr;
  }
  auto rig = std::make_unique<RegionRig>();
  if (Status s = loadRegionRig(project, mode, *rig); !s) {
    failures_[mode] = s;
    status = s;
    return nullptr;
  }
  return rigs_.emplace(mode, std::move(rig)).first->second.get();
}

void RegionRigCache::put(SolveMode mode, RegionRig rig) {
  std::lock_guard<std::mutex> lock(mutex_);
  failures_.erase(mode);
  rigs_[mode] = std::make_unique<RegionRig>(std::move(rig));
}

} // namespace engine
