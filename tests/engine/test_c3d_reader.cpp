// readC3d on the real sample files: oracle values from the data READMEs, BTK's and ezc3d's own tests, and a loop
// over every C3D file of btk-c3d-samples/C3DSamples and ezc3d-testfiles with a decision per malformed file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "engine/io/c3d_reader.h"
#include "shared_data.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::C3dProcessor;
using engine::C3dReadInfo;
using engine::Take;
using take_test::missingSamples;

const char* kC3dSamples = "btk-c3d-samples/C3DSamples";
const char* kEzc3d = "ezc3d-testfiles";

fs::path sample(const std::string& relative) {
  return test_support::sharedData(kC3dSamples) / relative;
}

void expectPoint(const Take& take, int marker, int frame, double x, double y, double z, double tolerance) {
  ASSERT_LT(marker, take.markerCount());
  ASSERT_LT(frame, take.frameCount());
  ASSERT_TRUE(take.present(frame, marker)) << take.labels[marker] << " frame " << frame;
  const Eigen::Vector3f p = take.position(frame, marker);
  EXPECT_NEAR(p.x(), x, tolerance) << take.labels[marker] << " frame " << frame;
  EXPECT_NEAR(p.y(), y, tolerance) << take.labels[marker] << " frame " << frame;
  EXPECT_NEAR(p.z(), z, tolerance) << take.labels[marker] << " frame " << frame;
}

// [SECTION] Processor formats and storage types (c3d.org sample01, sample02, sample08)

struct Eb015Variant {
  const char* file;
  C3dProcessor processor;
  bool float_storage;
};

// The six Eb015 files hold the same data in every processor format and storage type (sample01/readme.txt).
TEST(C3dReader, Eb015AllSixFormatsDecodeTheReadmeOracle) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(sample("c3d.org/sample01"));
  const Eb015Variant variants[] = {
      {"Eb015pi.c3d", C3dProcessor::kIntel, false}, {"Eb015pr.c3d", C3dProcessor::kIntel, true},
      {"Eb015si.c3d", C3dProcessor::kMips, false},  {"Eb015sr.c3d", C3dProcessor::kMips, true},
      {"Eb015vi.c3d", C3dProcessor::kDec, false},   {"Eb015vr.c3d", C3dProcessor::kDec, true},
  };
  Take reference;
  for (const Eb015Variant& v : variants) {
    SCOPED_TRACE(v.file);
    Take take;
    C3dReadInfo info;
    const engine::Status status = engine::readC3d(sample(std::string("c3d.org/sample01/") + v.file), take, &info);
    ASSERT_TRUE(status.ok()) << status.text();
    EXPECT_EQ(info.processor, v.processor);
    EXPECT_EQ(info.float_storage, v.float_storage);
    EXPECT_EQ(info.units, "mm");
    EXPECT_EQ(take.markerCount(), 26);
    EXPECT_EQ(take.frameCount(), 450);
    EXPECT_EQ(take.rate, 50.0);
    EXPECT_EQ(take.first_frame, 1);
    EXPECT_EQ(take.labels[0], "RFT1");
    // btk-c3d-samples/README.md: point 0 / frame 0 and point 5 / frame 100, 226 of 11700 samples invalid.
    expectPoint(take, 0, 0, 248.5833, 226.8333, 37.4167, 1e-3);
    expectPoint(take, 5, 100, -64.7500, 431.0833, 34.7500, 1e-3);
    EXPECT_EQ(missingSamples(take), 226);
    EXPECT_EQ(int64_t(take.markerCount()) * take.frameCount(), 11700);
    // BTK's C3DFileIOTest (Sample01_*): RFT1 frame 8 x, point #18 frame 16.
    EXPECT_NEAR(take.position(8, 0).x(), 250.4166, 1e-4);
    expectPoint(take, 17, 16, 285.0, 222.4166, 564.4166, 1e-4);
    // A missing sample is NaN in all three coordinates.
    for (int f = 0; f < take.frameCount(); ++f)
      for (int m = 0; m < take.markerCount(); ++m)
        if (!take.present(f, m)) {
          ASSERT_TRUE(take.position(f, m).array().isNaN().all());
        }
    // The six files decode to the same floats: the int and real variants were made from the same data.
    if (reference.frameCount() == 0)
      reference = take;
    else
      EXPECT_TRUE(take_test::sameBits(reference, take));
  }
}

