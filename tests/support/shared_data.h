#pragma once
// Access to the real third-party data in ../shared/data for tests.
// A test that needs it skips with a visible reason when the folder is absent, but FAILS when the environment
// variable MOCAPBLEND_REQUIRE_DATA is set (CI sets it), so missing data can never pass silently in CI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace test_support {

// Absolute path of `relative` inside the shared data folder (MOCAPBLEND_SHARED_DATA).
inline std::filesystem::path sharedData(const char* relative) {
  return std::filesystem::path(MOCAPBLEND_SHARED_DATA) / relative;
}

// True when CI demands the real data (MOCAPBLEND_REQUIRE_DATA set and not "0").
inline bool sharedDataRequired() {
  const char* value = std::getenv("MOCAPBLEND_REQUIRE_DATA");
  return value != nullptr && value[0] != '\0' && std::string(value) != "0";
}

} // namespace test_support

// Use at the top of a TEST body: skips (or fails under MOCAPBLEND_REQUIRE_DATA) when `required` does not exist.
#define MOCAPBLEND_REQUIRE_SHARED_DATA(required)                                                                       \
  do {                                                                                                                 \
    const std::filesystem::path required_path_ = (required);                                                           \
    if (!std::filesystem::exists(required_path_)) {                                                                    \
      if (test_support::sharedDataRequired())                                                                          \
        FAIL() << "MOCAPBLEND_REQUIRE_DATA is set but the shared data is missing: " << required_path_;                 \
      GTEST_SKIP() << "shared data not found: " << required_path_;                                                     \
    }                                                                                                                  \
  } while (0)
