// The two CLI commands that make a session's edits on the files (place-markers: the markers' UVs; import-masks: the
// masks) write exactly the bytes they wrote before they shared their edits with engine::ProjectSession. The golden
// files in data/ were written by `mocapblend` before that change, on the sample `make-sample` writes, built with GCC
// (scripts/test's build). Built with another compiler (clang, in scripts/test-asan), the markers' alignment
// (a least-squares fit refined by ICP) rounds differently, so place-markers' UVs are compared within a tolerance there
// and everything else byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::mocapblend;
using test_support::quoted;
using test_support::readText;

const fs::path kGolden = fs::path(MOCAPBLEND_SOURCE_DIR) / "tests/cli/data";

// `written` is the golden project file: the same bytes under GCC; under another compiler, the same JSON but for
// the markers' UVs, which agree within 2e-3 (clang -O1 against GCC -O3 differ by up to about 6e-4).
void expectSameProject(const fs::path& written, const fs::path& golden) {
#if defined(__GNUC__) && !defined(__clang__)
  EXPECT_EQ(readText(written), readText(golden));
#else
  nlohmann::json got = nlohmann::json::parse(readText(written)), expected = nlohmann::json::parse(readText(golden));
  const nlohmann::json got_uv = got["markers"]["uv"], expected_uv = expected["markers"]["uv"];
  got["markers"].erase("uv");
  expected["markers"].erase("uv");
  EXPECT_EQ(got, expected);
  ASSERT_EQ(got_uv.size(), expected_uv.size());
  for (const auto& [name, uv] : expected_uv.items()) {
    ASSERT_TRUE(got_uv.contains(name)) << name;
    for (size_t c = 0; c < 2; ++c)
      EXPECT_NEAR(got_uv[name][c].get<double>(), uv[c].get<double>(), 2e-3) << name;
  }
#endif
}

TEST(CliSessionEdits, PlaceMarkersAndImportMasksWriteTheSameBytesAsBefore) {
  test_support::TempDir dir;
  ASSERT_EQ(mocapblend("make-sample " + quoted(dir / "s"), dir).code, 0);
  const fs::path project = dir / "s" / "project.json";

  test_support::CliRun run =
      mocapblend("place-markers " + quoted(project) + " --out " + quoted(dir / "s/placed.json"), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  expectSameProject(dir / "s/placed.json", kGolden / "place_markers_sample.json");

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
