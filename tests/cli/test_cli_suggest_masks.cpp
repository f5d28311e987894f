// `mocapblend suggest-masks` end to end on the sample the binary writes: the report, --out as a mask set,
// --preview, --write (the previous masks kept as a set that import-masks restores), and its errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::CliRun;
using test_support::mocapblend;
using test_support::quoted;
using test_support::readText;
using test_support::TempDir;

class CliSuggestMasks : public ::testing::Test {
protected:
  void SetUp() override { ASSERT_EQ(mocapblend("make-sample " + quoted(dir_ / "sample"), dir_).code, 0); }
  std::string project() const { return quoted(dir_ / "sample" / "project.json"); }
  nlohmann::json projectJson() const { return nlohmann::json::parse(readText(dir_ / "sample" / "project.json")); }
  TempDir dir_;
};

TEST_F(CliSuggestMasks, ReportsThePlaneTheRegionsAndWhatEachSolvesWithoutWriting) {
  const std::string before = readText(dir_ / "sample" / "project.json");
  const CliRun run = mocapblend("suggest-masks " + project() + " --regions 4", dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  for (const char* text : {"mirror plane: normal (1.0000, 0.0000, 0.0000)", "4 regions (left/right pairs)", "eye_left",
                           "eye_right", "jaw_left", "jaw_right", "eye_left: solves ", "  weights ", "BrowInner_L"})
    EXPECT_NE(run.out.find(text), std::string::npos) << text << "\n" << run.out;
  EXPECT_EQ(readText(dir_ / "sample" / "project.json"), before);
  EXPECT_FALSE(fs::exists(dir_ / "sample" / "masks" / "suggested-4"));
}

TEST_F(CliSuggestMasks, OutWritesAMaskSetAndPreviewAPicture) {
  const CliRun run = mocapblend("suggest-masks " + project() + " --regions 6 --size 256 --out " + quoted(dir_ / "set") +
                                    " --preview " + quoted(dir_ / "regions.png"),
                                dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto manifest = nlohmann::json::parse(readText(dir_ / "set" / "masks.json"));
  EXPECT_EQ(manifest["width"], 256);
  ASSERT_EQ(manifest["regions"].size(), 6u);
  for (const auto& region : manifest["regions"])
    EXPECT_TRUE(fs::exists(dir_ / "set" / region["image"].get<std::string>()));
  EXPECT_EQ(readText(dir_ / "regions.png").substr(1, 3), "PNG");
  // the set imports into the project like any exported set
  const CliRun import = mocapblend("import-masks " + project() + " " + quoted(dir_ / "set"), dir_);
  EXPECT_EQ(import.code, 0) << import.err;
  EXPECT_EQ(projectJson()["masks"].size(), 6u);
}

TEST_F(CliSuggestMasks, WriteReplacesTheMasksAndKeepsThePreviousSetToRestore) {
  const nlohmann::json before = projectJson()["masks"];
  ASSERT_EQ(mocapblend("retarget " + project() + " --out " + quoted(dir_ / "before.csv"), dir_).code, 0);
  CliRun run = mocapblend("suggest-masks " + project() + " --regions 2", dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  run = mocapblend("suggest-masks " + project() + " --regions 2 --write", dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json after = projectJson()["masks"];
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0]["name"], "face_left");
  EXPECT_EQ(after[1]["name"], "face_right");
  const fs::path backup = dir_ / "sample" / "masks" / "before-suggest";
  EXPECT_NE(run.out.find("kept the previous masks as the mask set " + backup.string()), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(dir_ / "sample" / "masks" / "suggested-2" / "masks.json"));
  // the old files stay in place, never overwritten
  for (const auto& m : before)
    EXPECT_TRUE(fs::exists(dir_ / "sample" / m["image"].get<std::string>())) << m["image"];
  ASSERT_EQ(mocapblend("info " + project(), dir_).code, 0);
  // a second --write keeps both earlier sets apart
  run = mocapblend("suggest-masks " + project() + " --regions 2 --write", dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(fs::exists(dir_ / "sample" / "masks" / "before-suggest-2" / "masks.json"));
  EXPECT_TRUE(fs::exists(dir_ / "sample" / "masks" / "suggested-2-2" / "masks.json"));
  // import-masks restores the original four regions, and the solve is the original one
  run = mocapblend("import-masks " + project() + " " + quoted(backup), dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json restored = projectJson()["masks"];
  ASSERT_EQ(restored.size(), before.size());
  for (size_t k = 0; k < before.size(); ++k)
    EXPECT_EQ(restored[k]["name"], before[k]["name"]);
  ASSERT_EQ(mocapblend("retarget " + project() + " --out " + quoted(dir_ / "after.csv"), dir_).code, 0);
  EXPECT_EQ(readText(dir_ / "after.csv"), readText(dir_ / "before.csv"));
}

TEST_F(CliSuggestMasks, BadOptionsAreErrorsNamingTheOption) {
  const struct {
    std::string args, message;
  } cases[] = {
      {"", "--regions K is required"},
      {"--regions 0", "--regions must be a whole number from 1 to 32"},
      {"--regions 2.5", "--regions must be a whole number from 1 to 32"},
      {"--regions 4 --sides both", "--sides must be auto, split or none, not \"both\""},
      {"--regions 4 --feather 2", "--feather must be in [0, 1]"},
      {"--regions 4 --size 0", "--size must be N or WxH"},
      {"--regions 4 --size 64x", "--size must be N or WxH"},
  };
  for (const auto& c : cases) {
    const CliRun run = mocapblend("suggest-masks " + project() + " " + c.args, dir_);
    EXPECT_EQ(run.code, 1) << c.args;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << ": " << run.err;
  }
  const CliRun missing = mocapblend("suggest-masks " + quoted(dir_ / "absent.json") + " --regions 4", dir_);
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find((dir_ / "absent.json").string()), std::string::npos) << missing.err;
  const CliRun help = mocapblend("suggest-masks --help", dir_);
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("usage: mocapblend suggest-masks"), std::string::npos);
}

} // namespace
