#include "engine/staged_directory.h"

#include <atomic>
#include <system_error>
#include <unistd.h>

namespace engine {

StagedDirectory::~StagedDirectory() {
  if (staging_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

Status StagedDirectory::begin(const std::filesystem::path& destination) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(destination, ec) && !fs::is_directory(destination, ec))
    return Status::failure(destination.string(), "is not a folder");
  fs::create_directories(destination, ec);
  if (!fs::is_directory(destination))
    return Status::failure(destination.string(), ec ? "cannot create the folder: " + ec.message() : "is not a folder");
  // unique per process and per call, so parallel exports into one folder do not share a staging folder
  static std::atomic<int> counter{0};
  const fs::path staging =
      destination / (".mocapblend-staging-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  if (!fs::create_directory(staging, ec))
    return Status::failure(destination.string(), "cannot create a staging folder: " + (ec ? ec.message() : "exists"));
  destination_ = destination;
  staging_ = staging;
  names_.clear();
  return Status::success();
}

std::filesystem::path StagedDirectory::stage(const std::string& name) {
  names_.push_back(name);
  return staging_ / name;
}

Status StagedDirectory::commit() {
  namespace fs = std::filesystem;
  for (const auto& name : names_) {
    std::error_code ec;
    if (!fs::exists(staging_ / name)) continue; // staged but never written
    fs::rename(staging_ / name, destination_ / name, ec);
    if (ec) return Status::failure((destination_ / name).string(), "cannot move the file into place: " + ec.message());
  }
  std::error_code ec;
  fs::remove_all(staging_, ec);
  staging_.clear();
  return Status::success();
}

} // namespace engine
