// readTrc / writeTrc: the BTK TRC samples and the AnimFace takes (oracles from the READMEs), round trips,
// truncated and garbled files, and a cross-check against the same data stored as C3D.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "animface_markers.h"
#include "engine/io/c3d_reader.h"
#include "engine/io/trc_reader.h"
#include "engine/io/trc_writer.h"
#include "shared_data.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::Take;
using take_test::missingSamples;
using take_test::TempDir;

fs::path trcSample(const std::string& name) {
  return test_support::sharedData("btk-c3d-samples/TRCSamples") / name;
}

Take readOk(const fs::path& path) {
  Take take;
  const engine::Status status = engine::readTrc(path, take);
  EXPECT_TRUE(status.ok()) << status.text();
  return take;
}

// [SECTION] BTK samples (btk-c3d-samples/README.md, "TRC" bullet)

// Gait.trc declares NumMarkers = 66 but names 33 and has data in columns up to marker 105. The README counts
// 14749 empty of 23534 marker samples, counting only the marker slots a row's text reaches (269 rows drop their
// trailing fields): 23534 - 14749 = 8785 samples are present. Decision: NumMarkers is the marker count (unnamed
// markers become uname*34..uname*66, fields past marker 66 are ignored), so the take has 66 x 487 samples of
// which 8785 are present.
TEST(TrcReader, GaitDropsTrailingFieldsAndKeepsNumMarkers) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("Gait.trc"));
  const Take take = readOk(trcSample("Gait.trc"));
  EXPECT_EQ(take.markerCount(), 66);
  EXPECT_EQ(take.frameCount(), 487);
  EXPECT_EQ(take.rate, 100.0);
  EXPECT_EQ(take.first_frame, 1);
  EXPECT_EQ(int64_t(66) * 487 - missingSamples(take), 23534 - 14749);
  EXPECT_EQ(take.labels[0], "R.Shoulder");
  EXPECT_EQ(take.labels[32], "PX");
  EXPECT_EQ(take.labels[33], "uname*34");
  EXPECT_EQ(take.labels[65], "uname*66");
}

TEST(TrcReader, KneeTrimsMarkerNames) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("Knee.trc"));
  const Take take = readOk(trcSample("Knee.trc"));
  EXPECT_EQ(take.markerCount(), 71);
  EXPECT_EQ(take.frameCount(), 200);
  EXPECT_EQ(take.rate, 200.0);
  EXPECT_EQ(missingSamples(take), 3462);          // of 14200
  EXPECT_EQ(take.labels[3], "genou1_NewMarker3"); // " genou1_NewMarker3 " in the file
  for (const std::string& label : take.labels) {
    EXPECT_NE(label.front(), ' ');
    EXPECT_NE(label.back(), ' ');
  }
}

TEST(TrcReader, Res16bitsHasFiveGaps) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("Res16bits.trc"));
  const Take take = readOk(trcSample("Res16bits.trc"));
  EXPECT_EQ(take.markerCount(), 44);
  EXPECT_EQ(take.frameCount(), 100);
  EXPECT_EQ(missingSamples(take), 5); // of 4400
  for (int f = 0; f < take.frameCount(); ++f)
    for (int m = 0; m < take.markerCount(); ++m)
      if (!take.present(f, m)) {
        EXPECT_TRUE(take.position(f, m).array().isNaN().all());
      }
}

TEST(TrcReader, MotekFilesWithTrailingTabsRead30Hz) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("MOTEK"));
  for (const auto& [name, frames] :
       {std::pair<const char*, int>{"MOTEK/T.trc", 89}, {"MOTEK/ballet_reduced.trc", 100}}) {
    SCOPED_TRACE(name);
    const Take take = readOk(trcSample(name));
    EXPECT_EQ(take.rate, 30.0);
    EXPECT_EQ(take.markerCount(), 41);
    EXPECT_EQ(take.frameCount(), frames);
    EXPECT_EQ(take.labels[0], "RFHD");
    EXPECT_EQ(missingSamples(take), 0);
  }
}

// Decision: a TRC with NumMarkers = 0 is valid: a take with no markers (882 frames at 400 Hz), not an error.
TEST(TrcReader, ZeroMarkerFileReadsAsZeroMarkers) {
  const fs::path path = trcSample("10002-20130626160334-Unnamed.trc");
  MOCAPBLEND_REQUIRE_SHARED_DATA(path);
  const Take take = readOk(path);
  EXPECT_EQ(take.markerCount(), 0);
  EXPECT_EQ(take.frameCount(), 882);
  EXPECT_EQ(take.positions.rows(), 0);
  EXPECT_EQ(take.rate, 400.0);
}

