// Live Link Face CSV: the timecode, ARKit name matching (case, _L/_R, sides from region names), the least-squares
// region shares, and the written file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/export/arkit_shapes.h"
#include "engine/export/livelink_csv_writer.h"
#include "engine/export/livelink_mapping.h"
#include "engine/mask/region_side.h"
#include "export_fixtures.h"
#include "shared_data.h"
#include "temp_dir.h"

namespace {

int column(const std::string& name) {
  const auto& shapes = engine::arkitShapes();
  for (size_t c = 0; c < shapes.size(); ++c)
    if (shapes[c].name == name) return static_cast<int>(c);
  ADD_FAILURE() << "no ARKit column " << name;
  return -1;
}

TEST(LiveLink, TimecodeCountsSixtyFramesPerSecondWithSubFrames) {
  EXPECT_EQ(engine::liveLinkTimecode(0.0), "00:00:00:00.000");
  EXPECT_EQ(engine::liveLinkTimecode(1.5), "00:00:01:30.000");
  EXPECT_EQ(engine::liveLinkTimecode(1.0 / 120.0), "00:00:00:00.500");
  EXPECT_EQ(engine::liveLinkTimecode(1.0 / 30.0), "00:00:00:02.000");
  EXPECT_EQ(engine::liveLinkTimecode(1.0 / 100.0), "00:00:00:00.600");
  EXPECT_EQ(engine::liveLinkTimecode(59.0 / 60.0 + 0.9999 / 60.0), "00:00:01:00.000"); // rounding carries
  EXPECT_EQ(engine::liveLinkTimecode(3723.25), "01:02:03:15.000");
  EXPECT_EQ(engine::liveLinkTimecode(86400.0 + 1.0), "00:00:01:00.000"); // hours wrap at 24
}

TEST(LiveLink, ArkitNamesAndSides) {
  const auto& shapes = engine::arkitShapes();
  ASSERT_EQ(shapes.size(), 52u);
  std::set<std::string> names;
  int left = 0, right = 0;
  for (const auto& s : shapes) {
    names.insert(s.name);
    left += s.side == engine::FaceSide::left;
    right += s.side == engine::FaceSide::right;
  }
  EXPECT_EQ(names.size(), 52u);
  EXPECT_EQ(left, 18);
  EXPECT_EQ(right, 18);
  EXPECT_EQ(shapes.front().name, "EyeBlinkLeft");
  EXPECT_EQ(shapes.back().name, "TongueOut");
  EXPECT_EQ(shapes[static_cast<size_t>(column("EyeBlinkLeft"))].base, "EyeBlink");
  EXPECT_EQ(shapes[static_cast<size_t>(column("JawLeft"))].side, engine::FaceSide::none); // a direction
  EXPECT_EQ(shapes[static_cast<size_t>(column("MouthRight"))].side, engine::FaceSide::none);
  EXPECT_EQ(engine::liveLinkRotationColumns().size(), 9u);

  EXPECT_EQ(engine::regionSide("left_upper"), engine::FaceSide::left);
  EXPECT_EQ(engine::regionSide("right_lower"), engine::FaceSide::right);
  EXPECT_EQ(engine::regionSide("UpperRight"), engine::FaceSide::right);
  EXPECT_EQ(engine::regionSide("brow_L"), engine::FaceSide::left);
  EXPECT_EQ(engine::regionSide("browR"), engine::FaceSide::right);
  EXPECT_EQ(engine::regionSide("lips"), engine::FaceSide::none); // "l" inside a word is no side
  EXPECT_EQ(engine::regionSide("forehead"), engine::FaceSide::none);
  EXPECT_EQ(engine::regionSide("left-right"), engine::FaceSide::none); // both
}

TEST(LiveLink, MatchesNamesWithoutCaseAndPicksRegionsBySide) {
  // regions: left_upper (0), right_upper (1), mouth (2, no side)
  const auto w = test_support::syntheticWeights(5, 60.0, {"left_upper", "right_upper", "mouth"},
                                                {"JAWOPEN", "eyeBlink_L", "eyeSquint", "smile", "mouthFunnel"});
  const auto m = engine::liveLinkMapping(w, nullptr);
  ASSERT_EQ(m.columns.size(), 52u);
  const int shapes = w.shapeCount();
  const auto& jaw = m.columns[static_cast<size_t>(column("JawOpen"))];
  EXPECT_EQ(jaw.shape, 0);
  ASSERT_EQ(jaw.terms.size(), 3u); // every region, plain mean without a rig
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(jaw.terms[static_cast<size_t>(k)].first, k * shapes + 0);
    EXPECT_DOUBLE_EQ(jaw.terms[static_cast<size_t>(k)].second, 1.0 / 3.0);
  }
  EXPECT_EQ(m.columns[static_cast<size_t>(column("EyeBlinkLeft"))].shape, 1); // _L variant
  EXPECT_EQ(m.columns[static_cast<size_t>(column("EyeBlinkLeft"))].terms.size(), 3u);
  EXPECT_EQ(m.columns[static_cast<size_t>(column("EyeBlinkRight"))].shape, -1); // no eyeBlink_R
  EXPECT_TRUE(m.columns[static_cast<size_t>(column("EyeBlinkRight"))].terms.empty());
  const auto& squint_left = m.columns[static_cast<size_t>(column("EyeSquintLeft"))];
  EXPECT_EQ(squint_left.shape, 2);
  ASSERT_EQ(squint_left.terms.size(), 1u); // side-less shape: the left region only
  EXPECT_EQ(squint_left.terms[0].first, 0 * shapes + 2);
  EXPECT_EQ(squint_left.terms[0].second, 1.0);
  const auto& squint_right = m.columns[static_cast<size_t>(column("EyeSquintRight"))];
  ASSERT_EQ(squint_right.terms.size(), 1u);
  EXPECT_EQ(squint_right.terms[0].first, 1 * shapes + 2);
  EXPECT_EQ(m.columns[static_cast<size_t>(column("MouthFunnel"))].shape, 4);
  EXPECT_EQ(m.unmatched_shapes, (std::vector<std::string>{"smile"}));
  EXPECT_TRUE(m.notes.empty());

