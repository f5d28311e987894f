// The command-line contract, end to end: the real binary, real files, exit codes and the one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

#include "cli_run.h"
#include "shared_data.h"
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
    if (!line.empty() && line[0] == '#') continue; // comment lines
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ','))
      fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2) << "\n";
}

// How often `part` occurs in `text`.
int countOf(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size()))
    ++n;
  return n;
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
                           "takes/training.c3d", "takes/training.trc", "takes/performance.c3d", "takes/performance.trc",
                           "masks/left_upper.png", "masks/right_lower.png"})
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
  ASSERT_EQ(
      mocapblend("retarget " + project() + " --mode global --constraint box --out '" + global.string() + "'", scratch_)
          .code,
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
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"marker", "u", "v", "left_upper", "right_upper", "left_lower", "right_lower"}));
  for (size_t r = 1; r < rows.size(); ++r) {
    double sum = 0;
    for (size_t k = 3; k < 7; ++k)
      sum += std::stod(rows[r][k]);
    EXPECT_NEAR(sum, 1.0, 1e-5) << rows[r][0];
  }
}

TEST_F(Cli, ConvertWritesCsvAndTrcThatReadBack) {
  const auto take = "'" + (dir_->path() / "sample/takes/performance.c3d").string() + "'";
  const auto csv = scratch_ / "p.csv", trc = scratch_ / "p.trc";
  ASSERT_EQ(mocapblend("convert " + take + " --out '" + csv.string() + "'", scratch_).code, 0);
  ASSERT_EQ(mocapblend("convert " + take + " --out '" + trc.string() + "'", scratch_).code, 0);
  // the header is the first line (no rate line), and frames count from 0 like retarget's and the basis's
  const std::string text = test_support::readText(csv);
  EXPECT_EQ(text.rfind("frame,time,", 0), 0u) << text.substr(0, 200);
  EXPECT_EQ(text.find('#'), std::string::npos);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 601u);
  EXPECT_EQ(rows[0][0], "frame");
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[1][1], "0");
  EXPECT_EQ(rows[600][0], "599");
  // and it reads back at the take's rate (from the time column)
  const CliRun csv_info = mocapblend("info '" + csv.string() + "'", scratch_);
  EXPECT_EQ(csv_info.code, 0) << csv_info.err;
  EXPECT_NE(csv_info.out.find("frames:  600 at 60 fps"), std::string::npos) << csv_info.out;
  EXPECT_EQ(rows[0].size(), 2u + 3u * 47u);
  // BrowOuter_R is occluded over frames 100-130: empty fields there
  const size_t column =
      static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), "BrowOuter_R.x") - rows[0].begin());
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

TEST_F(Cli, PlaceMarkersLandmarksMayNameHeadMarkers) {
  // landmarks for 4 face and 2 head markers: the neutral mesh vertex nearest to each marker in the training take's
  // frame 0 (the basis neutral: millimetres of the centimetre mesh, the head a little off its rest pose)
  const auto sample = dir_->path() / "sample";
  using Point = std::array<double, 3>;
  std::vector<Point> vertices;
  {
    std::ifstream obj(sample / "rig/neutral.obj");
    std::string line;
    while (std::getline(obj, line))
      if (line.rfind("v ", 0) == 0) {
        std::istringstream in(line.substr(2));
        Point v;
        in >> v[0] >> v[1] >> v[2];
        vertices.push_back(v);
      }
  }
  const auto distance2 = [](const Point& a, const Point& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  };
  ASSERT_GT(vertices.size(), 100u);
  const auto csv = scratch_ / "training.csv";
  ASSERT_EQ(
      mocapblend("convert '" + (sample / "takes/training.c3d").string() + "' --out '" + csv.string() + "'", scratch_)
          .code,
      0);
  const auto rows = readCsv(csv);
  nlohmann::json landmarks = nlohmann::json::object();
  for (const std::string name : {"NoseTip_M", "Chin_M", "MouthCorner_L", "CheekOuter_R", "HeadFront_M", "HeadTop_M"}) {
    const size_t c = static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), name + ".x") - rows[0].begin());
    ASSERT_LT(c, rows[0].size()) << name;
    const Point p{std::stod(rows[1][c]) / 10, std::stod(rows[1][c + 1]) / 10, std::stod(rows[1][c + 2]) / 10};
    size_t best = 0;
    for (size_t v = 1; v < vertices.size(); ++v)
      if (distance2(vertices[v], p) < distance2(vertices[best], p)) best = v;
    landmarks[name] = best;
  }
  const auto file = scratch_ / "landmarks.json";
  writeJson(file, landmarks);
  const auto copy = sample / "landmarked.json";
  const CliRun run = mocapblend(
      "place-markers " + project() + " --landmarks '" + file.string() + "' --out '" + copy.string() + "'", scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("placed 43 markers (landmark start"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("note: head markers among the landmarks (HeadFront_M, HeadTop_M) help the start only"),
            std::string::npos)
      << run.out;
  // the UVs come back as the sample has them
  const auto uv = readJson(copy)["markers"]["uv"], truth = readJson(sample / "project.json")["markers"]["uv"];
  ASSERT_EQ(uv.size(), truth.size());
  for (auto it = truth.begin(); it != truth.end(); ++it) {
    EXPECT_NEAR(uv[it.key()][0].get<double>(), it.value()[0].get<double>(), 2e-3) << it.key();
    EXPECT_NEAR(uv[it.key()][1].get<double>(), it.value()[1].get<double>(), 2e-3) << it.key();
  }
  // a name that is no marker of the project is still an error
  landmarks["Nowhere"] = 1;
  writeJson(file, landmarks);
  const CliRun bad = mocapblend(
      "place-markers " + project() + " --landmarks '" + file.string() + "' --out '" + copy.string() + "'", scratch_);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("\"Nowhere\" is not a face or head marker of the project"), std::string::npos) << bad.err;
}

