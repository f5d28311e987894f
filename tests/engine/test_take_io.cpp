// readTake / writeTake: dispatch on the extension (case-insensitive), round trips through every format, errors.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "engine/export/take_output.h"
#include "engine/io/c3d_reader.h"
#include "engine/io/take_io.h"
#include "shared_data.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::Take;
using take_test::TempDir;

TEST(TakeIo, WriteThenReadEveryFormat) {
  TempDir dir;
  const Take take = take_test::syntheticTake(5, 120, 90.0, 11);
  for (const char* name : {"take.c3d", "take.trc", "take.csv", "TAKE.C3D", "Take.Trc", "take.CSV"}) {
    SCOPED_TRACE(name);
    const engine::Status written = engine::writeTake(dir / name, take);
    ASSERT_TRUE(written.ok()) << written.text();
    Take back;
    const engine::Status read = engine::readTake(dir / name, back);
    ASSERT_TRUE(read.ok()) << read.text();
    EXPECT_EQ(back.labels, take.labels);
    EXPECT_EQ(back.rate, take.rate);
    // CSV numbers its rows from 0; C3D and TRC keep the take's own first frame number
    EXPECT_EQ(back.first_frame, engine::lowerExtension(dir / name) == ".csv" ? 0 : take.first_frame);
    EXPECT_TRUE(take_test::sameBits(take, back));
  }
}

TEST(TakeIo, C3dIsWrittenAsIntelFloat) {
  TempDir dir;
  ASSERT_TRUE(engine::writeTake(dir / "t.c3d", take_test::syntheticTake(2, 3)).ok());
  Take back;
  engine::C3dReadInfo info;
  ASSERT_TRUE(engine::readC3d(dir / "t.c3d", back, &info).ok());
  EXPECT_EQ(info.processor, engine::C3dProcessor::kIntel);
  EXPECT_TRUE(info.float_storage);
}

TEST(TakeIo, UnsupportedExtensionsAreErrors) {
  TempDir dir;
  const Take take = take_test::syntheticTake(2, 3);
  for (const char* name : {"take.bvh", "take", "take.c3d.bak"}) {
    SCOPED_TRACE(name);
    const engine::Status written = engine::writeTake(dir / name, take);
    EXPECT_FALSE(written.ok());
    EXPECT_EQ(written.file, (dir / name).string());
    EXPECT_NE(written.message.find("(expected .c3d, .trc or .csv)"), std::string::npos) << written.message;
    EXPECT_FALSE(fs::exists(dir / name));
    Take back;
    const engine::Status read = engine::readTake(dir / name, back);
    EXPECT_FALSE(read.ok());
    EXPECT_NE(read.message.find("(expected .c3d, .trc or .csv)"), std::string::npos) << read.message;
  }
  Take back;
  EXPECT_NE(engine::readTake(dir / "take.bvh", back).message.find("unsupported take file extension '.bvh'"),
            std::string::npos);
  EXPECT_NE(engine::readTake(dir / "take", back).message.find("no file extension"), std::string::npos);
}

TEST(TakeIo, ReadsTheRealSamplesByExtension) {
  const fs::path c3d = test_support::sharedData("btk-c3d-samples/C3DSamples/others/Res16bits.c3d");
  const fs::path trc = test_support::sharedData("btk-c3d-samples/TRCSamples/Res16bits.trc");
  MOCAPBLEND_REQUIRE_SHARED_DATA(c3d);
  MOCAPBLEND_REQUIRE_SHARED_DATA(trc);
  Take from_c3d;
  Take from_trc;
  ASSERT_TRUE(engine::readTake(c3d, from_c3d).ok());
  ASSERT_TRUE(engine::readTake(trc, from_trc).ok());
  EXPECT_EQ(from_c3d.markerCount(), 44);
  EXPECT_EQ(from_trc.markerCount(), 44);
  // ".C3D" upper case (c3d.org sample10)
  Take upper;
  const engine::Status status =
      engine::readTake(test_support::sharedData("btk-c3d-samples/C3DSamples/c3d.org/sample10/TYPE-2.C3D"), upper);
  EXPECT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(upper.markerCount(), 13);
}

// Long takes round trip bit for bit. 10000 frames of 85 markers is 2.8 minutes at 60 Hz; an hour at 120 Hz is 43
// times more. The read time is printed, not asserted (the ctest timeout catches a pathological reader).
TEST(TakeIo, LongTakesReadWithoutPathologicalCost) {
  TempDir dir;
  const Take take = take_test::syntheticTake(85, 10000, 60.0, 1);
  for (const char* name : {"long.c3d", "long.trc", "long.csv"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(engine::writeTake(dir / name, take).ok());
    Take back;
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(engine::readTake(dir / name, back).ok());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(take_test::sameBits(take, back));
    // no assertion on the time (unit tests stay free of timing, sanitizer builds and loaded machines vary); the
    // printed figure is for the report: ~0.1 s for C3D and ~1 s for text on one loaded core
    std::printf("[          ] %s: 850000 samples read in %.3f s\n", name, seconds);
  }
}

TEST(TakeIo, MissingFileNamesThePath) {
  Take take;
  for (const char* name : {"/no/such/dir/a.c3d", "/no/such/dir/a.trc", "/no/such/dir/a.csv"}) {
    const engine::Status status = engine::readTake(name, take);
    EXPECT_FALSE(status.ok());
    EXPECT_EQ(status.file, name);
    EXPECT_NE(status.message.find("no such file"), std::string::npos) << status.message;
  }
}

} // namespace
