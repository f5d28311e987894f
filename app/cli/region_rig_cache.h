#pragma once
// RegionRigCache: the project's region rig (rig meshes plus r_k(v)), loaded on first use and shared by every output
// that needs it (.anim targets, Live Link region shares, glTF meshes) and by every take of a batch. Thread-safe.
#include <map>
#include <memory>
#include <mutex>

#include "engine/project.h"
#include "engine/region_rig.h"
#include "engine/status.h"

namespace cli {

class RegionRigCache {
public:
  // The region rig of `project` for `mode` (loadRegionRig()), loaded once; a failed load is remembered and reported
  // again. Callers must pass the same project every time.
  // @return the rig, or nullptr with `status` set
  const engine::RegionRig* get(const engine::Project& project, engine::SolveMode mode, engine::Status& status);

private:
  std::mutex mutex_;
  std::map<engine::SolveMode, std::unique_ptr<engine::RegionRig>> rigs_;
  std::map<engine::SolveMode, engine::Status> failures_;
};

} // namespace cli
