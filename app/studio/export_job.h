#pragma once
// ExportJob: File > Export on a worker thread. It solves the current take with the solve set-up the studio shows (the
// masks as painted, not as last saved) and writes it through engine::writeTakeOutput(), the code behind
// `mocapblend retarget --out` and `batch`, so the studio exports exactly what the command line does.
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "engine/core/status.h"
#include "engine/project/project.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"

namespace studio {

struct ExportResult {
  engine::Status status;
  std::filesystem::path out;
  std::string report; // writeTakeOutput()'s extra line (glTF sizes, key reduction), or ""
  engine::RetargetSummary summary;
};

class ExportJob {
public:
  ExportJob() = default;
  ~ExportJob(); // waits for the worker
  ExportJob(const ExportJob&) = delete;
  ExportJob& operator=(const ExportJob&) = delete;

  // Starts an export; refused (false) while one runs.
  // @param[in] project  copied
  // @param[in] setup    the solve set-up of the studio's current solve (shared, read-only)
  // @param[in] rig      the rig with the painted masks' r_k(v), for the formats that need it (moved in)
  // @param[in] take     the take file to solve
  // @param[in] out      the file to write; its extension picks the format
  bool start(const engine::Project& project, std::shared_ptr<const engine::RetargetSetup> setup, engine::RegionRig rig,
             const std::filesystem::path& take, const std::filesystem::path& out);
  bool running() const { return running_.load(); }
  double progress() const { return progress_.load(); }
  // Moves a finished result out (once). @return false if none is ready
  bool takeResult(ExportResult& out);
  // Blocks until the export is done or `seconds` passed. @return true if nothing is running any more
  bool wait(double seconds);

private:
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<double> progress_{0.0};
  std::mutex mutex_;
  std::optional<ExportResult> result_;
};

} // namespace studio