// sample02: the same data in six formats; BTK's tests give RSK1 (point 3) at frame 16. The Intel and MIPS int
// files hold y = 523.5606, the others 523.8418 (BTK's Sample02_* tests have these two values too): the int
// files were converted separately, so only the real ones and DEC_INT share every value.
TEST(C3dReader, Sample02MatchesBtkOracle) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(sample("c3d.org/sample02"));
  const std::map<std::string, double> rsk1_y = {{"DEC_INT.C3D", 523.8418}, {"Dec_real.c3d", 523.8417},
                                                {"pc_int.c3d", 523.5606},  {"pc_real.c3d", 523.8417},
                                                {"sgi_int.c3d", 523.5606}, {"sgi_real.c3d", 523.8417}};
  for (const auto& [file, y] : rsk1_y) {
    SCOPED_TRACE(file);
    Take take;
    const engine::Status status = engine::readC3d(sample("c3d.org/sample02/" + file), take);
    ASSERT_TRUE(status.ok()) << status.text();
    EXPECT_EQ(take.markerCount(), 36);
    EXPECT_EQ(take.frameCount(), 89);
    EXPECT_EQ(take.rate, 50.0);
    EXPECT_EQ(take.labels[3], "RSK1");
    expectPoint(take, 3, 16, 384.0944, y, 311.2683, 1e-4);
    EXPECT_EQ(missingSamples(take), 228); // README table
  }
}

// sample08: the same data as Eb015pi.c3d with the parameter and data sections moved; only a reader that follows
// the header pointers gets the same take (sample08/readme.txt).
TEST(C3dReader, Sample08FollowsHeaderPointers) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(sample("c3d.org/sample08"));
  Take reference;
  ASSERT_TRUE(engine::readC3d(sample("c3d.org/sample01/Eb015pi.c3d"), reference).ok());
  for (const char* file : {"TESTAPI.c3d", "TESTBPI.c3d", "TESTCPI.c3d", "TESTDPI.c3d"}) {
    SCOPED_TRACE(file);
    Take take;
    const engine::Status status = engine::readC3d(sample(std::string("c3d.org/sample08/") + file), take);
    ASSERT_TRUE(status.ok()) << status.text();
    EXPECT_EQ(take.labels, reference.labels);
    EXPECT_TRUE(take_test::sameBits(reference, take));
  }
}

// [SECTION] Modern vendor files (ezc3d-testfiles, expectations from ezc3d's test/test_ezc3d.cpp and the README)

TEST(C3dReader, ViconMatchesEzc3dOracle) {
  const fs::path path = test_support::sharedData(kEzc3d) / "Vicon.c3d";
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  const engine::Status status = engine::readC3d(path, take);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(take.markerCount(), 51);
  EXPECT_EQ(take.frameCount(), 580);
  EXPECT_EQ(take.rate, 100.0);
  EXPECT_EQ(take.first_frame, 1);
  EXPECT_EQ(take.labels[0], "boite:gauche_ext"); // subject prefixes are kept
  EXPECT_EQ(take.markerIndex("Daphnee:ASISr") >= 0, true);
  EXPECT_EQ(missingSamples(take), 305); // README: 305 of 29580 samples have residual < 0
  EXPECT_FLOAT_EQ(take.position(0, 0).x(), 44.16278839111328f);
  EXPECT_FLOAT_EQ(take.position(579, 50).z(), 99.682586669921875f);
  double sum = 0.0; // ezc3d sums x + y + z of every valid point
  for (int f = 0; f < take.frameCount(); ++f)
    for (int m = 0; m < take.markerCount(); ++m)
      if (take.present(f, m))
        sum += double(take.positions(3 * m, f)) + take.positions(3 * m + 1, f) + take.positions(3 * m + 2, f);
  EXPECT_NEAR(sum, 42506014.918278672, 1e-3);
}

TEST(C3dReader, QualisysStartsAtFrame705) {
  const fs::path path = test_support::sharedData(kEzc3d) / "Qualisys.c3d";
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  C3dReadInfo info;
  const engine::Status status = engine::readC3d(path, take, &info);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(take.markerCount(), 55);
  EXPECT_EQ(take.frameCount(), 340);
  EXPECT_EQ(take.rate, 200.0);
  EXPECT_EQ(take.first_frame, 705);
  EXPECT_EQ(missingSamples(take), 0);
  EXPECT_EQ(info.analog_words_per_frame, 690); // 69 channels x 10 samples, skipped
}

