#pragma once
// What an atomic write must never leave behind (engine/atomic_file.h, engine/file_transaction.h), for the tests that
// make writes fail or kill them: staging folders and temporaries.
#include <filesystem>
#include <string>
#include <vector>

namespace test_support {

// Entries under `dir`, at any depth, named like a staging folder (".mocapblend-staging-") or a temporary (".tmp-").
inline std::vector<std::string> writeLeftovers(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".mocapblend-staging-") != std::string::npos || name.find(".tmp-") != std::string::npos)
      names.push_back(e.path().string());
  }
  return names;
}

} // namespace test_support
