#pragma once
// RegionRigCache: the project's region rig (rig meshes plus r_k(v)), loaded on first use and shared by every output
// that needs it (.anim targets, Live Link region shares, glTF meshes) and by every take of a batch. Thread-safe.
#include <map>
#include <memory>
#include <mutex>

#include "engine/core/status.h"
#include "engine/project/project.h"
#include "engine/solve/region_rig.h"

namespace engine {

class RegionRigCache {
public:
  // The region rig of `project` for `mode` (loadRegionRig()), loaded once; a failed load is remembered and reported
  // again. Callers must pass the same project every time.
  // @return the rig, or nullptr with `status` set
  const RegionRig* get(const Project& project, SolveMode mode, Status& status);
  // Uses `rig` for `mode` instead of loading it (the studio exports the masks as painted, not as last saved).
  void put(SolveMode mode, RegionRig rig);

private:
  std::mutex mutex_;
  std::map<SolveMode, std::unique_ptr<RegionRig>> rigs_;
  std::map<SolveMode, Status> failures_;
};

} // namespace engine