// Optotrak.c3d declares frames 1..1149 but holds 29; the data ends exactly on a frame boundary. Decision: like
// ezc3d, read the 29 frames without an error, and say so in the warnings.
TEST(C3dReader, OptotrakReadsThe29FramesPresent) {
  const fs::path path = test_support::sharedData(kEzc3d) / "Optotrak.c3d";
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  C3dReadInfo info;
  const engine::Status status = engine::readC3d(path, take, &info);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(take.markerCount(), 54);
  EXPECT_EQ(take.frameCount(), 29);
  EXPECT_EQ(info.declared_frames, 1149);
  EXPECT_EQ(take.rate, 30.0);
  EXPECT_EQ(take.labels[0], "Marker_1");
  ASSERT_FALSE(info.warnings.empty());
  EXPECT_TRUE(std::any_of(info.warnings.begin(), info.warnings.end(), [](const std::string& w) {
    return w.find("29") != std::string::npos && w.find("1149") != std::string::npos;
  }));
}

// [SECTION] Odd files, with BTK's oracle values where its tests give them

TEST(C3dReader, BadParameterOffsetMatchesBtk) {
  // ANALOG:UNITS claims 4x32 characters but the next entry starts sooner; only POINT parameters matter here.
  Take take;
  const fs::path path = sample("others/badParameterOffset.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  const engine::Status status = engine::readC3d(path, take);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(take.markerCount(), 41);
  EXPECT_EQ(take.first_frame, 1);
  EXPECT_EQ(take.frameCount(), 111);
  EXPECT_EQ(take.rate, 250.0);
  EXPECT_EQ(take.labels[0], "Point    1"); // inner spaces are kept
  EXPECT_EQ(take.labels[40], "Point   41");
  EXPECT_NEAR(take.position(0, 0).x(), 168.093002, 1e-5);
  EXPECT_NEAR(take.position(10, 29).y(), 731.903015, 1e-5);
  // BTK reports (0, 0, 0) for point 41 at frame 111: its residual is negative, so here it is missing.
  EXPECT_FALSE(take.present(110, 40));
}

TEST(C3dReader, PhoenixFilesUseHeaderFramesDespiteDataStartZero) {
  // sample13: POINT:DATA_START = 0 and POINT:FRAMES = last + 1; the header is right (BTK: 499 and 514 frames).
  MOCAPBLEND_REQUIRE_SHARED_DATA(sample("c3d.org/sample13"));
  Take dance;
  ASSERT_TRUE(engine::readC3d(sample("c3d.org/sample13/Dance.c3d"), dance).ok());
  EXPECT_EQ(dance.markerCount(), 40);
  EXPECT_EQ(dance.frameCount(), 499);
  EXPECT_NEAR(dance.rate, 65.05, 0.01);
  Take golf;
  ASSERT_TRUE(engine::readC3d(sample("c3d.org/sample13/golfswing.c3d"), golf).ok());
  EXPECT_EQ(golf.markerCount(), 29);
  EXPECT_EQ(golf.frameCount(), 514);
  EXPECT_NEAR(golf.rate, 107.53, 0.01);
}

TEST(C3dReader, PhasespaceWithoutParametersReadsFromTheHeader) {
  // sample20: 3D data but an empty parameter section. Decision: read what the header describes (40 points,
  // 701 frames, 30 Hz, float), as BTK's test does; labels become uname*1..uname*40 and a warning says why.
  const fs::path path = sample("c3d.org/sample20/phasespace_sample.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  C3dReadInfo info;
  const engine::Status status = engine::readC3d(path, take, &info);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(take.markerCount(), 40);
  EXPECT_EQ(take.frameCount(), 701);
  EXPECT_EQ(take.rate, 30.0);
  EXPECT_EQ(take.labels[0], "uname*1");
  EXPECT_EQ(take.labels[39], "uname*40");
  EXPECT_EQ(missingSamples(take), 1281); // README table
  EXPECT_FALSE(info.warnings.empty());
}

TEST(C3dReader, SubjectPrefixedLabelsAndFirstFrame) {
  const fs::path path = sample("others/shd01.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  ASSERT_TRUE(engine::readC3d(path, take).ok());
  // BTK's UTF8 test reads a copy of this file: 27 points, frames 91..327, 250 Hz.
  EXPECT_EQ(take.markerCount(), 27);
  EXPECT_EQ(take.first_frame, 91);
  EXPECT_EQ(take.first_frame + take.frameCount() - 1, 327);
  EXPECT_EQ(take.rate, 250.0);
  EXPECT_EQ(take.labels[0], "AbcdeFghijk:RASI");
  EXPECT_EQ(take.labels[26], "AbcdeFghijk:LFIN");
}

TEST(C3dReader, UnitsAreConvertedToMillimetres) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(sample("c3d.org/sample15/FP1.C3D"));
  // Peak stores "meters" in a 4-character field: "mete". Its first point is (0.73045, 0.58707, 0.81072) m.
  Take fp1;
  C3dReadInfo info;
  ASSERT_TRUE(engine::readC3d(sample("c3d.org/sample15/FP1.C3D"), fp1, &info).ok());
  EXPECT_EQ(info.units, "mete");
  EXPECT_EQ(info.millimetres_per_unit, 1000.0);
  expectPoint(fp1, 0, 0, 730.45, 587.0667, 810.7167, 1e-2);
  // BKIN and MotionMonitor use "m".
  Take bkin;
  ASSERT_TRUE(engine::readC3d(sample("c3d.org/sample22/BKINtechnologies.c3d"), bkin, &info).ok());
  EXPECT_EQ(info.units, "m");
  EXPECT_EQ(info.millimetres_per_unit, 1000.0);
  expectPoint(bkin, 0, 0, 184.97168, 651.36951, 0.0, 1e-3);
}

TEST(C3dReader, MotionMonitorUsesTheParameterLayoutAndNamesTheEmptyLabel) {
  // sample24: the header says 16 analog words per frame, ANALOG:USED x RATE ratio says 16 x 7 = 112, and only
  // 112 fits the data block (840 frames exactly). Decision: the parameters' layout. With it every residual is
  // >= 0 and the median marker step is ~1 mm per frame; with the header's the "points" are analog samples and
  // jump metres between frames (the README's "2420 invalid" count came from reading it that way).
  // POINT:LABELS is NUL-padded and its first label is empty: that marker becomes uname*1.
  const fs::path path = sample("c3d.org/sample24/MotionMonitorC3D.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  C3dReadInfo info;
  ASSERT_TRUE(engine::readC3d(path, take, &info).ok());
  EXPECT_EQ(info.analog_words_per_frame, 112);
  EXPECT_EQ(take.markerCount(), 8);
  EXPECT_EQ(take.frameCount(), 840);
  EXPECT_EQ(take.rate, 140.0);
  EXPECT_EQ(missingSamples(take), 0);
  EXPECT_EQ(take.labels[0], "uname*1");
  EXPECT_EQ(take.labels[1], "M1");
  EXPECT_EQ(take.labels[7], "M7");
  std::vector<float> steps;
  for (int f = 1; f < take.frameCount(); ++f)
    for (int m = 0; m < take.markerCount(); ++m)
      steps.push_back((take.position(f, m) - take.position(f - 1, m)).norm());
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  EXPECT_LT(steps[steps.size() / 2], 5.0f); // mm per frame at 140 Hz
}

TEST(C3dReader, DuplicateLabelsAreMadeUnique) {
  // sample28 (BTS) repeats labels ("r should" twice...). Decision: keep the first, rename repeats "<label>_2" so
  // that every marker can still be found by label; a warning counts them.
  const fs::path path = sample("c3d.org/sample28/dynamic.C3D");
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  Take take;
  C3dReadInfo info;
  ASSERT_TRUE(engine::readC3d(path, take, &info).ok());
  EXPECT_EQ(take.markerCount(), 34);
  EXPECT_EQ(take.labels[0], "r should");
  EXPECT_GE(take.markerIndex("r should_2"), 1);
  std::vector<std::string> sorted = take.labels;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  EXPECT_FALSE(info.warnings.empty());
}

// [SECTION] Every file of both collections

struct Expectation {
  bool ok = true;
  int markers = 0;
  int frames = 0;
  int64_t missing = -1; // -1: not checked
  double rate = 0.0;
  int first_frame = 1;
};

// Point counts, frame counts, rates and invalid-sample counts from btk-c3d-samples/README.md (its quick reader
// agrees with BTK's tests where those exist) and ezc3d-testfiles/README.md. Decisions for the odd files:
//  - others/Empty.c3d (0 bytes): error "the file is empty (0 bytes)".
//  - sample18/bad_parameter_section.c3d: its last parameter entries run into the data block (block 12, where
//    POINT:DATA_START and the header say data starts). BTK refuses the file ("Bad data first block"); we stop
//    reading parameters at the data block, as every POINT parameter comes before it, and read the 332 frames.
//  - sample20/phasespace_sample.c3d: no parameters; read from the header (see the test above).
//  - sample21/sample21.c3d: the README says the real rates were 200/1000 Hz but the file claims 60/1020 Hz. The
//    layout is consistent, so the take reads with the stored 60 Hz: nothing in the file tells the truth.
//  - sample24/MotionMonitorC3D.c3d: the parameter layout (0 invalid samples, not the README's 2420; see above).
//  - sample28 dynamic/standing, others/561xxa01: no POINT:SCALE/RATE/DATA_START/FRAMES; the header gives them.
//  - sample06/MACsample.c3d: header scale 0.0551 vs POINT:SCALE 0.0215. We keep the header's, as BTK does: it
//    puts the shoulder markers at ~1.46 m and the heels at ~8 cm; POINT:SCALE would give 0.57 m shoulders.
//  - others/parameterOverflow.c3d: ANALYSIS:VALUES runs past the declared parameter blocks but not into the
//    data: read normally. others/mocap36.c3d: POINT:LABELS lacks its description byte; entries are found by
//    their offsets, so nothing is lost. others/1123x01EMG.c3d: analog only, a take of 0 markers and 4564 frames.
//  - ezc3d Optotrak.c3d: 29 of 1149 declared frames, read with a warning.
const std::map<std::string, Expectation>& expectations() {
  static const std::map<std::string, Expectation> table = {
      {"c3d.org/sample01/Eb015pi.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample01/Eb015pr.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample01/Eb015si.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample01/Eb015sr.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample01/Eb015vi.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample01/Eb015vr.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample02/DEC_INT.C3D", {true, 36, 89, 228, 50}},
      {"c3d.org/sample02/Dec_real.c3d", {true, 36, 89, 228, 50}},
      {"c3d.org/sample02/pc_int.c3d", {true, 36, 89, 228, 50}},
      {"c3d.org/sample02/pc_real.c3d", {true, 36, 89, 228, 50}},
      {"c3d.org/sample02/sgi_int.c3d", {true, 36, 89, 228, 50}},
      {"c3d.org/sample02/sgi_real.c3d", {true, 36, 89, 228, 50}},
      {"c3d.org/sample04/sub_labels.c3d", {true, 114, 333, 19753, 60}},
      {"c3d.org/sample06/MACsample.c3d", {true, 33, 180, 3565, 60}},
      {"c3d.org/sample08/TESTAPI.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample08/TESTBPI.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample08/TESTCPI.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample08/TESTDPI.c3d", {true, 26, 450, 226, 50}},
      {"c3d.org/sample09/PlugInC3D.c3d", {true, 86, 281, 9187, 60}},
      {"c3d.org/sample10/TYPE-2.C3D", {true, 13, 199, 653, 60}},
      {"c3d.org/sample10/TYPE-4.C3D", {true, 13, 199, 653, 60}},
      {"c3d.org/sample10/type-2a.c3d", {true, 25, 360, 6270, 60}},
      {"c3d.org/sample10/type-4a.c3d", {true, 25, 360, 6270, 60}},
      {"c3d.org/sample13/Dance.c3d", {true, 40, 499, 0, 65.0533}},
      {"c3d.org/sample13/golfswing.c3d", {true, 29, 514, 0, 107.527}},
      {"c3d.org/sample15/FP1.C3D", {true, 8, 480, 0, 60}},
      {"c3d.org/sample15/FP2.C3D", {true, 8, 480, 0, 60}},
      {"c3d.org/sample18/bad_parameter_section.c3d", {true, 45, 332, 6044, 120}},
      {"c3d.org/sample20/phasespace_sample.c3d", {true, 40, 701, 1281, 30}},
      {"c3d.org/sample21/sample21.c3d", {true, 14, 574, 0, 60}},
      {"c3d.org/sample22/BKINtechnologies.c3d", {true, 2, 5065, 0, 1000}},
      {"c3d.org/sample24/MotionMonitorC3D.c3d", {true, 8, 840, 0, 140}},
      {"c3d.org/sample28/dynamic.C3D", {true, 34, 296, 3572, 100}},
      {"c3d.org/sample28/standing.C3D", {true, 38, 200, 1232, 100}},
      {"c3d.org/sample28/type1.C3D", {true, 28, 296, 1796, 100}},
      {"others/1123x01EMG.c3d", {true, 0, 4564, 0, 1000}},
      {"others/561xxa01_anonym.C3D", {true, 34, 361, 982, 100}},
      {"others/ADemo1_rewrite_c3d_pc_float.c3d", {true, 24, 512, 85, 200}},
      {"others/ADemo1_rewrite_c3d_pc_integer.c3d", {true, 24, 512, 85, 200}},
      {"others/Analysis.c3d", {true, 24, 101, 0, 100}},
      {"others/Empty.c3d", {false}},
      {"others/FunctionalWalk.c3d", {true, 146, 438, 16671, 120, 480}},
      {"others/Gait.c3d", {true, 33, 487, 9682, 100}},
      {"others/MyCube.c3d", {true, 14, 1, 0, 50}},
      {"others/Res16bits.c3d", {true, 44, 100, 5, 100}},
      {"others/badParameterOffset.c3d", {true, 41, 111, 222, 250}},
      {"others/mocap36.c3d", {true, 36, 1380, 8244, 100}},
      {"others/parameterOverflow.c3d", {true, 142, 101, 0, 100}},
      {"others/shd01.c3d", {true, 27, 237, 0, 250, 91}},
      {"ezc3d:Vicon.c3d", {true, 51, 580, 305, 100}},
      {"ezc3d:Qualisys.c3d", {true, 55, 340, 0, 200, 705}},
      {"ezc3d:Optotrak.c3d", {true, 54, 29, -1, 30}},
  };
  return table;
}

bool isC3d(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".c3d";
}

TEST(C3dReader, EveryFileReadsOrFailsCleanly) {
  const fs::path btk = test_support::sharedData(kC3dSamples);
  const fs::path ezc3d = test_support::sharedData(kEzc3d);
  MOCAPBLEND_REQUIRE_SHARED_DATA(btk);
  MOCAPBLEND_REQUIRE_SHARED_DATA(ezc3d);
  std::vector<std::pair<std::string, fs::path>> files;
  for (const auto& entry : fs::recursive_directory_iterator(btk))
    if (entry.is_regular_file() && isC3d(entry.path()))
      files.emplace_back(fs::relative(entry.path(), btk).generic_string(), entry.path());
  for (const auto& entry : fs::directory_iterator(ezc3d))
    if (entry.is_regular_file() && isC3d(entry.path()))
      files.emplace_back("ezc3d:" + entry.path().filename().string(), entry.path());
  EXPECT_EQ(files.size(), expectations().size()) << "a C3D file was added or removed: update the table";
  for (const auto& [name, path] : files) {
    SCOPED_TRACE(name);
    const auto it = expectations().find(name);
    ASSERT_NE(it, expectations().end()) << "no expectation for " << name;
    const Expectation& e = it->second;
    Take take;
    take.labels = {"untouched"};
    const engine::Status status = engine::readC3d(path, take);
    if (!e.ok) {
      EXPECT_FALSE(status.ok());
      EXPECT_EQ(status.file, path.string());
      EXPECT_FALSE(status.message.empty());
      EXPECT_EQ(take.labels, std::vector<std::string>{"untouched"}) << "a failed read must leave the take alone";
      continue;
    }
    ASSERT_TRUE(status.ok()) << status.text();
    EXPECT_EQ(take.markerCount(), e.markers);
    EXPECT_EQ(take.frameCount(), e.frames);
    EXPECT_EQ(take.positions.rows(), 3 * e.markers);
    EXPECT_NEAR(take.rate, e.rate, 1e-3);
    EXPECT_EQ(take.first_frame, e.first_frame);
    if (e.missing >= 0) {
      EXPECT_EQ(missingSamples(take), e.missing);
    }
    // Present samples are finite; labels are non-empty and unique.
    EXPECT_TRUE((take.positions.array().isNaN() || take.positions.array().isFinite()).all());
    std::vector<std::string> sorted = take.labels;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    for (const std::string& label : take.labels)
      EXPECT_FALSE(label.empty());
  }
}

TEST(C3dReader, MissingFileIsAnError) {
  Take take;
  const engine::Status status = engine::readC3d("/nonexistent/folder/take.c3d", take);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.file, "/nonexistent/folder/take.c3d");
  EXPECT_NE(status.message.find("no such file"), std::string::npos) << status.message;
}

} // namespace