TEST(TrcReader, EmptyAndTruncatedSamplesAreErrors) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("Empty.trc"));
  Take take;
  engine::Status status = engine::readTrc(trcSample("Empty.trc"), take);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.file, trcSample("Empty.trc").string());
  EXPECT_EQ(status.message, "the file is empty (0 bytes)");
  // Truncated.trc stops after the header names (line 2).
  status = engine::readTrc(trcSample("Truncated.trc"), take);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message.find("line 3: the file ends inside the header"), std::string::npos) << status.message;
}

TEST(TrcReader, OtherSamplesRead) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("Anto.trc"));
  for (const char* name : {"Anto.trc", "UpperLimbStatic.trc"}) {
    SCOPED_TRACE(name);
    const Take take = readOk(trcSample(name));
    EXPECT_EQ(take.markerCount(), 34);
    EXPECT_EQ(take.rate, 100.0);
    EXPECT_EQ(take.labels[0], "R.Poignee");
  }
}

// [SECTION] AnimFace facial takes (animface-facial-mocap/README.md)

TEST(TrcReader, AnimFaceTakesMatchTheReadme) {
  const fs::path folder = test_support::sharedData("animface-facial-mocap/trc");
  MOCAPBLEND_REQUIRE_SHARED_DATA(folder);
  const std::vector<std::string>& names = test_support::animFaceMarkers();
  struct Expected {
    const char* file;
    int frames;
    const char* moving_marker; // the marker with the largest displacement from frame 1
    double displacement_cm;
  };
  const Expected takes[] = {{"CheeksMoCap.trc", 1499, "Mouth_DownR", 2.21},
                            {"EyebrowsMoCap.trc", 902, "Leyebrow_Inside", 2.43},
                            {"JawMoCap.trc", 1590, "Mouth_Down", 3.42},
                            {"NoseMoCap.trc", 962, "Mouth_DownL", 1.88}};
  for (const Expected& e : takes) {
    SCOPED_TRACE(e.file);
    const Take take = readOk(folder / e.file);
    EXPECT_EQ(take.markerCount(), 41);
    EXPECT_EQ(take.frameCount(), e.frames);
    EXPECT_EQ(take.rate, 60.0);
    EXPECT_EQ(take.first_frame, 1);
    EXPECT_EQ(missingSamples(take), 0);
    EXPECT_EQ(take.labels, names);
    // Largest displacement from frame 1 over all markers and frames, in cm.
    double largest = 0.0;
    int largest_marker = -1;
    for (int m = 0; m < take.markerCount(); ++m)
      for (int f = 0; f < take.frameCount(); ++f) {
        const double d = (take.position(f, m) - take.position(0, m)).norm() / 10.0;
        if (d > largest) {
          largest = d;
          largest_marker = m;
        }
      }
    ASSERT_GE(largest_marker, 0);
    EXPECT_EQ(take.labels[largest_marker], e.moving_marker);
    EXPECT_NEAR(largest, e.displacement_cm, 0.005);
  }
}

// [SECTION] Round trips

TEST(TrcWriter, GeneratedTakeRoundTripsExactly) {
  TempDir dir;
  for (const double rate : {120.0, 59.94, 1000.0 / 3.0}) {
    SCOPED_TRACE(rate);
    const Take take = take_test::syntheticTake(9, 250, rate, 42);
    const fs::path path = dir / "take.trc";
    const engine::Status written = engine::writeTrc(path, take);
    ASSERT_TRUE(written.ok()) << written.text();
    const Take back = readOk(path);
    EXPECT_EQ(back.labels, take.labels);
    EXPECT_EQ(back.rate, take.rate); // printed as the shortest text that reads back exactly
    EXPECT_EQ(back.first_frame, 42);
    EXPECT_TRUE(take_test::sameBits(take, back));
  }
}

