// The two CLI commands that make a session's edits on the files (place-markers: the markers' UVs; import-masks: the
// masks) write exactly the bytes they wrote before they shared their edits with engine::ProjectSession. The golden
// files in data/ were written by `mocapblend` before that change, on the sample `make-sample` writes.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::mocapblend;
using test_support::quoted;
using test_support::readText;

const fs::path kGolden = fs::path(MOCAPBLEND_SOURCE_DIR) / "tests/cli/data";

TEST(CliSessionEdits, PlaceMarkersAndImportMasksWriteTheSameBytesAsBefore) {
  test_support::TempDir dir;
  ASSERT_EQ(mocapblend("make-sample " + quoted(dir / "s"), dir).code, 0);
  const fs::path project = dir / "s" / "project.json";

  test_support::CliRun run =
      mocapblend("place-markers " + quoted(project) + " --out " + quoted(dir / "s/placed.json"), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(readText(dir / "s/placed.json"), readText(kGolden / "place_markers_sample.json"));

  // a set whose right_upper.png differs from the project's: it is copied beside it as right_upper-1.png
  ASSERT_EQ(mocapblend("export-masks " + quoted(project) + " --out " + quoted(dir / "set"), dir).code, 0);
  fs::copy_file(dir / "s/masks/left_upper.png", dir / "set/right_upper.png", fs::copy_options::overwrite_existing);
  run = mocapblend("import-masks " + quoted(project) + " " + quoted(dir / "set"), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "imported 1024x1024 masks into " + project.string() + " (1 new files)\n");
  EXPECT_EQ(readText(project), readText(kGolden / "import_masks_sample.json"));
  EXPECT_EQ(readText(dir / "s/masks/right_upper-1.png"), readText(dir / "set/right_upper.png"));
  EXPECT_EQ(readText(dir / "s/masks/left_lower.png"), readText(dir / "set/left_lower.png")) << "reused, unchanged";
}

} // namespace
