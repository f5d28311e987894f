#include "mask_autosave.h"

#include "engine/mask/mask_recovery.h"

namespace studio {

bool MaskAutosave::start(const std::filesystem::path& file, const std::filesystem::path& project,
                         const engine::MaskSet& masks) {
  if (job_.running()) return false; // (before copying the masks)
  return job_.start([file, project, copy = masks](BackgroundJob<engine::Status>::Context&) {
    return engine::writeMaskRecovery(file, project, copy);
  });
}

std::optional<engine::Status> MaskAutosave::takeResult() {
  engine::Status status;
  if (!job_.takeResult(status)) return std::nullopt;
  return status;
}

} // namespace studio
