#include "export_job.h"

#include <chrono>

#include "engine/export/take_output.h"
#include "engine/solve/region_rig_cache.h"
#include "ui_wake.h"

namespace studio {

ExportJob::~ExportJob() {
  if (worker_.joinable()) worker_.join();
}

bool ExportJob::start(const engine::Project& project, std::shared_ptr<const engine::RetargetSetup> setup,
                      engine::RegionRig rig, const std::filesystem::path& take, const std::filesystem::path& out) {
  if (running_.load() || !setup) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  progress_ = 0.0;
  worker_ = std::thread([this, project, setup = std::move(setup), rig = std::move(rig), take, out]() mutable {
    ExportResult result;
    result.out = out;
    engine::TakeCache cache;
    const engine::Take* loaded = cache.get(take, result.status);
    if (loaded) {
      engine::RegionRigCache rigs;
      rigs.put(setup->mode, std::move(rig));
      engine::TakeOutputOptions options;
      options.rigs = &rigs;
      result.status = engine::writeTakeOutput(project, *setup, *loaded, take.string(), out, options, result.summary,
                                              result.report, [this](double f) { progress_ = f; });
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(result);
    }
    running_ = false;
    wakeUi(); // the loop may sleep in glfwWaitEvents
  });
  return true;
}

bool ExportJob::takeResult(ExportResult& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_) return false;
  out = std::move(*result_);
  result_.reset();
  return true;
}

bool ExportJob::wait(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running_.load() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return !running_.load();
}

} // namespace studio
