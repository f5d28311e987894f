// Real captures, end to end: the AnimFace range-of-motion takes (41 markers, 60 Hz, no labelled poses, head not
// stabilized) retargeted onto the ICT-FaceKit rig, set up as a new user would: place-markers with the landmarks,
// suggest-basis --write over every take, retarget. Also the split-rig trap and basis diagnostics on the sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "animface_rig.h"
#include "cli_run.h"
#include "shared_data.h"
#include "temp_dir.h"

namespace {

using test_support::mocapblend;
using test_support::quoted;
using test_support::sharedData;
using test_support::TempDir;

// column name -> values, from a weights CSV
std::map<std::string, std::vector<double>> readWeights(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string field;
    for (size_t c = 0; std::getline(row, field, ','); ++c)
      columns[names.at(c)].push_back(std::stod(field));
  }
  return columns;
}

double peak(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}
double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v)
    sum += x;
  return sum / static_cast<double>(v.size());
}

TEST(CliRealCaptures, AnimFaceOnTheIctRigFromScratch) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(sharedData("animface-facial-mocap/trc/EyebrowsMoCap.trc"));
  MOCAPBLEND_REQUIRE_SHARED_DATA(sharedData("ict-facekit/generic_neutral_mesh.obj"));
  TempDir dir;
  const auto ict = sharedData("ict-facekit"), trc = sharedData("animface-facial-mocap/trc");
  const nlohmann::json project = {
      {"format", "mocapblend-project"},
      {"version", 1},
      {"rig", test_support::animFaceRig(ict)},
      {"markers", {{"face", test_support::animFaceFaceMarkers()}, {"head", test_support::animFaceHeadMarkers()}}},
      {"basis", {{"neutral", {{"take", (trc / "EyebrowsMoCap.trc").string()}, {"frame", 0}}}}},
      {"solver", {{"mode", "global"}}},
      {"takes", test_support::animFaceTakePaths(trc)}};
  const auto file = dir.write("project.json", project.dump(2));

  // a project without basis shapes loads and lists the missing poses
  auto run = mocapblend("info " + quoted(file), dir);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.out.find("rig shape \"jawOpen\" has no pose"), std::string::npos) << run.out;

  run = mocapblend("place-markers " + quoted(file) + " --landmarks " +
                       quoted(sharedData("animface-facial-mocap/ict-landmarks.json")),
                   dir);
  ASSERT_EQ(run.code, 0) << run.err;

  run = mocapblend("suggest-basis " + quoted(file) + " --take all --write --rest-from-rig", dir);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("rig to take: scale"), std::string::npos) << run.out;
  // jawOpen is found in the Jaw take, confidently, and the brows in the Eyebrows take
  const auto line = [&](const std::string& shape) {
    const auto at = run.out.find("\n" + shape + " ");
    return at == std::string::npos ? std::string() : run.out.substr(at + 1, run.out.find('\n', at + 1) - at - 1);
  };
  EXPECT_NE(line("jawOpen").find("JawMoCap.trc"), std::string::npos) << run.out;
  EXPECT_EQ(line("jawOpen").find("not confident"), std::string::npos) << run.out;
  for (const char* brow : {"browDown", "browOuterUp"}) {
    EXPECT_NE(line(brow).find("EyebrowsMoCap.trc"), std::string::npos) << run.out;
    EXPECT_EQ(line(brow).find("not confident"), std::string::npos) << run.out;
  }
  EXPECT_NE(run.out.find("and "), std::string::npos) << "some shapes come from the rig: " << run.out;

  // info now finds no problem and reports the head-marker fit per take
  run = mocapblend("info " + quoted(file), dir);
  EXPECT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("JawMoCap.trc: head-marker fit after alignment: median"), std::string::npos) << run.out;

  // the brow shapes lead the Eyebrows take, jawOpen the Jaw take
  for (const std::string take : {"EyebrowsMoCap", "JawMoCap"}) {
    const auto out = dir / (take + ".csv");
    run = mocapblend("retarget " + quoted(file) + " --take " + quoted(trc / (take + ".trc")) + " --out " + quoted(out),
                     dir);
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find(take + ".trc: head-marker fit after alignment: median"), std::string::npos) << run.out;
    auto weights = readWeights(out);
    weights.erase("frame");
    weights.erase("time");
    std::string top_mean, top_peak;
    for (const auto& [name, values] : weights) {
      if (top_mean.empty() || mean(values) > mean(weights[top_mean])) top_mean = name;
      if (top_peak.empty() || peak(values) > peak(weights[top_peak])) top_peak = name;
    }
    if (take == "EyebrowsMoCap") {
      EXPECT_EQ(top_mean.rfind("global/brow", 0), 0u) << top_mean;
      EXPECT_EQ(top_peak.rfind("global/brow", 0), 0u) << top_peak;
    } else {
      EXPECT_GE(peak(weights["global/jawOpen"]), 0.9);
      EXPECT_GE(peak(weights["global/jawOpen"]), peak(weights[top_peak]) - 0.01) << top_peak;
    }
  }
}

