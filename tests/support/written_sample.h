#pragma once
// The bundled sample (engine/sample/sample_project.h) written to a fresh temporary folder and read back, for the
// engine tests that export or solve it: its project, a take cache and the retarget set-up.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/retarget.h"
#include "temp_dir.h"

namespace test_support {

struct WrittenSample {
  TempDir dir; // the sample is in dir / "sample"
  engine::Project project;
  engine::TakeCache cache;

  WrittenSample() {
    engine::SampleProjectSummary summary;
    EXPECT_TRUE(engine::writeSampleProject(dir / "sample", &summary).ok());
    EXPECT_TRUE(engine::readProject(summary.project, project).ok());
  }
  // The project's retarget set-up with `overrides`.
  engine::RetargetSetup setup(const engine::RetargetOverrides& overrides = {}) {
    engine::RetargetSetup out;
    EXPECT_TRUE(engine::prepareRetarget(project, overrides, cache, out).ok());
    return out;
  }
  // A take, read through the cache (it must read).
  const engine::Take& take(const std::filesystem::path& path) {
    engine::Status status;
    const engine::Take* read = cache.get(path, status);
    EXPECT_NE(read, nullptr) << status.text();
    return *read;
  }
};

} // namespace test_support
