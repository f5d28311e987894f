// writeC3d: exact round trips for every processor type and storage, long takes (> 65535 frames, > 255 labels),
// real files written back, and the values C3D cannot hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/io/c3d_reader.h"
#include "engine/io/c3d_writer.h"
#include "shared_data.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::C3dProcessor;
using engine::C3dWriteOptions;
using engine::Take;
using take_test::TempDir;

struct Format {
  C3dProcessor processor;
  bool float_storage;
};

std::string formatName(const Format& f) {
  return std::string(engine::c3dProcessorName(f.processor)) + (f.float_storage ? " float" : " int16");
}

class C3dRoundTrip : public ::testing::TestWithParam<Format> {};

// read(write(take)) == take: bit for bit with float storage, within scale/2 with int16; missing stays missing.
TEST_P(C3dRoundTrip, GeneratedTakeWithMissingSamples) {
  const Format format = GetParam();
  SCOPED_TRACE(formatName(format));
  TempDir dir;
  Take take = take_test::syntheticTake(12, 300, 120.0, 705);
  ASSERT_GT(take_test::missingSamples(take), 0);
  C3dWriteOptions options;
  options.processor = format.processor;
  options.float_storage = format.float_storage;
  options.int_scale = 0.05f;
  const fs::path path = dir / "take.c3d";
  const engine::Status written = engine::writeC3d(path, take, options);
  ASSERT_TRUE(written.ok()) << written.text();
  EXPECT_EQ(fs::file_size(path) % 512, 0u); // whole blocks

  Take back;
  engine::C3dReadInfo info;
  const engine::Status read = engine::readC3d(path, back, &info);
  ASSERT_TRUE(read.ok()) << read.text();
  EXPECT_TRUE(info.warnings.empty()) << info.warnings.front();
  EXPECT_EQ(info.processor, format.processor);
  EXPECT_EQ(info.float_storage, format.float_storage);
  EXPECT_EQ(info.units, "mm");
  EXPECT_EQ(back.labels, take.labels);
  EXPECT_EQ(back.rate, take.rate);
  EXPECT_EQ(back.first_frame, 705);
  ASSERT_EQ(back.frameCount(), take.frameCount());
  ASSERT_EQ(back.markerCount(), take.markerCount());
  if (format.float_storage) {
    EXPECT_TRUE(take_test::sameBits(take, back));
    return;
  }
  EXPECT_FLOAT_EQ(info.scale, 0.05f);
  for (int f = 0; f < take.frameCount(); ++f) {
    for (int m = 0; m < take.markerCount(); ++m) {
      ASSERT_EQ(back.present(f, m), take.present(f, m)) << "marker " << m << " frame " << f;
      if (!take.present(f, m)) continue;
      for (int k = 0; k < 3; ++k) {
        const float expected = take.positions(3 * m + k, f);
        ASSERT_LE(std::abs(back.positions(3 * m + k, f) - expected), 0.025f + 1e-6f * std::abs(expected))
            << "marker " << m << " frame " << f;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, C3dRoundTrip,
                         ::testing::Values(Format{C3dProcessor::kIntel, true}, Format{C3dProcessor::kIntel, false},
                                           Format{C3dProcessor::kDec, true}, Format{C3dProcessor::kDec, false},
                                           Format{C3dProcessor::kMips, true}, Format{C3dProcessor::kMips, false}),
                         [](const ::testing::TestParamInfo<Format>& param_info) {
                           std::string name = formatName(param_info.param);
                           name[name.find(' ')] = '_';
                           return name;
                         });

// [SECTION] Limits of the header

TEST(C3dWriter, MoreThan65535FramesUseTrialFields) {
  TempDir dir;
  for (int first : {3, 100000}) {
    SCOPED_TRACE(first);
    const int frames = first == 3 ? 70000 : 10;
    const Take take = take_test::syntheticTake(2, frames, 240.0, first);
    for (const C3dProcessor processor : {C3dProcessor::kIntel, C3dProcessor::kMips}) {
      const fs::path path = dir / "long.c3d";
      C3dWriteOptions options;
      options.processor = processor;
      ASSERT_TRUE(engine::writeC3d(path, take, options).ok());
      Take back;
      const engine::Status status = engine::readC3d(path, back);
      ASSERT_TRUE(status.ok()) << status.text();
      EXPECT_EQ(back.frameCount(), frames);
      EXPECT_EQ(back.first_frame, first);
      EXPECT_TRUE(take_test::sameBits(take, back));
    }
  }
}

// Without TRIAL fields a reader must take the count of a long take from POINT:FRAMES, stored as a float when it
// exceeds 32767 (the header's last frame is 65535).
TEST(C3dWriter, LongTakeWithoutTrialFieldsUsesPointFrames) {
  TempDir dir;
  const Take take = take_test::syntheticTake(1, 70000, 100.0, 1);
  const fs::path path = dir / "long.c3d";
  ASSERT_TRUE(engine::writeC3d(path, take).ok());
  std::vector<unsigned char> bytes = take_test::readBytes(path);
  const std::string group = "TRIAL";
  auto it = std::search(bytes.begin(), bytes.begin() + 4096, group.begin(), group.end());
  ASSERT_NE(it, bytes.begin() + 4096);
  *it = 'X'; // the group is now XRIAL: no TRIAL parameters
  take_test::writeBytes(path, bytes);
  Take back;
  const engine::Status status = engine::readC3d(path, back);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(back.frameCount(), 70000);
  EXPECT_TRUE(take_test::sameBits(take, back));
}

TEST(C3dWriter, ZeroMarkerTakeRoundTrips) {
  TempDir dir;
  Take take;
  take.rate = 50.0;
  take.first_frame = 1;
  take.positions.resize(0, 25);
  ASSERT_TRUE(engine::writeC3d(dir / "none.c3d", take).ok());
  Take back;
  const engine::Status status = engine::readC3d(dir / "none.c3d", back);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(back.markerCount(), 0);
  EXPECT_EQ(back.frameCount(), 25);
  EXPECT_EQ(back.rate, 50.0);
}

TEST(C3dWriter, MoreThan255LabelsSpanLabels2) {
  TempDir dir;
  const Take take = take_test::syntheticTake(300, 4);
  const fs::path path = dir / "many.c3d";
  ASSERT_TRUE(engine::writeC3d(path, take).ok());
  Take back;
  ASSERT_TRUE(engine::readC3d(path, back).ok());
  EXPECT_EQ(back.labels, take.labels);
  EXPECT_TRUE(take_test::sameBits(take, back));
}

TEST(C3dWriter, PartlyNaNSampleIsWrittenAsMissing) {
  TempDir dir;
  Take take = take_test::syntheticTake(3, 5);
  take.positions(3 * 2 + 1, 4) = engine::Take::kMissing; // only y of marker 2, frame 4
  ASSERT_TRUE(take.present(4, 2));
  ASSERT_TRUE(engine::writeC3d(dir / "t.c3d", take).ok());
  Take back;
  ASSERT_TRUE(engine::readC3d(dir / "t.c3d", back).ok());
  EXPECT_FALSE(back.present(4, 2));
  EXPECT_TRUE(back.position(4, 2).array().isNaN().all());
}

// [SECTION] Real files written back

TEST(C3dWriter, RealFilesRoundTrip) {
  const fs::path vicon = test_support::sharedData("ezc3d-testfiles/Vicon.c3d");
  const fs::path eb015pi = test_support::sharedData("btk-c3d-samples/C3DSamples/c3d.org/sample01/Eb015pi.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(vicon);
  MOCAPBLEND_REQUIRE_SHARED_DATA(eb015pi);
  TempDir dir;
  for (const fs::path& source : {vicon, eb015pi}) {
    SCOPED_TRACE(source.filename().string());
    Take take;
    engine::C3dReadInfo info;
    ASSERT_TRUE(engine::readC3d(source, take, &info).ok());
    // Float storage keeps every float.
    const fs::path float_copy = dir / "float.c3d";
    ASSERT_TRUE(engine::writeC3d(float_copy, take).ok());
    Take back;
    ASSERT_TRUE(engine::readC3d(float_copy, back).ok());
    EXPECT_EQ(back.labels, take.labels);
    EXPECT_EQ(back.rate, take.rate);
    EXPECT_EQ(back.first_frame, take.first_frame);
    EXPECT_TRUE(take_test::sameBits(take, back));
    if (info.float_storage) continue;
    // An int16 file written back as int16 with its own scale gives the same counts, so the same floats.
    C3dWriteOptions options;
    options.processor = C3dProcessor::kDec;
    options.float_storage = false;
    options.int_scale = info.scale;
    const fs::path int_copy = dir / "int.c3d";
    ASSERT_TRUE(engine::writeC3d(int_copy, take, options).ok());
    ASSERT_TRUE(engine::readC3d(int_copy, back).ok());
    EXPECT_TRUE(take_test::sameBits(take, back));
  }
}

// [SECTION] Values C3D cannot hold

TEST(C3dWriter, RejectsWhatCannotBeStored) {
  TempDir dir;
  const fs::path path = dir / "bad.c3d";
  auto expectError = [&](const Take& take, const C3dWriteOptions& options, const std::string& part) {
    const engine::Status status = engine::writeC3d(path, take, options);
    EXPECT_FALSE(status.ok()) << part;
    EXPECT_EQ(status.file, path.string());
    EXPECT_NE(status.message.find(part), std::string::npos) << status.message;
    EXPECT_FALSE(fs::exists(path)) << "a failed write must leave no file";
  };
  const Take good = take_test::syntheticTake(3, 20);
  C3dWriteOptions int16;
  int16.float_storage = false;
  int16.int_scale = 0.1f; // +-3276.7 mm
  Take wide = good;
  wide.positions(3 * 2 + 2, 7) = 5000.0f;
  expectError(wide, int16, "marker 'Marker_2' (index 2) frame 7: z = 5000 mm does not fit int16 storage");
  int16.int_scale = 0.0f;
  expectError(good, int16, "int16 storage needs a positive scale");
  Take huge = good;
  huge.positions(3, 1) = 1e38f; // marker 1, frame 1 (frame 0 of marker 0 is missing)
  C3dWriteOptions dec;
  dec.processor = C3dProcessor::kDec;
  expectError(huge, dec, "cannot be stored as a DEC float");
  Take infinite = good;
  infinite.positions(1, 3) = std::numeric_limits<float>::infinity();
  expectError(infinite, {}, "frame 3: y = inf mm cannot be stored");
  Take long_label = good;
  long_label.labels[1] = std::string(300, 'a');
  expectError(long_label, {}, "marker 1 label is 300 bytes");
  Take no_rate = good;
  no_rate.rate = 0.0;
  expectError(no_rate, {}, "rate 0 Hz is not a positive finite number");
  Take empty = good;
  empty.positions.resize(9, 0);
  expectError(empty, {}, "the take has no frames");
  Take mismatched = good;
  mismatched.labels.pop_back();
  expectError(mismatched, {}, "2 labels but 9 position rows");
  Take negative = good;
  negative.first_frame = -4;
  expectError(negative, {}, "first frame is -4");
}

TEST(C3dWriter, FailedWriteKeepsTheOldFile) {
  TempDir dir;
  const fs::path path = dir / "keep.c3d";
  const Take good = take_test::syntheticTake(3, 20);
  ASSERT_TRUE(engine::writeC3d(path, good).ok());
  const std::vector<unsigned char> before = take_test::readBytes(path);
  Take bad = good;
  bad.rate = -1.0;
  EXPECT_FALSE(engine::writeC3d(path, bad).ok());
  EXPECT_EQ(take_test::readBytes(path), before);
  EXPECT_FALSE(engine::writeC3d(dir / "no_such_folder" / "x.c3d", good).ok());
}

} // namespace
