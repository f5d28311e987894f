// The command-line contract, end to end: the real binary, real files, exit codes and the one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "shared_data.h"
#include "cli_run.h"
#include "temp_dir.h"

namespace {

using test_support::readText;
using test_support::TempDir;

using test_support::CliRun;
using test_support::mocapblend;

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;  // comment lines (the take CSV's "# rate=")
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

// One sample per test binary run: make-sample is itself under test, and the rest use its output.
class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const CliRun run = mocapblend("make-sample '" + (dir_->path() / "sample").string() + "'", *dir_);
    ASSERT_EQ(run.code, 0) << run.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string project() { return "'" + (dir_->path() / "sample/project.json").string() + "'"; }
  static TempDir* dir_;
  TempDir scratch_;
};
TempDir* Cli::dir_ = nullptr;

TEST_F(Cli, VersionAndHelpForEveryCommand) {
  CliRun run = mocapblend("--version", scratch_);
  EXPECT_EQ(run.code, 0);
  EXPECT_EQ(run.out.rfind("mocapblend ", 0), 0u);
  for (const char* command : {"retarget", "marker-weights", "convert", "place-markers", "info", "make-sample"}) {
    run = mocapblend(std::string(command) + " --help", scratch_);
    EXPECT_EQ(run.code, 0) << command;
    EXPECT_NE(run.out.find(std::string("usage: mocapblend ") + command), std::string::npos) << command;
  }
  run = mocapblend("frobnicate", scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err, "mocapblend: error: unknown command \"frobnicate\" (see mocapblend --help)\n");
}

