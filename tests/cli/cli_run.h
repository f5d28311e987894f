#pragma once
// Runs the real `mocapblend` binary (MOCAPBLEND_CLI) for the CLI tests, with stdout and stderr captured.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "temp_dir.h"

namespace test_support {

struct CliRun {
  int code = -1;
  std::string out, err;
};

// A path as one shell word, for building a command line (the tests' paths contain no single quote).
inline std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

// Runs `mocapblend <args>` (args already shell-quoted) with stdin closed; the output goes through files in `dir`.
inline CliRun mocapblend(const std::string& args, const TempDir& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command =
      std::string("'") + MOCAPBLEND_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
}

} // namespace test_support
