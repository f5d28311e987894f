#pragma once
// Keeps the studio's per-user state (recent.json, mask recovery files) out of the real ~/.config in the UI tests
// (tests/ui) and GL tests (tests/gl): XDG_CONFIG_HOME points at a throw-away folder for a whole test executable
// (ConfigEnvironment) and at a fresh one for a single test (ScopedConfig).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

#include "temp_dir.h"

namespace test_support {

// Register one per test executable: ::testing::AddGlobalTestEnvironment(new ConfigEnvironment("ui")).
class ConfigEnvironment : public ::testing::Environment {
public:
  explicit ConfigEnvironment(std::string suite) : suite_(std::move(suite)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("mocapblend-test-" + suite_ + "-config-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    ::setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

private:
  std::string suite_;
  std::filesystem::path dir_;
};

// XDG_CONFIG_HOME pointing at a fresh folder for one test; the previous value comes back afterwards.
struct ScopedConfig {
  TempDir dir;
  std::string previous;
  ScopedConfig() {
    if (const char* value = std::getenv("XDG_CONFIG_HOME")) previous = value;
    ::setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
  }
  ~ScopedConfig() { ::setenv("XDG_CONFIG_HOME", previous.c_str(), 1); }
  ScopedConfig(const ScopedConfig&) = delete;
  ScopedConfig& operator=(const ScopedConfig&) = delete;
  // where the studio keeps its files under it
  std::filesystem::path config() const { return dir / "config" / "mocapblend"; }
};

} // namespace test_support