TEST_F(Cli, PlaceMarkersKeepsAbsolutePathsAbsolute) {
  // a copy of the sample project beside it, with the neutral mesh and the first take given as absolute paths
  const auto sample = dir_->path() / "sample";
  nlohmann::json doc = readJson(sample / "project.json");
  const std::string neutral = (sample / "rig/neutral.obj").generic_string();
  const std::string take = (sample / "takes/performance.c3d").generic_string();
  doc["rig"]["neutral"] = neutral;
  doc["takes"][0] = take;
  const std::string relative_take = doc["takes"][1].get<std::string>();
  const std::string relative_mask = doc["masks"][0]["image"].get<std::string>();
  ASSERT_FALSE(std::filesystem::path(relative_take).is_absolute());
  const auto copy = sample / "absolute.json";
  writeJson(copy, doc);
  const CliRun run = mocapblend("place-markers '" + copy.string() + "'", scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json saved = readJson(copy);
  EXPECT_EQ(saved["rig"]["neutral"], neutral);
  EXPECT_EQ(saved["takes"][0], take);
  EXPECT_EQ(saved["takes"][1], relative_take);
  EXPECT_EQ(saved["masks"][0]["image"], relative_mask);
  EXPECT_EQ(saved["rig"]["shapes"][0]["mesh"], doc["rig"]["shapes"][0]["mesh"]);
}

TEST_F(Cli, InfoReportsEachMissingUvOnce) {
  const auto sample = dir_->path() / "sample";
  nlohmann::json doc = readJson(sample / "project.json");
  const std::string first = doc["markers"]["face"][0], second = doc["markers"]["face"][5];
  doc["markers"]["uv"].erase(first);
  doc["markers"]["uv"].erase(second);
  const auto copy = sample / "missing_uv.json";
  writeJson(copy, doc);
  const CliRun run = mocapblend("info '" + copy.string() + "'", scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(countOf(run.out, "\"" + first + "\" has no UV"), 1) << run.out;
  EXPECT_EQ(countOf(run.out, "\"" + second + "\" has no UV"), 1) << run.out;
  EXPECT_NE(run.out.find("problems (2):"), std::string::npos) << run.out;
}

TEST_F(Cli, FrameRangeErrorNamesTheWholeRange) {
  const auto sample = dir_->path() / "sample";
  nlohmann::json doc = readJson(sample / "project.json");
  const std::string shape = doc["rig"]["shapes"][1]["name"];
  nlohmann::json& pose = doc["basis"]["shapes"][shape];
  pose.erase("frame");
  pose["frames"] = {3, 5000};
  const auto copy = sample / "range.json";
  writeJson(copy, doc);
  const auto out = scratch_ / "w.csv";
  const CliRun run = mocapblend("retarget '" + copy.string() + "' --out '" + out.string() + "'", scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("basis pose \"" + shape +
                         "\" (training.c3d frames 3-5000): frames 3-5000 are out of range, "
                         "the take has "),
            std::string::npos)
      << run.err;
}

TEST_F(Cli, RetargetHelpAndUsageListEveryOutputFormat) {
  const CliRun help = mocapblend("retarget --help", scratch_), usage = mocapblend("--help", scratch_);
  ASSERT_EQ(help.code, 0);
  ASSERT_EQ(usage.code, 0);
  for (const char* ext : {".csv", ".anim", ".json", ".glb", ".gltf"}) {
    EXPECT_NE(help.out.find(ext), std::string::npos) << ext << "\n" << help.out;
    EXPECT_NE(usage.out.find(ext), std::string::npos) << ext << "\n" << usage.out;
  }
}

TEST_F(Cli, BadInputExitsOneWithOneErrorLineAndNoOutputFile) {
  const auto out = scratch_ / "never.csv";
  struct Case {
    std::string args, expected_start;
  };
  const std::string missing = (scratch_ / "missing.json").string();
  const auto garbled = scratch_.write("garbled.json", "{\"format\": ");
  const auto bad_take =
      scratch_.write("bad.c3d", "this is not a c3d file at all, but it is long enough to have a header");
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
                       scratch_)
                .code,
            0);
  auto rows = readCsv(csv);
  const auto blank = [&](const std::string& marker, size_t first, size_t last) {
    const size_t c = static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), marker + ".x") - rows[0].begin());
    for (size_t r = first + 1; r <= last + 1; ++r)
      rows[r][c] = rows[r][c + 1] = rows[r][c + 2] = "";
  };
  blank("HeadTemple_L", 300, 309);
  blank("HeadTemple_R", 300, 309);
  std::ofstream edited(scratch_ / "edited.csv");
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i)
      edited << (i ? "," : "") << row[i];
    edited << "\n";
  }
  edited.close();
  const auto out = scratch_ / "w.csv";
  const CliRun run = mocapblend("retarget " + project() + " --take '" + (scratch_ / "edited.csv").string() +
                                    "' --out '" + out.string() + "'",
                                scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("mocapblend: warning: "), std::string::npos);
  EXPECT_NE(run.err.find("10 of 600 frames have fewer than 3 visible head markers"), std::string::npos) << run.err;
  const auto weights = readCsv(out);
  EXPECT_EQ(weights[305].size(), weights[300].size());
  for (size_t c = 2; c < weights[300].size(); ++c)
    EXPECT_EQ(weights[305][c], weights[300][c]); // repeats frame 299
}