  // no region says left or right: side-less shapes mix every region, with a note
  const auto plain = test_support::syntheticWeights(5, 60.0, {"upper", "lower"}, {"eyeSquint"});
  const auto pm = engine::liveLinkMapping(plain, nullptr);
  EXPECT_EQ(pm.columns[static_cast<size_t>(column("EyeSquintLeft"))].terms.size(), 2u);
  EXPECT_EQ(pm.notes.size(), 2u);
  // a global solve: the one weight, for both sides
  const auto global = test_support::syntheticWeights(5, 60.0, {"global"}, {"eyeSquint"});
  const auto gm = engine::liveLinkMapping(global, nullptr);
  ASSERT_EQ(gm.columns[static_cast<size_t>(column("EyeSquintRight"))].terms.size(), 1u);
  EXPECT_EQ(gm.columns[static_cast<size_t>(column("EyeSquintRight"))].terms[0], (std::pair<int, double>{0, 1.0}));
  EXPECT_TRUE(gm.notes.empty());
}

TEST(LiveLink, RegionSharesAreTheLeastSquaresWeights) {
  // two vertices:   v0 fully in region 0, moved (1,0,0) by the shape;  v1 half and half, moved (0,2,0)
  engine::RegionRig rig;
  rig.region_names = {"left", "right"};
  rig.region_weights.resize(2, 2);
  rig.region_weights << 1.0f, 0.0f, 0.5f, 0.5f;
  engine::RigShape shape;
  shape.name = "eyeSquint";
  shape.delta.resize(2, 3);
  shape.delta << 1, 0, 0, 0, 2, 0;
  rig.rig.shapes.push_back(shape);
  rig.rig.neutral.V = engine::Mesh::RowsX3f::Zero(2, 3);
  const auto w = test_support::syntheticWeights(3, 60.0, {"left", "right"}, {"eyeSquint"});
  // the Left column over region 0 alone: rho = r_0, c_0 = (1*1*1 + .5*.5*4) / (1*1 + .25*4) = 1
  // a side-less column would use both: c_0 = (1 + .5*4) / 5 = 0.6, c_1 = (.5*4) / 5 = 0.4
  rig.region_names = {"left", "right"};
  const auto m = engine::liveLinkMapping(w, &rig);
  const auto& left = m.columns[static_cast<size_t>(column("EyeSquintLeft"))];
  ASSERT_EQ(left.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(left.terms[0].second, 1.0);
  // rename the shape to an ARKit name without a side: both regions, by their share of the motion
  auto w2 = w;
  w2.shape_names = {"cheekPuff"};
  rig.rig.shapes[0].name = "cheekPuff";
  const auto m2 = engine::liveLinkMapping(w2, &rig);
  const auto& puff = m2.columns[static_cast<size_t>(column("CheekPuff"))];
  ASSERT_EQ(puff.terms.size(), 2u);
  EXPECT_DOUBLE_EQ(puff.terms[0].second, 0.6);
  EXPECT_DOUBLE_EQ(puff.terms[1].second, 0.4);
}

TEST(LiveLink, WritesTheAppsLayout) {
  test_support::TempDir dir;
  const auto w = test_support::syntheticWeights(12, 120.0, {"left_upper", "right_upper"}, {"jawOpen", "eyeWide"});
  const auto m = engine::liveLinkMapping(w, nullptr);
  ASSERT_TRUE(engine::writeLiveLinkCsv(dir / "ll.csv", w, m).ok());
  std::ifstream in(dir / "ll.csv");
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ','))
      fields.push_back(f);
    rows.push_back(fields);
  }
  ASSERT_EQ(rows.size(), 13u);
  ASSERT_EQ(rows[0].size(), 63u);
  EXPECT_EQ(rows[0][0], "Timecode");
  EXPECT_EQ(rows[0][1], "BlendShapeCount");
  EXPECT_EQ(rows[0][2], "EyeBlinkLeft");
  EXPECT_EQ(rows[0][53], "TongueOut");
  EXPECT_EQ(rows[0][54], "HeadYaw");
  EXPECT_EQ(rows[0][62], "RightEyeRoll");
  const int jaw = 2 + column("JawOpen"), wide_left = 2 + column("EyeWideLeft"), blink = 2 + column("EyeBlinkLeft");
  for (int j = 0; j < 12; ++j) {
    const auto& r = rows[static_cast<size_t>(j) + 1];
    ASSERT_EQ(r.size(), 63u);
    EXPECT_EQ(r[0], engine::liveLinkTimecode(j / 120.0));
    EXPECT_EQ(r[1], "61");
    EXPECT_DOUBLE_EQ(std::stod(r[static_cast<size_t>(jaw)]), 0.5 * w.weight(0, 0, j) + 0.5 * w.weight(1, 0, j));
    EXPECT_EQ(std::stod(r[static_cast<size_t>(wide_left)]), w.weight(0, 1, j));
    EXPECT_EQ(r[static_cast<size_t>(blink)], "0");
    for (size_t c = 54; c < 63; ++c)
      EXPECT_EQ(r[c], "0");
    for (const auto& field : r)
      EXPECT_EQ(field.find_first_of("eE"), std::string::npos) << field;
  }
  EXPECT_EQ(rows[2][0], "00:00:00:00.500");
}

