// readC3d on real files that were truncated or garbled in a temporary folder: each case gives a clear error that
// names the file and the place, or reads sensibly; random corruption never crashes (run under -DASAN=ON too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/io/c3d_reader.h"
#include "shared_data.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::Take;
using take_test::readBytes;
using take_test::TempDir;
using take_test::writeBytes;

// Eb015pr.c3d: Intel float, parameter section at byte 512, data at block 11 (byte 5120), 26 points + 64 analog
// words per frame = 672 bytes, 450 frames.
constexpr size_t kDataStart = 5120;
constexpr size_t kFrameBytes = 672;

fs::path eb015(const char* name) {
  return test_support::sharedData("btk-c3d-samples/C3DSamples/c3d.org/sample01") / name;
}

class C3dMalformed : public ::testing::Test {
protected:
  void SetUp() override {
    source_ = eb015("Eb015pr.c3d");
    if (!fs::exists(source_)) {
      if (test_support::sharedDataRequired()) FAIL() << "shared data missing: " << source_;
      GTEST_SKIP() << "shared data not found: " << source_;
    }
    original_ = readBytes(source_);
    ASSERT_EQ(original_.size(), 307712u);
  }
  // Writes `bytes` to a temporary file and reads it; `status_` and `take_` hold the result.
  void read(const std::vector<unsigned char>& bytes) {
    path_ = dir_ / "garbled.c3d";
    writeBytes(path_, bytes);
    take_ = Take();
    info_ = engine::C3dReadInfo();
    status_ = engine::readC3d(path_, take_, &info_);
  }
  std::vector<unsigned char> prefix(size_t size) const {
    return std::vector<unsigned char>(original_.begin(), original_.begin() + static_cast<long>(size));
  }
  void expectError(const std::string& part) const {
    EXPECT_FALSE(status_.ok());
    EXPECT_EQ(status_.file, path_.string());
    EXPECT_NE(status_.message.find(part), std::string::npos) << status_.message;
  }

  TempDir dir_;
  fs::path source_;
  fs::path path_;
  std::vector<unsigned char> original_;
  Take take_;
  engine::C3dReadInfo info_;
  engine::Status status_;
};

// [SECTION] Truncation

TEST_F(C3dMalformed, TruncatedHeader) {
  read(prefix(100));
  expectError("100 bytes, shorter than the 512-byte C3D header");
}

TEST_F(C3dMalformed, TruncatedParameterSection) {
  read(prefix(1000));
  expectError("truncated: it ends at byte 1000, before the data section that starts at byte 5120");
}

TEST_F(C3dMalformed, TruncatedInsideAFrameIsAnError) {
  read(prefix(kDataStart + 100 * kFrameBytes + 300));
  expectError("the data section is truncated");
  EXPECT_NE(status_.message.find("inside frame 101 of 450"), std::string::npos) << status_.message;
  EXPECT_NE(status_.message.find("672 bytes"), std::string::npos) << status_.message;
}

// A data block that stops on a frame boundary is what ezc3d's Optotrak.c3d looks like: the frames present are
// read, with a warning (decision shared with OptotrakReadsThe29FramesPresent).
TEST_F(C3dMalformed, TruncatedOnAFrameBoundaryReadsTheFramesPresent) {
  read(prefix(kDataStart + 100 * kFrameBytes));
  ASSERT_TRUE(status_.ok()) << status_.text();
  EXPECT_EQ(take_.frameCount(), 100);
  EXPECT_EQ(info_.declared_frames, 450);
  ASSERT_FALSE(info_.warnings.empty());
  Take full;
  ASSERT_TRUE(engine::readC3d(source_, full).ok());
  Take expected = full;
  expected.positions = full.positions.leftCols(100).eval();
  EXPECT_TRUE(take_test::sameBits(expected, take_));
}

TEST_F(C3dMalformed, ZeroPaddingAfterTheLastFrameIsNotACutFrame) {
  std::vector<unsigned char> bytes = prefix(kDataStart + 100 * kFrameBytes);
  bytes.resize(bytes.size() + 200, 0);
  read(bytes);
  ASSERT_TRUE(status_.ok()) << status_.text();
  EXPECT_EQ(take_.frameCount(), 100);
}

TEST_F(C3dMalformed, EmptyDataSection) {
  read(prefix(kDataStart));
  expectError("the data section at byte 5120 is empty, but the header declares 450 frames");
}

// [SECTION] Garbled bytes

TEST_F(C3dMalformed, WrongKeyByte) {
  std::vector<unsigned char> bytes = original_;
  bytes[1] = 0x41;
  read(bytes);
  expectError("not a C3D file: header byte 1 is 0x41, expected 0x50");
}

TEST_F(C3dMalformed, ParameterBlockZeroOrOne) {
  std::vector<unsigned char> bytes = original_;
  bytes[0] = 0;
  read(bytes);
  expectError("parameter section starts at block 0");
  bytes[0] = 1;
  read(bytes);
  expectError("parameter section starts at block 1");
}

