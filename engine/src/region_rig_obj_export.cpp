#include "engine/export/region_rig_obj_export.h"

#include "engine/io/file_transaction.h"
#include "engine/io/obj_mesh_writer.h"

namespace engine {

Status exportRegionRigObj(const RegionRig& rig, bool global, const std::filesystem::path& dir,
                          std::vector<RegionShapeTarget>* written) {
  std::vector<RegionShapeTarget> targets = nonZeroRegionShapeTargets(rig, global);
  // a shape its region does not solve (region influence) has weight 0 there: no target for it
  std::erase_if(targets, [&](const RegionShapeTarget& t) { return !rig.solves(t.region, t.shape); });
  FileTransaction staged;
  if (Status s = staged.begin(dir); !s) return s;
  const Mesh& neutral = rig.rig.neutral;
  // messages name the final file, not the staging folder
  const auto write = [&](const std::string& name, const Mesh::RowsX3f* positions) {
    Status s = writeObjMesh(staged.stage(dir / name), neutral, positions);
    if (!s) s.file = (dir / name).string();
    return s;
  };
  if (Status s = write("neutral.obj", nullptr); !s) return s;
  Mesh::RowsX3f positions;
  for (const auto& target : targets) {
    positions = neutral.V + regionShapeDelta(rig, target.region, target.shape);
    if (Status s = write(target.name + ".obj", &positions); !s) return s;
  }
  if (Status s = staged.commit(); !s) return s;
  if (written) *written = targets;
  return Status::success();
}

} // namespace engine