// `--take` and batch's TAKEs name a take by path or by the file name or stem of one of the project's takes, as the
// studio's --take does: the same take gives the same bytes, and a name that fits nothing lists the takes.
TEST_F(Cli, TakesAreNamedByPathOrByTheirFileName) {
  const auto by_path = scratch_ / "by_path.csv", by_name = scratch_ / "by_name.csv";
  const std::string take = (dir_->path() / "sample/takes/performance.c3d").string();
  CliRun run =
      mocapblend("retarget " + project() + " --take '" + take + "' --out '" + by_path.string() + "'", scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  run = mocapblend("retarget " + project() + " --take performance.c3d --out '" + by_name.string() + "'", scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(readText(by_name), readText(by_path));
  // the sample has performance.c3d and performance.trc: the stem alone is ambiguous
  run = mocapblend("retarget " + project() + " --take performance --out '" + by_name.string() + "'", scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find(": --take \"performance\": several takes have that name, give its path\n"), std::string::npos)
      << run.err;
  run = mocapblend("retarget " + project() + " --take cheeks.trc --out '" + by_name.string() + "'", scratch_);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find(": --take \"cheeks.trc\": no such file, and not one of the project's takes (performance.c3d"),
            std::string::npos)
      << run.err;
  // batch: by name, and a TAKE that names nothing fails alone in the table
  const auto out = scratch_ / "batch";
  run = mocapblend("batch " + project() + " performance.c3d cheeks.trc --out '" + out.string() + "'", scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_EQ(readText(out / "performance.csv"), readText(by_path));
  EXPECT_NE(run.err.find("cheeks.trc: cannot read: no such file"), std::string::npos) << run.err;
}

} // namespace