TEST_F(C3dMalformed, ParameterBlockPastTheEnd) {
  std::vector<unsigned char> bytes = prefix(20000);
  bytes[0] = 200; // byte 101888
  read(bytes);
  expectError("parameter section at byte 101888 (block 200), past the end of the 20000-byte file");
}

TEST_F(C3dMalformed, UnknownProcessorType) {
  std::vector<unsigned char> bytes = original_;
  bytes[512 + 3] = 7;
  read(bytes);
  expectError("unknown processor type 7 at byte 515 (expected 84 Intel, 85 DEC or 86 MIPS)");
}

TEST_F(C3dMalformed, DataStartPastTheEnd) {
  std::vector<unsigned char> bytes = original_;
  bytes[16] = 0xFF; // header word 9 (Intel): data start block 0x7FFF
  bytes[17] = 0x7F;
  read(bytes);
  expectError("before the data section that starts at byte 16776192 (block 32767)");
}

TEST_F(C3dMalformed, LastFrameBeforeFirstFrame) {
  std::vector<unsigned char> bytes = original_;
  bytes[6] = 10; // word 4: first frame 10
  bytes[7] = 0;
  bytes[8] = 5; // word 5: last frame 5
  bytes[9] = 0;
  read(bytes);
  expectError("last frame 5 comes before its first frame 10");
}

TEST_F(C3dMalformed, NoScaleAnywhere) {
  std::vector<unsigned char> bytes = original_;
  std::fill(bytes.begin() + 12, bytes.begin() + 16, 0); // header scale
  // POINT:SCALE is entry [name length -5 (locked)][group id 1]"SCALE"[offset][type 4][0 dims][float].
  const unsigned char pattern[] = {0xFB, 1, 'S', 'C', 'A', 'L', 'E'};
  auto it = std::search(bytes.begin() + 512, bytes.begin() + kDataStart, std::begin(pattern), std::end(pattern));
  ASSERT_NE(it, bytes.begin() + kDataStart);
  ASSERT_EQ(*(it + 9), 4);  // float
  ASSERT_EQ(*(it + 10), 0); // scalar
  std::fill(it + 11, it + 15, 0);
  read(bytes);
  expectError("no point scale: the header scale (words 7-8) is 0 and POINT:SCALE is 0");
}

// The header's point count is garbled; POINT:USED and the data block size still agree, so the parameters win
// (decision: the layout whose size matches the data block), with a warning.
TEST_F(C3dMalformed, GarbledHeaderPointCountFallsBackToTheParameters) {
  std::vector<unsigned char> bytes = original_;
  bytes[2] = 0x60; // word 2: 60000 points
  bytes[3] = 0xEA;
  read(bytes);
  ASSERT_TRUE(status_.ok()) << status_.text();
  EXPECT_EQ(take_.markerCount(), 26);
  EXPECT_EQ(take_.frameCount(), 450);
  EXPECT_TRUE(std::any_of(info_.warnings.begin(), info_.warnings.end(),
                          [](const std::string& w) { return w.find("60000 points") != std::string::npos; }));
}

// [SECTION] Random corruption never crashes

void expectSane(const engine::Status& status, const Take& take, const fs::path& path, uintmax_t size) {
  if (!status.ok()) {
    ASSERT_EQ(status.file, path.string());
    ASSERT_FALSE(status.message.empty());
    return;
  }
  ASSERT_EQ(take.positions.rows(), 3 * take.markerCount());
  ASSERT_GT(take.rate, 0.0);
  // Every frame read comes from the file: at least 8 bytes (one int16 point) per frame when there are points.
  if (take.markerCount() > 0) {
    ASSERT_LE(uintmax_t(take.frameCount()) * 8u * take.markerCount(), size);
  }
  for (const std::string& label : take.labels)
    ASSERT_FALSE(label.empty());
}

TEST_F(C3dMalformed, RandomCorruptionOfHeaderAndParametersNeverCrashes) {
  std::mt19937 rng(20240607);
  int errors = 0;
  for (const char* name : {"Eb015pr.c3d", "Eb015si.c3d", "Eb015vr.c3d"}) {
    const std::vector<unsigned char> source = readBytes(eb015(name));
    ASSERT_FALSE(source.empty());
    for (int trial = 0; trial < 700; ++trial) {
      std::vector<unsigned char> bytes = source;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int i = 0; i < flips; ++i) {
        // Mostly the header and the parameter section, where the structure lives.
        const size_t at = rng() % 4 == 0 ? rng() % bytes.size() : rng() % kDataStart;
        bytes[at] = static_cast<unsigned char>(rng());
      }
      if (rng() % 5 == 0) bytes.resize(rng() % bytes.size());
      read(bytes);
      expectSane(status_, take_, path_, bytes.size());
      errors += status_.ok() ? 0 : 1;
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(errors, 0); // the corruption does break files; all of them failed cleanly
}

} // namespace
