// The export commands end to end on the sample the binary writes: retarget to .anim/.json/Live Link CSV,
// export-rig, export-masks/import-masks and batch, with their exit codes, messages and files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <sys/wait.h>

#include "cli_run.h"
#include "temp_dir.h"
#include "write_leftovers.h"

namespace {

namespace fs = std::filesystem;
using test_support::readText;
using test_support::TempDir;

using test_support::CliRun;
using test_support::mocapblend;
using test_support::quoted;

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ','))
      fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

// The `anim <full> <leaf> <node> ...;` lines of a .anim file, as leaf names, in order, and the key count of each.
std::vector<std::pair<std::string, int>> animCurves(const fs::path& path) {
  std::vector<std::pair<std::string, int>> curves;
  std::ifstream in(path);
  std::string line;
  bool in_keys = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "anim") {
      std::string full, leaf;
      words >> full >> leaf;
      curves.emplace_back(leaf, 0);
    } else if (first == "keys") {
      in_keys = true;
    } else if (first == "}") {
      in_keys = false;
    } else if (in_keys && !first.empty()) {
      ++curves.back().second;
    }
  }
  return curves;
}

class CliExports : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const CliRun run = mocapblend("make-sample " + quoted(dir_->path() / "sample"), *dir_);
    ASSERT_EQ(run.code, 0) << run.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path sample() { return dir_->path() / "sample"; }
  static std::string project() { return quoted(sample() / "project.json"); }
  static TempDir* dir_;
  TempDir scratch_;
};
TempDir* CliExports::dir_ = nullptr;

TEST_F(CliExports, HelpForTheNewCommands) {
  for (const char* command : {"export-rig", "export-masks", "import-masks", "batch"}) {
    const CliRun run = mocapblend(std::string(command) + " --help", scratch_);
    EXPECT_EQ(run.code, 0) << command;
    EXPECT_NE(run.out.find(std::string("usage: mocapblend ") + command), std::string::npos) << command;
  }
  const CliRun run = mocapblend("retarget --help", scratch_);
  for (const char* text : {".anim", ".json", "--livelink", "--tolerance"})
    EXPECT_NE(run.out.find(text), std::string::npos) << text;
}

