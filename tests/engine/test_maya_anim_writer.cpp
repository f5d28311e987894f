// The Maya .anim writer, read back with an independent parser that follows Maya's animImportExport reader: words
// separated by white space and ';', '//' and '#' comments, a header of keywords, then `anim` lines each followed by an
// animData block whose keys are `time value inTangent outTangent tanLock weightLock breakdown`.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/export/maya_anim_writer.h"
#include "engine/export/maya_time_unit.h"
#include "export_fixtures.h"
#include "temp_dir.h"

namespace {

using test_support::TempDir;

struct AnimKey {
  double time = 0, value = 0;
  std::string in, out;
  int tan_lock = -1, weight_lock = -1, breakdown = -1;
};
struct AnimCurve {
  std::string full_attr, leaf_attr, node;
  int row = -1, child = -1, attr = -1;
  std::map<std::string, std::string> data; // input, output, weighted, preInfinity, postInfinity
  std::vector<AnimKey> keys;
};
struct AnimFile {
  std::map<std::string, std::string> header;
  std::vector<AnimCurve> curves;
  bool exponent_seen = false; // Maya's reader reads digits, '-' and '.' only
};

// Splits like Maya's reader: ';' ends a word, comments run to the end of the line, '{' and '}' are words.
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (const auto c = line.find("//"); c != std::string::npos) line.erase(c);
    if (const auto c = line.find('#'); c != std::string::npos) line.erase(c);
    std::string word;
    for (char ch : line + " ") {
      if (std::isspace(static_cast<unsigned char>(ch)) || ch == ';') {
        if (!word.empty()) out.push_back(word);
        word.clear();
        if (ch == ';') out.push_back(";");
      } else {
        word.push_back(ch);
      }
    }
  }
  return out;
}

double number(const std::string& w, AnimFile& file) {
  if (w.find_first_of("eE") != std::string::npos) file.exponent_seen = true;
  size_t used = 0;
  const double v = std::stod(w, &used);
  EXPECT_EQ(used, w.size()) << "not a number: " << w;
  return v;
}

AnimFile parseAnim(const std::string& text) {
  AnimFile file;
  const auto w = words(text);
  size_t i = 0;
  const auto next = [&]() -> std::string { return i < w.size() ? w[i++] : std::string(); };
  const auto expect = [&](const std::string& want) {
    const std::string got = next();
    EXPECT_EQ(got, want) << "at word " << i;
  };
  // header: keyword value ;
  while (i < w.size() && w[i] != "anim") {
    const std::string key = next();
    file.header[key] = next();
    expect(";");
  }
  while (i < w.size()) {
    expect("anim");
    AnimCurve c;
    c.full_attr = next();
    c.leaf_attr = next();
    c.node = next();
    c.row = static_cast<int>(number(next(), file));
    c.child = static_cast<int>(number(next(), file));
    c.attr = static_cast<int>(number(next(), file));
    expect(";");
    expect("animData");
    expect("{");
    while (i < w.size() && w[i] != "keys") {
      const std::string key = next();
      c.data[key] = next();
      expect(";");
    }
    expect("keys");
    expect("{");
    while (i < w.size() && w[i] != "}") {
      AnimKey k;
      k.time = number(next(), file);
      k.value = number(next(), file);
      k.in = next();
      k.out = next();
      k.tan_lock = static_cast<int>(number(next(), file));
      k.weight_lock = static_cast<int>(number(next(), file));
      k.breakdown = static_cast<int>(number(next(), file));
      expect(";");
      c.keys.push_back(k);
    }
    expect("}");
    expect("}");
    file.curves.push_back(std::move(c));
  }
  return file;
}

AnimFile readAnim(const std::filesystem::path& path) {
  return parseAnim(test_support::readText(path));
}

TEST(MayaAnim, TheParserReadsAFileInMayasDocumentedLayout) {
  // the layout of the Maya documentation's example, with comments, written by hand
  const AnimFile f = parseAnim(
      "animVersion 1.1;\nmayaVersion 2.5;\ntimeUnit ntsc;\nlinearUnit cm;\nangularUnit deg;\nstartTime 1;\n"
      "endTime 30;\n// a comment\nanim translate.translateX translateX pCube1 0 1 0;\nanimData {\n  input time;\n"
      "  output linear;\n  weighted 0;\n  preInfinity constant;\n  postInfinity constant;\n  keys {\n"
      "    1 0 linear linear 1 1 0;\n    30 -2.5 linear linear 1 1 0;\n  }\n}\n");
  ASSERT_EQ(f.curves.size(), 1u);
  EXPECT_EQ(f.header.at("timeUnit"), "ntsc");
  EXPECT_EQ(f.curves[0].node, "pCube1");
  ASSERT_EQ(f.curves[0].keys.size(), 2u);
  EXPECT_EQ(f.curves[0].keys[1].value, -2.5);
}

