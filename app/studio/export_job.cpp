#include "export_job.h"

#include <utility>

#include "engine/export/take_output.h"
#include "engine/solve/region_rig_cache.h"

namespace studio {

bool ExportJob::start(const engine::Project& project, std::shared_ptr<const engine::RetargetSetup> setup,
                      engine::RegionRig rig, const std::filesystem::path& take, const std::filesystem::path& out) {
  if (job_.running() || !setup) return false; // (before copying the project and the rig)
  return job_.start([project, setup = std::move(setup), rig = std::move(rig), take,
                     out](BackgroundJob<ExportResult>::Context& context) mutable {
    ExportResult result;
    result.out = out;
    engine::TakeCache cache;
    const engine::Take* loaded = cache.get(take, result.status);
    if (!loaded) return result;
    engine::RegionRigCache rigs;
    rigs.put(setup->mode, std::move(rig));
    engine::TakeOutputOptions options;
    options.rigs = &rigs;
    result.status = engine::writeTakeOutput(project, *setup, *loaded, take.string(), out, options, result.summary,
                                            result.report, [&](double f) { context.setProgress(f); });
    return result;
  });
}

} // namespace studio