TEST_F(CliExports, AnimCurvesMatchTheExportedRigTargets) {
  const auto rig = scratch_ / "rig";
  CliRun run = mocapblend("export-rig " + project() + " --out " + quoted(rig), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote neutral.obj and"), std::string::npos) << run.out;
  std::set<std::string> targets;
  for (const auto& e : fs::directory_iterator(rig))
    if (e.path().filename() != "neutral.obj") targets.insert(e.path().stem().string());
  EXPECT_GT(targets.size(), 16u);

  const auto anim = scratch_ / "take.anim";
  run = mocapblend("retarget " + project() + " --out " + quoted(anim), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto curves = animCurves(anim);
  ASSERT_EQ(curves.size(), targets.size());
  for (const auto& [name, keys] : curves) {
    EXPECT_TRUE(targets.count(name)) << name << " has no OBJ target";
    EXPECT_EQ(keys, 600) << name; // one key per frame of the 10 s, 60 fps take
  }
  // jawOpen barely reaches the upper face (region influence 0.014 < 0.05): the first pair left_upper solves is smile
  EXPECT_EQ(curves.front().first, "smile_left_upper");
  EXPECT_FALSE(targets.count("jawOpen_left_upper"));
  const std::string text = readText(anim);
  EXPECT_EQ(text.rfind("animVersion 1.1;\n", 0), 0u);
  EXPECT_NE(text.find("timeUnit ntscf;"), std::string::npos);

  // with a tolerance: fewer keys, and the ratio on stdout
  run = mocapblend("retarget " + project() + " --tolerance 0.001 --out " + quoted(scratch_ / "reduced.anim"), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("key reduction: kept "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(" keys (ratio 0."), std::string::npos) << run.out;
  long reduced = 0;
  for (const auto& c : animCurves(scratch_ / "reduced.anim"))
    reduced += c.second;
  EXPECT_LT(reduced, 600L * static_cast<long>(curves.size()));
}

TEST_F(CliExports, JsonHoldsTheWeightsOfTheCsv) {
  const auto csv = scratch_ / "w.csv", json_path = scratch_ / "w.json";
  ASSERT_EQ(mocapblend("retarget " + project() + " --out " + quoted(csv), scratch_).code, 0);
  const CliRun run = mocapblend("retarget " + project() + " --out " + quoted(json_path), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  std::ifstream in(json_path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["format"], "mocapblend-weights");
  EXPECT_EQ(doc["mode"], "localized");
  EXPECT_EQ(doc["rate"], 60.0);
  EXPECT_EQ(doc["frame_count"], 600);
  EXPECT_EQ(doc["regions"].size(), 4u);
  EXPECT_EQ(doc["shapes"].size(), 16u);
  EXPECT_EQ(doc["project"], (sample() / "project.json").string());
  EXPECT_EQ(doc["unsolved_frames"].size(), doc["summary"]["unsolved_frames"].get<size_t>());
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 601u);
  ASSERT_EQ(doc["curves"].size(), rows[0].size() - 2);
  for (size_t c = 0; c < doc["curves"].size(); ++c) {
    const auto& curve = doc["curves"][c];
    EXPECT_EQ(rows[0][c + 2], curve["region"].get<std::string>() + "/" + curve["shape"].get<std::string>());
    for (size_t j = 0; j < 600; j += 37)
      EXPECT_EQ(curve["values"][j].get<double>(), std::stod(rows[j + 1][c + 2]));
  }
}

TEST_F(CliExports, LiveLinkCsvMixesTheRegionsOfEachSide) {
  const auto csv = scratch_ / "w.csv", ll = scratch_ / "ll.csv";
  ASSERT_EQ(mocapblend("retarget " + project() + " --out " + quoted(csv), scratch_).code, 0);
  const CliRun run = mocapblend("retarget " + project() + " --livelink --out " + quoted(ll), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  // the sample's names that ARKit does not use are named in one warning
  EXPECT_NE(run.err.find("mocapblend: warning: "), std::string::npos);
  EXPECT_NE(run.err.find("have no ARKit name and are not written: smile, upperLipRaise, pucker, lipsFunnel, "
                         "noseWrinkle, blink, browRaise, browFrown"),
            std::string::npos)
      << run.err;
  const auto weights = readCsv(csv), live = readCsv(ll);
  ASSERT_EQ(live.size(), 601u);
  ASSERT_EQ(live[0].size(), 63u);
  EXPECT_EQ(live[0][0], "Timecode");
  EXPECT_EQ(live[1][0], "00:00:00:00.000");
  EXPECT_EQ(live[61][0], "00:00:01:00.000");
  const auto col = [](const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  };
  // every Live Link value is a convex mix of that shape's weights in the regions of its side
  const struct {
    const char* column;
    const char* shape;
    std::vector<const char*> regions;
  } checks[] = {
      {"JawOpen", "jawOpen", {"left_upper", "right_upper", "left_lower", "right_lower"}},
      {"EyeSquintLeft", "eyeSquint", {"left_upper", "left_lower"}},
      {"EyeWideRight", "eyeWide", {"right_upper", "right_lower"}},
      {"MouthFrownLeft", "mouthFrown", {"left_upper", "left_lower"}},
  };
  for (const auto& check : checks) {
    const size_t c = col(live[0], check.column);
    for (size_t j = 1; j <= 600; ++j) {
      double lo = 1e9, hi = -1e9;
      for (const char* region : check.regions) {
        const double w = std::stod(weights[j][col(weights[0], std::string(region) + "/" + check.shape)]);
        lo = std::min(lo, w);
        hi = std::max(hi, w);
      }
      const double v = std::stod(live[j][c]);
      EXPECT_GE(v, lo - 1e-12) << check.column << " frame " << j - 1;
      EXPECT_LE(v, hi + 1e-12) << check.column << " frame " << j - 1;
    }
  }
  EXPECT_EQ(live[100][col(live[0], "EyeBlinkLeft")], "0"); // "blink" is not an ARKit name
}

TEST_F(CliExports, OptionsThatDoNotFitTheFormatAreErrors) {
  CliRun run = mocapblend("retarget " + project() + " --tolerance 0.01 --out " + quoted(scratch_ / "x.csv"), scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err,
            "mocapblend: error: " + (scratch_ / "x.csv").string() + ": --tolerance needs a .anim or .json output\n");
  run = mocapblend("retarget " + project() + " --livelink --out " + quoted(scratch_ / "x.anim"), scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("--livelink needs a .csv output"), std::string::npos);
  run = mocapblend("retarget " + project() + " --tolerance -1 --out " + quoted(scratch_ / "x.anim"), scratch_);
  EXPECT_EQ(run.err, "mocapblend: error: retarget: --tolerance must be >= 0\n");
  EXPECT_FALSE(fs::exists(scratch_ / "x.csv"));
  EXPECT_FALSE(fs::exists(scratch_ / "x.anim"));
}

TEST_F(CliExports, MaskSetsRoundTripBetweenProjects) {
  const auto set = scratch_ / "set";
  CliRun run = mocapblend("export-masks " + project() + " --out " + quoted(set), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote 4 masks"), std::string::npos) << run.out;
  for (const char* f : {"masks.json", "left_upper.png", "right_upper.png", "left_lower.png", "right_lower.png"})
    EXPECT_TRUE(fs::exists(set / f)) << f;

  // a second project, the sample again, gets the set; its retarget is then the first one's
  ASSERT_EQ(mocapblend("make-sample " + quoted(scratch_ / "other"), scratch_).code, 0);
  const std::string other = quoted(scratch_ / "other" / "project.json");
  run = mocapblend("import-masks " + other + " " + quoted(set), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("imported "), std::string::npos) << run.out;
  ASSERT_EQ(mocapblend("info " + other, scratch_).code, 0);
  ASSERT_EQ(mocapblend("retarget " + project() + " --out " + quoted(scratch_ / "a.csv"), scratch_).code, 0);
  ASSERT_EQ(mocapblend("retarget " + other + " --out " + quoted(scratch_ / "b.csv"), scratch_).code, 0);
  EXPECT_EQ(readText(scratch_ / "a.csv"), readText(scratch_ / "b.csv"));

  run = mocapblend("import-masks " + other + " " + quoted(scratch_ / "absent"), scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err.rfind("mocapblend: error: " + (scratch_ / "absent" / "masks.json").string() + ": no such file", 0),
            0u)
      << run.err;
  run = mocapblend("import-masks " + other, scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("expected PROJECT and DIR"), std::string::npos);
}

TEST_F(CliExports, BatchSolvesEveryTakeReportsABadOneAndMatchesRetarget) {
  const auto out = scratch_ / "batch";
  const auto bad = scratch_.write("bad.c3d", "this is not a C3D file");
  const std::string takes =
      quoted(sample() / "takes/performance.c3d") + " " + quoted(bad) + " " + quoted(sample() / "takes/performance.trc");
  CliRun run = mocapblend(
      "batch " + project() + " " + takes + " --out " + quoted(out) + " -j 2 --format csv,anim,json,livelink", scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("mocapblend: error: " + bad.string() + ": "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("(skipped)"), std::string::npos) << run.err;
  // the table: a header and one row per take, in the order given
  EXPECT_NE(run.out.find("take"), std::string::npos);
  const auto row = [&](const std::string& name) {
    const auto at = run.out.find("\n" + name + " ");
    EXPECT_NE(at, std::string::npos) << name << "\n" << run.out;
    return at == std::string::npos ? std::string() : run.out.substr(at + 1, run.out.find('\n', at + 1) - at - 1);
  };
  EXPECT_NE(row("performance.c3d").find("600"), std::string::npos);
  EXPECT_NE(row("performance.c3d").find(" ok: "), std::string::npos);
  EXPECT_NE(row("bad.c3d").find("FAILED"), std::string::npos);
  EXPECT_NE(run.out.find("2 of 3 takes written"), std::string::npos) << run.out;
  // performance.c3d and .trc share a stem
  for (const char* f : {"performance_c3d.csv", "performance_c3d.anim", "performance_c3d.json",
                        "performance_c3d.livelink.csv", "performance_trc.csv", "performance_trc.anim"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find("bad"), std::string::npos);

  // the same files as retarget writes
  ASSERT_EQ(mocapblend("retarget " + project() + " --take " + quoted(sample() / "takes/performance.c3d") + " --out " +
                           quoted(scratch_ / "one.csv"),
                       scratch_)
                .code,
            0);
  EXPECT_EQ(readText(out / "performance_c3d.csv"), readText(scratch_ / "one.csv"));
  ASSERT_EQ(mocapblend("retarget " + project() + " --take " + quoted(sample() / "takes/performance.c3d") + " --out " +
                           quoted(scratch_ / "one.anim"),
                       scratch_)
                .code,
            0);
  EXPECT_EQ(readText(out / "performance_c3d.anim"), readText(scratch_ / "one.anim"));

  // all good: exit 0; no TAKE means the project's takes
  run = mocapblend("batch " + project() + " --out " + quoted(scratch_ / "all") + " --format json --tolerance 0.001",
                   scratch_);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("2 of 2 takes written"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("key reduction: kept"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(scratch_ / "all" / "performance_trc.json"));

  run = mocapblend("batch " + project() + " --out " + quoted(out) + " --format csv,fbx", scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("--format: \"fbx\": unsupported output format \".fbx\""), std::string::npos) << run.err;
  for (const char* jobs : {"0", "1e10", "18446744073709551615", "2.5"}) { // 1e10 was cast to int (undefined)
    run = mocapblend("batch " + project() + " --out " + quoted(out) + " -j " + jobs, scratch_);
    EXPECT_EQ(run.err, "mocapblend: error: batch: -j expects a whole number from 1 to 1024\n") << jobs;
  }
}

} // namespace

namespace {

using test_support::writeLeftovers;

TEST_F(CliExports, BatchOutputsAreReplacedAllOrNothing) {
  const auto out = scratch_ / "batch";
  ASSERT_EQ(mocapblend("batch " + project() + " --out " + quoted(out) + " --format csv,json", scratch_).code, 0);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out))
    before[e.path().filename().string()] = readText(e.path());
  ASSERT_EQ(before.size(), 4u);
  // the second batch solves differently, and one of its outputs cannot be written (its name is a folder)
  fs::create_directory(out / "performance_trc.anim");
  const CliRun run =
      mocapblend("batch " + project() + " --out " + quoted(out) + " --format csv,json,anim --damping 0.3", scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("performance_trc.anim"), std::string::npos) << run.err;
  for (const auto& [name, bytes] : before)
    EXPECT_EQ(readText(out / name), bytes) << name << ": the old outputs stay whole";
  EXPECT_FALSE(fs::exists(out / "performance_c3d.anim"));
  EXPECT_TRUE(writeLeftovers(out).empty());
}

TEST_F(CliExports, FailedExportsLeaveNoEmptyFolder) {
  // a copy of the project where its masks and rig are not: export-masks and export-rig fail on the first file
  fs::copy_file(sample() / "project.json", scratch_ / "project.json");
  CliRun run = mocapblend(
      "export-masks " + quoted(scratch_ / "project.json") + " --out " + quoted(scratch_ / "new" / "masks"), scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_FALSE(fs::exists(scratch_ / "new")) << run.err;
  run = mocapblend("export-rig " + quoted(scratch_ / "project.json") + " --out " + quoted(scratch_ / "new" / "rig"),
                   scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_FALSE(fs::exists(scratch_ / "new")) << run.err;
  // make-sample where one of its files would be a folder: nothing of the sample is left
  fs::create_directories(scratch_ / "sample" / "masks" / "left_upper.png");
  run = mocapblend("make-sample " + quoted(scratch_ / "sample"), scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("left_upper.png"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(scratch_ / "sample" / "rig")) << run.err;
  EXPECT_FALSE(fs::exists(scratch_ / "sample" / "project.json"));
  EXPECT_TRUE(writeLeftovers(scratch_.path()).empty());
}

} // namespace