TEST(MayaAnim, OneCurvePerTargetKeyedOncePerFrameWithExactValues) {
  TempDir dir;
  const auto w =
      test_support::syntheticWeights(120, 60.0, {"left_upper", "right_upper"}, {"jawOpen", "smile", "blink"}, 1);
  const auto targets = engine::allRegionShapeTargets(w.region_names, w.shape_names, false);
  const auto path = dir / "take.anim";
  engine::KeyCount keys;
  ASSERT_TRUE(engine::writeMayaAnim(path, w, targets, {}, &keys).ok());
  EXPECT_EQ(keys.kept, 6 * 120);
  EXPECT_EQ(keys.total, 6 * 120);

  const AnimFile f = readAnim(path);
  EXPECT_EQ(f.header.at("animVersion"), "1.1");
  EXPECT_TRUE(f.header.count("mayaVersion"));
  EXPECT_EQ(f.header.at("timeUnit"), "ntscf");
  EXPECT_EQ(f.header.at("linearUnit"), "cm");
  EXPECT_EQ(f.header.at("angularUnit"), "deg");
  EXPECT_EQ(f.header.at("startTime"), "1");
  EXPECT_EQ(f.header.at("endTime"), "120");
  EXPECT_FALSE(f.exponent_seen);
  ASSERT_EQ(f.curves.size(), 6u);
  for (size_t c = 0; c < f.curves.size(); ++c) {
    const AnimCurve& curve = f.curves[c];
    const auto& t = targets[c];
    EXPECT_EQ(curve.leaf_attr, t.name);
    EXPECT_EQ(curve.full_attr, "weight." + t.name);
    EXPECT_EQ(curve.node, "blendShape1");
    EXPECT_EQ(curve.row, 0);
    EXPECT_EQ(curve.child, 0);
    EXPECT_EQ(curve.attr, static_cast<int>(c));
    EXPECT_EQ(curve.data.at("input"), "time");
    EXPECT_EQ(curve.data.at("output"), "unitless");
    EXPECT_EQ(curve.data.at("weighted"), "0");
    EXPECT_EQ(curve.data.at("preInfinity"), "constant");
    EXPECT_EQ(curve.data.at("postInfinity"), "constant");
    ASSERT_EQ(curve.keys.size(), 120u);
    for (int j = 0; j < 120; ++j) {
      const AnimKey& k = curve.keys[static_cast<size_t>(j)];
      EXPECT_EQ(k.time, 1 + j);
      EXPECT_EQ(k.value, w.weight(t.region, t.shape, j)) << t.name << " frame " << j; // exact round trip
      EXPECT_EQ(k.in, "linear");
      EXPECT_EQ(k.out, "linear");
      EXPECT_EQ(k.tan_lock, 1);
      EXPECT_EQ(k.weight_lock, 1);
      EXPECT_EQ(k.breakdown, 0);
    }
  }
  EXPECT_EQ(targets[0].name, "jawOpen_left_upper");
  EXPECT_EQ(targets[5].name, "blink_right_upper");
}

TEST(MayaAnim, KeyReductionKeepsEveryCurveWithinTheTolerance) {
  TempDir dir;
  const auto w = test_support::syntheticWeights(600, 120.0, {"left", "right"}, {"a", "b", "c", "d"}, 0);
  const auto targets = engine::allRegionShapeTargets(w.region_names, w.shape_names, false);
  long previous_kept = 600L * 8 + 1;
  for (double tolerance : {0.0005, 0.005, 0.02}) {
    engine::MayaAnimOptions options;
    options.tolerance = tolerance;
    engine::KeyCount keys;
    ASSERT_TRUE(engine::writeMayaAnim(dir / "reduced.anim", w, targets, options, &keys).ok());
    const AnimFile f = readAnim(dir / "reduced.anim");
    EXPECT_EQ(f.header.at("timeUnit"), "120fps");
    ASSERT_EQ(f.curves.size(), targets.size());
    long kept = 0;
    for (size_t c = 0; c < f.curves.size(); ++c) {
      const auto& k = f.curves[c].keys;
      kept += static_cast<long>(k.size());
      ASSERT_GE(k.size(), 2u);
      EXPECT_EQ(k.front().time, 0);
      EXPECT_EQ(k.back().time, 599);
      // Maya's linear tangents: the value at every frame is the straight line between the surrounding keys
      size_t s = 0;
      for (int j = 0; j < 600; ++j) {
        while (s + 1 < k.size() - 1 && k[s + 1].time <= j)
          ++s;
        const double t = (j - k[s].time) / (k[s + 1].time - k[s].time);
        const double value = k[s].value * (1 - t) + k[s + 1].value * t;
        EXPECT_LE(std::abs(value - w.weight(targets[c].region, targets[c].shape, j)), tolerance)
            << targets[c].name << " frame " << j << " tolerance " << tolerance;
      }
    }
    EXPECT_EQ(keys.kept, kept);
    EXPECT_EQ(keys.total, 600L * 8);
    EXPECT_LT(keys.kept, previous_kept) << "tolerance " << tolerance; // a larger tolerance keeps fewer keys
    previous_kept = keys.kept;
  }
}