TEST(LiveLink, TheIctFaceKitShapesFindTheirArkitColumns) {
  // the real rig's shape names (its OBJ files), as a project lists them
  const auto ict = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(ict / "generic_neutral_mesh.obj");
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(ict))
    if (e.path().extension() == ".obj" && e.path().stem() != "generic_neutral_mesh")
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 25u);
  const auto w = test_support::syntheticWeights(4, 60.0, {"global"}, names);
  const auto m = engine::liveLinkMapping(w, nullptr);
  EXPECT_TRUE(m.unmatched_shapes.empty()) << m.unmatched_shapes.front();
  const auto shapeOf = [&](const char* arkit) {
    const int s = m.columns[static_cast<size_t>(column(arkit))].shape;
    return s < 0 ? std::string("-") : names[static_cast<size_t>(s)];
  };
  EXPECT_EQ(shapeOf("EyeBlinkLeft"), "eyeBlink_L");
  EXPECT_EQ(shapeOf("EyeBlinkRight"), "eyeBlink_R");
  EXPECT_EQ(shapeOf("MouthSmileRight"), "mouthSmile_R");
  EXPECT_EQ(shapeOf("JawOpen"), "jawOpen");
  EXPECT_EQ(shapeOf("JawLeft"), "jawLeft");
  EXPECT_EQ(shapeOf("MouthPucker"), "mouthPucker");
  EXPECT_EQ(shapeOf("EyeWideLeft"), "-"); // the subset has no eyeWide
  // BrowInnerUp and CheekPuff have no side in ARKit: the mean of the rig's two halves
  for (const char* both : {"BrowInnerUp", "CheekPuff"}) {
    const auto& terms = m.columns[static_cast<size_t>(column(both))].terms;
    ASSERT_EQ(terms.size(), 2u) << both;
    EXPECT_EQ(terms[0].second, 0.5);
    EXPECT_EQ(terms[1].second, 0.5);
  }
  int matched = 0;
  for (const auto& c : m.columns)
    matched += c.shape >= 0;
  EXPECT_EQ(matched, 23); // 25 shapes, two pairs of them sharing a column
}

} // namespace
