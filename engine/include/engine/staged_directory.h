#pragma once
// StagedDirectory: writing a set of files into a folder all at once. The files go to a hidden staging folder inside
// the destination first; commit() moves them into place, and a StagedDirectory destroyed without commit() removes the
// staging folder, so a failed export leaves no partial set behind.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/status.h"

namespace engine {

class StagedDirectory {
public:
  StagedDirectory() = default;
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Creates `destination` (and its parents) if needed and an empty staging folder inside it.
  // @return ok, or a failure naming `destination` (cannot create it, or it is a file).
  Status begin(const std::filesystem::path& destination);

  // Where to write file `name` (a plain file name) for now; the file is moved to destination/name by commit().
  std::filesystem::path stage(const std::string& name);

  // Moves every staged file into the destination (replacing files of the same name) and removes the staging folder.
  // @return ok, or a failure naming the file that could not be moved (files moved before it stay moved).
  Status commit();

private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  std::vector<std::string> names_;
};

} // namespace engine