TEST(MayaAnim, TimeUnitsFollowTheTakeRate) {
  const std::pair<double, const char*> cases[] = {
      {15, "game"},          {24, "film"},        {25, "pal"},         {30, "ntsc"},
      {48, "show"},          {50, "palf"},        {60, "ntscf"},       {100, "100fps"},
      {120, "120fps"},       {240, "240fps"},     {29.97, "29.97fps"}, {30000.0 / 1001.0, "29.97fps"},
      {23.976, "23.976fps"}, {59.94, "59.94fps"},
  };
  for (const auto& [rate, name] : cases) {
    std::string unit;
    EXPECT_TRUE(engine::mayaTimeUnit(rate, unit)) << rate;
    EXPECT_EQ(unit, name) << rate;
  }
  std::string unit;
  EXPECT_FALSE(engine::mayaTimeUnit(37.0, unit));
  EXPECT_FALSE(engine::mayaTimeUnit(90.5, unit));

  // a rate Maya has no unit for keys in seconds
  TempDir dir;
  const auto w = test_support::syntheticWeights(10, 37.0, {"global"}, {"jawOpen"}, 1);
  ASSERT_TRUE(
      engine::writeMayaAnim(dir / "sec.anim", w, engine::allRegionShapeTargets(w.region_names, w.shape_names, true))
          .ok());
  const AnimFile f = readAnim(dir / "sec.anim");
  EXPECT_EQ(f.header.at("timeUnit"), "sec");
  ASSERT_EQ(f.curves.size(), 1u);
  EXPECT_EQ(f.curves[0].leaf_attr, "jawOpen");
  for (int j = 0; j < 10; ++j)
    EXPECT_EQ(f.curves[0].keys[static_cast<size_t>(j)].time, (1 + j) / 37.0);
  EXPECT_FALSE(f.exponent_seen);
}

TEST(MayaAnim, BadInputIsAnErrorAndLeavesTheOldFile) {
  TempDir dir;
  const auto path = dir.write("old.anim", "previous");
  auto w = test_support::syntheticWeights(20, 60.0, {"left", "right"}, {"jawOpen"});
  const auto targets = engine::allRegionShapeTargets(w.region_names, w.shape_names, false);
  w.W(1, 7) = std::nan("");
  engine::Status s = engine::writeMayaAnim(path, w, targets);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.file, path.string());
  EXPECT_EQ(s.message, "curve \"jawOpen_right\" has a non-finite weight at frame 7");
  EXPECT_EQ(test_support::readText(path), "previous");

  w.W(1, 7) = 0.5;
  engine::MayaAnimOptions bad_node;
  bad_node.node = "blend shape";
  s = engine::writeMayaAnim(path, w, targets, bad_node);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("is not a Maya node name"), std::string::npos);
  s = engine::writeMayaAnim(path, w, {});
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(test_support::readText(path), "previous");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1); // no temporary left
}

TEST(RegionShapeTargets, NamesAreMayaAttributeNamesAndUnique) {
  EXPECT_EQ(engine::regionShapeTargetName("jawOpen", "left_upper", false), "jawOpen_left_upper");
  EXPECT_EQ(engine::regionShapeTargetName("jawOpen", "global", true), "jawOpen");
  EXPECT_EQ(engine::regionShapeTargetName("mouth.smile", "left lip", false), "mouth_smile_left_lip");
  EXPECT_EQ(engine::regionShapeTargetName("3dBlink", "r", false), "_3dBlink_r");
  const auto targets = engine::allRegionShapeTargets({"a.b", "a_b"}, {"x", "neutral"}, false);
  ASSERT_EQ(targets.size(), 4u);
  EXPECT_EQ(targets[0].name, "x_a_b");
  EXPECT_EQ(targets[2].name, "x_a_b_2"); // region "a_b" cleans to the same name as "a.b"
  const auto global = engine::allRegionShapeTargets({"global"}, {"neutral", "jawOpen"}, true);
  EXPECT_EQ(global[0].name, "neutral_2"); // neutral.obj is export-rig's neutral mesh
  EXPECT_EQ(global[1].name, "jawOpen");
  EXPECT_EQ(global[1].region, 0);
  EXPECT_EQ(global[1].shape, 1);
}

} // namespace