TEST_F(Cli, MakeSampleWritesTheDocumentedSample) {
  const auto sample = dir_->path() / "sample";
  for (const char* file : {"project.json", "rig/neutral.obj", "rig/smile_L.obj", "rig/smile_R.obj",
                           "takes/training.c3d", "takes/training.trc", "takes/performance.c3d",
                           "takes/performance.trc", "masks/left_upper.png", "masks/right_lower.png"})
    EXPECT_TRUE(std::filesystem::exists(sample / file)) << file;
  const CliRun run = mocapblend("info " + project(), scratch_);
  EXPECT_EQ(run.code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("no problems found"), std::string::npos);
  EXPECT_NE(run.out.find("face markers: 43, head markers: 4"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("frames:  600 at 60 fps"), std::string::npos) << run.out;
}

TEST_F(Cli, RetargetWritesOneRowPerFrameWithRegionShapeColumns) {
  const auto out = scratch_ / "weights.csv";
  const CliRun run = mocapblend("retarget " + project() + " --out '" + out.string() + "'", scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  const auto rows = readCsv(out);
  ASSERT_EQ(rows.size(), 601u);
  const auto& header = rows[0];
  EXPECT_EQ(header[0], "frame");
  EXPECT_EQ(header[1], "time");
  EXPECT_EQ(header[2], "left_upper/jawOpen");
  EXPECT_EQ(header.size(), 2u + 4u * 16u);
  EXPECT_EQ(header.back(), "right_lower/jawRight");
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[31][0], "30");
  EXPECT_DOUBLE_EQ(std::stod(rows[31][1]), 0.5);
  // the sample's left eye blinks alone at 0.8 s: the left upper region sees it, the right does not
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  EXPECT_GT(std::stod(rows[49][column("left_upper/blink")]), 0.8);
  EXPECT_LT(std::stod(rows[49][column("right_upper/blink")]), 0.1);
  EXPECT_GT(std::stod(rows[97][column("right_upper/blink")]), 0.8);
  EXPECT_LT(std::stod(rows[97][column("left_upper/blink")]), 0.1);
  // global mode: one region
  const auto global = scratch_ / "global.csv";
  ASSERT_EQ(mocapblend("retarget " + project() + " --mode global --constraint box --out '" + global.string() + "'",
                       scratch_).code,
            0);
  const auto grows = readCsv(global);
  EXPECT_EQ(grows[0][2], "global/jawOpen");
  EXPECT_EQ(grows[0].size(), 2u + 16u);
}

TEST_F(Cli, ValuesHaveFullPrecision) {
  const auto out = scratch_ / "weights.csv";
  ASSERT_EQ(mocapblend("retarget " + project() + " --out '" + out.string() + "'", scratch_).code, 0);
  const auto rows = readCsv(out);
  // a non-trivial weight prints with at least 9 significant digits
  int checked = 0;
  for (size_t c = 2; c < rows[49].size(); ++c) {
    const std::string& v = rows[49][c];
    if (v == "0" || v == "1") continue;
    std::string digits;
    for (char ch : v.substr(0, v.find_first_of("eE")))
      if (std::isdigit(static_cast<unsigned char>(ch))) digits += ch;
    digits.erase(0, digits.find_first_not_of('0'));
    EXPECT_GE(digits.size(), 9u) << v;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_F(Cli, MarkerWeightsHasOneRowPerFaceMarker) {
  const auto out = scratch_ / "mw.csv";
  ASSERT_EQ(mocapblend("marker-weights " + project() + " --out '" + out.string() + "'", scratch_).code, 0);
  const auto rows = readCsv(out);
  ASSERT_EQ(rows.size(), 44u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"marker", "u", "v", "left_upper", "right_upper", "left_lower",
                                               "right_lower"}));
  for (size_t r = 1; r < rows.size(); ++r) {
    double sum = 0;
    for (size_t k = 3; k < 7; ++k) sum += std::stod(rows[r][k]);
    EXPECT_NEAR(sum, 1.0, 1e-5) << rows[r][0];
  }
}

TEST_F(Cli, ConvertWritesCsvAndTrcThatReadBack) {
  const auto take = "'" + (dir_->path() / "sample/takes/performance.c3d").string() + "'";
  const auto csv = scratch_ / "p.csv", trc = scratch_ / "p.trc";
  ASSERT_EQ(mocapblend("convert " + take + " --out '" + csv.string() + "'", scratch_).code, 0);
  ASSERT_EQ(mocapblend("convert " + take + " --out '" + trc.string() + "'", scratch_).code, 0);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 601u);
  EXPECT_EQ(rows[0][0], "frame");
  EXPECT_EQ(rows[0].size(), 2u + 3u * 47u);
  // BrowOuter_R is occluded over frames 100-130: empty fields there
  const size_t column = static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), "BrowOuter_R.x") - rows[0].begin());
  ASSERT_LT(column, rows[0].size());
  EXPECT_EQ(rows[111][column], "");
  EXPECT_NE(rows[1][column], "");
  // the TRC round-trips through info
  const CliRun info = mocapblend("info '" + trc.string() + "'", scratch_);
  EXPECT_EQ(info.code, 0) << info.err;
  EXPECT_NE(info.out.find("BrowOuter_R"), std::string::npos);
}

TEST_F(Cli, PlaceMarkersRecoversTheSampleUvs) {
  // wipe the UVs, place them again, compare with the sample's own
  const auto copy = dir_->path() / "sample/placed.json";
  const CliRun run = mocapblend("place-markers " + project() + " --out '" + copy.string() + "'", scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("placed 43 markers"), std::string::npos) << run.out;
  const auto a = scratch_ / "a.csv", b = scratch_ / "b.csv";
  ASSERT_EQ(mocapblend("marker-weights " + project() + " --out '" + a.string() + "'", scratch_).code, 0);
  ASSERT_EQ(mocapblend("marker-weights '" + copy.string() + "' --out '" + b.string() + "'", scratch_).code, 0);
  const auto ra = readCsv(a), rb = readCsv(b);
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t r = 1; r < ra.size(); ++r) {
    EXPECT_NEAR(std::stod(ra[r][1]), std::stod(rb[r][1]), 2e-3) << ra[r][0];
    EXPECT_NEAR(std::stod(ra[r][2]), std::stod(rb[r][2]), 2e-3) << ra[r][0];
  }
}

