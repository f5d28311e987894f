#pragma once
// ExportJob: File > Export on a worker thread (a BackgroundJob). It solves the current take with the solve set-up the
// studio shows (the masks as painted, not as last saved) and writes it through engine::writeTakeOutput(), the code
// behind `mocapblend retarget --out` and `batch`, so the studio exports exactly what the command line does.
#include <filesystem>
#include <memory>
#include <string>

#include "background_job.h"
#include "engine/core/status.h"
#include "engine/project/project.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"

namespace studio {

struct ExportResult {
  engine::Status status; // names the take or the output file when it failed
  std::filesystem::path out;
  std::string report; // writeTakeOutput()'s extra line (glTF sizes, key reduction), or ""
  engine::RetargetSummary summary;
};

class ExportJob {
public:
  // Starts an export; refused (false) while one runs or without a set-up.
  // @param[in] project  copied
  // @param[in] setup    the solve set-up of the studio's current solve (shared, read-only)
  // @param[in] rig      the rig with the painted masks' r_k(v), for the formats that need it (moved in)
  // @param[in] take     the take file to solve
  // @param[in] out      the file to write; its extension picks the format
  bool start(const engine::Project& project, std::shared_ptr<const engine::RetargetSetup> setup, engine::RegionRig rig,
             const std::filesystem::path& take, const std::filesystem::path& out);
  bool running() const { return job_.running(); }
  double progress() const { return job_.progress(); }
  // Moves a finished result out (once). @return false if none is ready
  bool takeResult(ExportResult& out) { return job_.takeResult(out); }
  // Blocks (on a condition variable) until the export is done or `seconds` passed. @return true if nothing is
  // running any more
  bool wait(double seconds = 1e9) { return job_.wait(seconds); }

private:
  BackgroundJob<ExportResult> job_;
};

} // namespace studio