TEST(TrcWriter, WriterLayoutIsStandard) {
  TempDir dir;
  Take take = take_test::syntheticTake(2, 3, 60.0, 1);
  take.labels = {"A", "B"};
  ASSERT_TRUE(engine::writeTrc(dir / "small.trc", take).ok());
  const std::string text = take_test::readText(dir / "small.trc");
  EXPECT_EQ(
      text.rfind("PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
                 "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
                 "60\t60\t3\t2\tmm\t60\t1\t3\n"
                 "Frame#\tTime\tA\t\t\tB\n"
                 "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n1\t0\t",
                 0),
      0u)
      << text.substr(0, 300);
  // Frame 0 of marker 0 is missing in the synthetic take: three empty fields.
  EXPECT_NE(text.find("1\t0\t\t\t\t"), std::string::npos);
}

TEST(TrcWriter, RealFileRoundTrips) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(trcSample("Gait.trc"));
  TempDir dir;
  for (const char* name : {"Gait.trc", "Knee.trc"}) {
    SCOPED_TRACE(name);
    const Take take = readOk(trcSample(name));
    ASSERT_TRUE(engine::writeTrc(dir / "copy.trc", take).ok());
    const Take back = readOk(dir / "copy.trc");
    EXPECT_EQ(back.labels, take.labels);
    EXPECT_TRUE(take_test::sameBits(take, back));
  }
}

TEST(TrcWriter, RejectsLabelsTrcCannotHold) {
  TempDir dir;
  Take take = take_test::syntheticTake(2, 3);
  for (const std::string& bad : {std::string("a\tb"), std::string(" padded"), std::string()}) {
    take.labels[1] = bad;
    const engine::Status status = engine::writeTrc(dir / "bad.trc", take);
    EXPECT_FALSE(status.ok()) << bad;
    EXPECT_NE(status.message.find("marker 1"), std::string::npos) << status.message;
    EXPECT_FALSE(fs::exists(dir / "bad.trc"));
  }
}

// [SECTION] Truncated and garbled files

class TrcGarbled : public ::testing::Test {
protected:
  void SetUp() override {
    source_ = trcSample("Res16bits.trc");
    if (!fs::exists(source_)) {
      if (test_support::sharedDataRequired()) FAIL() << "shared data missing: " << source_;
      GTEST_SKIP() << "shared data not found: " << source_;
    }
    text_ = take_test::readText(source_);
  }
  engine::Status read(const std::string& text) {
    path_ = dir_ / "garbled.trc";
    take_test::writeText(path_, text);
    Take take;
    take.labels = {"untouched"};
    const engine::Status status = engine::readTrc(path_, take);
    if (!status.ok()) {
      EXPECT_EQ(take.labels, std::vector<std::string>{"untouched"});
      EXPECT_EQ(status.file, path_.string());
    }
    return status;
  }
  // `text_` with the first occurrence of `from` replaced by `to`.
  std::string replaced(const std::string& from, const std::string& to) const {
    std::string t = text_;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  }
  // The first `lines` lines of `text_`.
  std::string lines(int count) const {
    size_t at = 0;
    for (int i = 0; i < count; ++i)
      at = text_.find('\n', at) + 1;
    return text_.substr(0, at);
  }
  void expectError(const engine::Status& status, const std::string& part) const {
    EXPECT_FALSE(status.ok()) << part;
    EXPECT_NE(status.message.find(part), std::string::npos) << status.message;
  }

  TempDir dir_;
  fs::path source_;
  fs::path path_;
  std::string text_;
};

TEST_F(TrcGarbled, TruncatedRows) {
  // Res16bits.trc: 6 header lines (the 6th blank), then 100 rows; keep 60 rows.
  expectError(read(lines(66)), "the file ends after 60 data rows, but NumFrames is 100 (truncated file?)");
}

TEST_F(TrcGarbled, TruncatedHeader) {
  expectError(read(lines(4)), "the file ends after 0 data rows, but NumFrames is 100");
  expectError(read(lines(1)), "line 2: the file ends inside the header");
}

TEST_F(TrcGarbled, GarbledNumber) {
  // Row 1 (line 7): Frame# 1, Time 0.000, then R.TETE x = 221.49382 from column 9.
  expectError(read(replaced("221.49382", "22x.49382")),
              "line 7, column 9: marker 'R.TETE' x is '22x.49382', expected a number");
}

TEST_F(TrcGarbled, GarbledFrameNumber) {
  expectError(read(replaced("\n2\t0.010", "\nzz\t0.010")), "line 8, column 1: Frame# is 'zz', expected an integer");
}

