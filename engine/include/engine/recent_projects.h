#pragma once
// RecentProjects: the studio's File > Open Recent list, most recent first, stored as JSON
// ({"format": "mocapblend-recent", "version": 1, "projects": ["/abs/a.json", ...]}) in configDirectory()/recent.json.
#include <filesystem>
#include <utility>
#include <vector>

#include "engine/core/status.h"

namespace engine {

class RecentProjects {
public:
  static constexpr int kMaxEntries = 10;

  // @param[in] file  where the list lives (usually configDirectory() / "recent.json"); empty = not stored
  explicit RecentProjects(std::filesystem::path file = {}) : file_(std::move(file)) {}

  // Reads the list. A missing file is an empty list, not an error; entries that are not absolute paths are dropped,
  // duplicates removed and the list cut to kMaxEntries.
  // @return ok, or a failure naming the file (not JSON, wrong format); the list is then left empty
  Status load();
  // Writes the list atomically, creating the folder. @return ok (also when no file is set), or the write failure
  Status save() const;

  // Moves `project` (made absolute and normal) to the front, dropping an older entry for the same file and the
  // oldest entries beyond kMaxEntries. Does not save.
  void add(const std::filesystem::path& project);
  // Removes `project` if listed. @return true if it was
  bool remove(const std::filesystem::path& project);
  // Removes the entries whose file no longer exists. @return how many were removed
  int pruneMissing();

  const std::vector<std::filesystem::path>& entries() const { return entries_; }
  const std::filesystem::path& file() const { return file_; }

private:
  std::filesystem::path file_;
  std::vector<std::filesystem::path> entries_; // absolute, most recent first, <= kMaxEntries
};

} // namespace engine
