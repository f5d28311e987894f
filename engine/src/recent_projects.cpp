#include "engine/recent_projects.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "engine/io/atomic_file.h"

namespace engine {
namespace {

std::filesystem::path normalPath(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  return (ec ? path : absolute).lexically_normal();
}

} // namespace

Status RecentProjects::load() {
  entries_.clear();
  if (file_.empty()) return Status::success();
  std::error_code ec;
  if (!std::filesystem::exists(file_, ec)) return Status::success(); // first run
  std::ifstream in(file_, std::ios::binary);
  if (!in) return Status::failure(file_.string(), "cannot open for reading");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return Status::failure(file_.string(), std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || root.value("format", std::string()) != "mocapblend-recent")
    return Status::failure(file_.string(), "not a recent projects list (expected \"format\": \"mocapblend-recent\")");
  const auto it = root.find("projects");
  if (it == root.end() || !it->is_array())
    return Status::failure(file_.string(), "\"projects\": expected an array of project paths");
  // Read oldest first so that add() keeps the order and drops duplicates and overflow the same way it always does.
  for (auto entry = it->rbegin(); entry != it->rend(); ++entry)
    if (entry->is_string() && std::filesystem::path(entry->get<std::string>()).is_absolute())
      add(entry->get<std::string>());
  return Status::success();
}

Status RecentProjects::save() const {
  if (file_.empty()) return Status::success();
  std::error_code ec;
  std::filesystem::create_directories(file_.parent_path(), ec);
  if (ec) return Status::failure(file_.parent_path().string(), "cannot create the folder: " + ec.message());
  nlohmann::json root = {{"format", "mocapblend-recent"}, {"version", 1}, {"projects", nlohmann::json::array()}};
  for (const std::filesystem::path& entry : entries_)
    root["projects"].push_back(entry.string());
  const std::string text = root.dump(2) + "\n";
  return writeFileAtomically(file_, [&](std::ostream& out) {
    out << text;
    return std::string();
  });
}

void RecentProjects::add(const std::filesystem::path& project) {
  const std::filesystem::path path = normalPath(project);
  remove(path);
  entries_.insert(entries_.begin(), path);
  if (entries_.size() > static_cast<size_t>(kMaxEntries)) entries_.resize(kMaxEntries);
}

bool RecentProjects::remove(const std::filesystem::path& project) {
  const std::filesystem::path path = normalPath(project);
  const auto it = std::find(entries_.begin(), entries_.end(), path);
  if (it == entries_.end()) return false;
  entries_.erase(it);
  return true;
}

int RecentProjects::pruneMissing() {
  const size_t before = entries_.size();
  std::erase_if(entries_, [](const std::filesystem::path& entry) {
    std::error_code ec;
    return !std::filesystem::is_regular_file(entry, ec);
  });
  return static_cast<int>(before - entries_.size());
}

} // namespace engine