TEST_F(TrcGarbled, GarbledHeaderValues) {
  expectError(read(replaced("\t44\tmm", "\t4a\tmm")), "line 3, column 25: NumMarkers is '4a', expected a count");
  expectError(read(replaced("      100\t44", "999999999\t44")), "NumFrames = 999999999 rows cannot fit in this");
  expectError(read(replaced("\t44\tmm", "\t100000000\tmm")), "(corrupt header)");
}

TEST_F(TrcGarbled, NotATrcFile) {
  expectError(read(replaced("PathFileType", "PathFileTypo")), "line 1: not a TRC file: expected 'PathFileType'");
  expectError(read(replaced("Frame#", "Frame?")), "line 4: expected 'Frame#'");
}

// [SECTION] Units and layout variants

TEST(TrcReader, UnitsAreConvertedToMillimetres) {
  TempDir dir;
  for (const auto& [units, factor] : {std::pair<const char*, float>{"m", 1000.0f}, {"cm", 10.0f}, {"mm", 1.0f}}) {
    SCOPED_TRACE(units);
    const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tu.trc\n"
                                         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
                                         "50\t50\t2\t1\t") +
                             units +
                             "\n"
                             "Frame#\tTime\tHead\n"
                             "\t\tX1\tY1\tZ1\n"
                             "\n"
                             "1\t0\t0.5\t-1.25\t2\n"
                             "2\t0.02\t\t\t\n";
    take_test::writeText(dir / "u.trc", text);
    const Take take = readOk(dir / "u.trc");
    ASSERT_EQ(take.frameCount(), 2);
    EXPECT_FLOAT_EQ(take.position(0, 0).x(), 0.5f * factor);
    EXPECT_FLOAT_EQ(take.position(0, 0).y(), -1.25f * factor);
    EXPECT_FLOAT_EQ(take.position(0, 0).z(), 2.0f * factor);
    EXPECT_FALSE(take.present(1, 0));
  }
}

TEST(TrcReader, RateFromTimeColumnWhenDataRateIsMissing) {
  TempDir dir;
  take_test::writeText(dir / "t.trc",
                       "PathFileType\t4\t(X/Y/Z)\tt.trc\r\n"
                       "NumFrames\tNumMarkers\r\n"
                       "3\t1\r\n"
                       "Frame#\tTime\tA\r\n"
                       "7\t0.000\t1\t2\t3\r\n" // no X1 Y1 Z1 line: data starts at line 5
                       "8\t0.004\t1\t2\t3\r\n"
                       "9\t0.008\t1\t2\t3\r\n");
  const Take take = readOk(dir / "t.trc");
  EXPECT_EQ(take.frameCount(), 3);
  EXPECT_EQ(take.first_frame, 7);
  EXPECT_NEAR(take.rate, 250.0, 1e-9);
}

// [SECTION] Cross-check with the C3D twin

// Res16bits.c3d and Res16bits.trc hold the same 44 markers x 100 frames (BTK reference files): the gaps agree and
// the coordinates agree within the TRC's 5 decimals. (Gait.trc is not Gait.c3d's data: 66 vs 33 markers and the
// coordinates differ from frame 160 on; Knee.trc has no C3D twin.)
TEST(TrcReader, AgreesWithTheC3dOfTheSameTake) {
  const fs::path c3d = test_support::sharedData("btk-c3d-samples/C3DSamples/others/Res16bits.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(c3d);
  Take from_c3d;
  ASSERT_TRUE(engine::readC3d(c3d, from_c3d).ok());
  const Take from_trc = readOk(trcSample("Res16bits.trc"));
  ASSERT_EQ(from_trc.markerCount(), from_c3d.markerCount());
  ASSERT_EQ(from_trc.frameCount(), from_c3d.frameCount());
  EXPECT_EQ(from_trc.rate, from_c3d.rate);
  for (int f = 0; f < from_c3d.frameCount(); ++f)
    for (int m = 0; m < from_c3d.markerCount(); ++m) {
      ASSERT_EQ(from_trc.present(f, m), from_c3d.present(f, m)) << "marker " << m << " frame " << f;
      if (from_c3d.present(f, m)) {
        ASSERT_LT((from_trc.position(f, m) - from_c3d.position(f, m)).cwiseAbs().maxCoeff(), 2e-4f)
            << from_c3d.labels[m] << " frame " << f;
      }
    }
}

} // namespace