// The split-rig trap: eyeBlink-like halves of one symmetric shape given the same symmetric frame.
TEST(CliRealCaptures, TheSplitRigTrapIsReportedByInfoAndRetarget) {
  TempDir dir;
  ASSERT_EQ(mocapblend("make-sample " + quoted(dir / "sample"), dir).code, 0);
  const auto file = dir / "sample/project.json";
  nlohmann::json project = nlohmann::json::parse(test_support::readText(file));
  // "smile" is built from smile_L.obj + smile_R.obj: make the halves two shapes, both posed by the symmetric smile
  nlohmann::json& rig_shapes = project["rig"]["shapes"];
  for (size_t i = 0; i < rig_shapes.size(); ++i)
    if (rig_shapes[i]["name"] == "smile") {
      const nlohmann::json meshes = rig_shapes[i]["mesh"];
      nlohmann::json left = nlohmann::json::object(), right = nlohmann::json::object();
      left["name"] = "smile_L", left["mesh"] = meshes[0];
      right["name"] = "smile_R", right["mesh"] = meshes[1];
      rig_shapes[i] = left;
      rig_shapes.insert(rig_shapes.begin() + static_cast<long>(i) + 1, right);
      break;
    }
  nlohmann::json& poses = project["basis"]["shapes"];
  poses["smile_L"] = poses["smile"];
  poses["smile_R"] = poses["smile"];
  poses.erase("smile");
  std::ofstream(file) << project.dump(2);

  auto run = mocapblend("info " + quoted(file), dir);
  EXPECT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("shapes \"smile_L\" and \"smile_R\" use the same frames"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("the poses of \"smile_L\" and \"smile_R\" are near-duplicates"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("no problems found\n"), std::string::npos) << "the warnings are said: " << run.out;
  EXPECT_NE(run.out.find("marker layout:"), std::string::npos) << run.out;

  run = mocapblend("retarget " + quoted(file) + " --out " + quoted(dir / "w.csv"), dir);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("warning: " + file.string() + ": basis: shapes \"smile_L\" and \"smile_R\" use the same"),
            std::string::npos)
      << run.err;
  // the weights file says how rigid the head markers were
  run = mocapblend("retarget " + quoted(file) + " --out " + quoted(dir / "w.json"), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json weights = nlohmann::json::parse(test_support::readText(dir / "w.json"));
  ASSERT_TRUE(weights["head_fit"].is_object()) << weights["head_fit"];
  EXPECT_GT(weights["head_fit"]["median_mm"].get<double>(), 0.0); // the sample's noise
  EXPECT_LT(weights["head_fit"]["max_mm"].get<double>(), 2.0);    // its head markers are rigid
  EXPECT_EQ(weights["head_fit"]["frames_over"], 0);
  run = mocapblend("batch " + quoted(file) + " --out " + quoted(dir / "out"), dir);
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("near-duplicates"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("head fit (mm)"), std::string::npos) << run.out;
}

TEST(CliRealCaptures, SuggestBasisHelpAndErrors) {
  TempDir dir;
  auto run = mocapblend("suggest-basis --help", dir);
  EXPECT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("--rest-from-rig"), std::string::npos);
  ASSERT_EQ(mocapblend("make-sample " + quoted(dir / "sample"), dir).code, 0);
  const auto file = dir / "sample/project.json";
  run = mocapblend("suggest-basis " + quoted(file), dir);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err,
            "mocapblend: error: suggest-basis: --take TAKE is required (the range-of-motion take to search)\n");
  run = mocapblend("suggest-basis " + quoted(file) + " --take training.c3d --shapes wink", dir);
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err, "mocapblend: error: " + file.string() + ": \"wink\" is not a rig shape\n");
  // the sample's training take holds shape i at frame i + 1 (one frame each, the head moving between poses)
  run = mocapblend("suggest-basis " + quoted(file) + " --take training.c3d", dir);
  EXPECT_EQ(run.code, 0) << run.err;
  for (const char* row :
       {"\nsmile                  2 ", "\nblink                  10 ", "\nbrowFrown              14 "})
    EXPECT_NE(run.out.find(row), std::string::npos) << row << " in\n" << run.out;
}

} // namespace