TEST_F(Cli, BadInputExitsOneWithOneErrorLineAndNoOutputFile) {
  const auto out = scratch_ / "never.csv";
  struct Case {
    std::string args, expected_start;
  };
  const std::string missing = (scratch_ / "missing.json").string();
  const auto garbled = scratch_.write("garbled.json", "{\"format\": ");
  const auto bad_take = scratch_.write("bad.c3d", "this is not a c3d file at all, but it is long enough to have a header");
  const Case cases[] = {
      {"retarget '" + missing + "' --out '" + out.string() + "'", "mocapblend: error: " + missing + ": no such file"},
      {"retarget '" + garbled.string() + "' --out '" + out.string() + "'",
       "mocapblend: error: " + garbled.string() + ": not valid JSON"},
      {"retarget " + project() + " --take '" + bad_take.string() + "' --out '" + out.string() + "'",
       "mocapblend: error: " + bad_take.string() + ": "},
      {"retarget " + project() + " --damping -2 --out '" + out.string() + "'", "mocapblend: error: "},
      {"retarget " + project() + " --mode sideways --out '" + out.string() + "'",
       "mocapblend: error: retarget: --mode expects localized or global"},
      {"retarget " + project(), "mocapblend: error: retarget: --out FILE is required"},
      {"retarget " + project() + " --bogus 1 --out '" + out.string() + "'",
       "mocapblend: error: retarget: unknown option --bogus"},
      {"convert '" + bad_take.string() + "' --out '" + out.string() + "'", "mocapblend: error: " + bad_take.string()},
      {"info '" + missing + "'", "mocapblend: error: "},
  };
  for (const Case& c : cases) {
    const CliRun run = mocapblend(c.args, scratch_);
    EXPECT_EQ(run.code, 1) << c.args;
    EXPECT_EQ(run.err.rfind(c.expected_start, 0), 0u) << c.args << "\n" << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
  // no temporary files left behind either
  for (const auto& entry : std::filesystem::directory_iterator(scratch_.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST_F(Cli, UnsolvedFramesAreCountedInAWarning) {
  // a copy of the performance take with two head markers gone for 10 frames, as CSV
  const auto csv = scratch_ / "p.csv";
  ASSERT_EQ(mocapblend("convert '" + (dir_->path() / "sample/takes/performance.c3d").string() + "' --out '" +
                           csv.string() + "'",
                       scratch_).code,
            0);
  auto rows = readCsv(csv);
  const auto blank = [&](const std::string& marker, size_t first, size_t last) {
    const size_t c = static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), marker + ".x") - rows[0].begin());
    for (size_t r = first + 1; r <= last + 1; ++r) rows[r][c] = rows[r][c + 1] = rows[r][c + 2] = "";
  };
  blank("HeadTemple_L", 300, 309);
  blank("HeadTemple_R", 300, 309);
  std::ofstream edited(scratch_ / "edited.csv");
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) edited << (i ? "," : "") << row[i];
    edited << "\n";
  }
  edited.close();
  const auto out = scratch_ / "w.csv";
  const CliRun run = mocapblend("retarget " + project() + " --take '" + (scratch_ / "edited.csv").string() + "' --out '" +
                                 out.string() + "'",
                             scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("mocapblend: warning: "), std::string::npos);
  EXPECT_NE(run.err.find("10 of 600 frames have fewer than 3 visible head markers"), std::string::npos) << run.err;
  const auto weights = readCsv(out);
  EXPECT_EQ(weights[305].size(), weights[300].size());
  for (size_t c = 2; c < weights[300].size(); ++c) EXPECT_EQ(weights[305][c], weights[300][c]);  // repeats frame 299
}

}  // namespace
