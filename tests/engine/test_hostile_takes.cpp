// Hostile take, mask and mesh files, generated here as tiny byte strings: header counts that the file cannot
// hold, overflowing layouts, infinite coordinates, absurd rates, thousands of repeated labels, FIFOs, oversized
// PNG headers. Each is a clear error naming the file and the field or line, read with memory bounded by the file.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "engine/io/c3d_reader.h"
#include "engine/io/c3d_writer.h"
#include "engine/io/csv_take_reader.h"
#include "engine/io/mask_png_reader.h"
#include "engine/io/mask_png_writer.h"
#include "engine/io/obj_mesh_reader.h"
#include "engine/io/take_io.h"
#include "engine/io/trc_reader.h"
#include "engine/mask/mask_set.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::Take;
using take_test::TempDir;

void expectError(const engine::Status& status, const fs::path& file, const std::string& part) {
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.file, file.string());
  EXPECT_NE(status.message.find(part), std::string::npos) << status.message;
}

// [SECTION] TRC

std::string trcHeader(const std::string& frames, const std::string& markers, const std::string& names) {
  return "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
         "100\t100\t" +
         frames + "\t" + markers +
         "\tmm\n"
         "Frame#\tTime\t" +
         names +
         "\n"
         "\t\tX1\tY1\tZ1\n";
}

TEST(HostileTrc, NumMarkersThatOverflowsIsAnError) {
  TempDir dir;
  const fs::path file = dir / "t.trc";
  take_test::writeText(file, trcHeader("1", "6148914691236517206", "A") + "1\t0\t1\t2\t3\n"); // 3x overflows int64
  Take take;
  expectError(engine::readTrc(file, take), file, "NumMarkers = 6148914691236517206 markers cannot fit");
}

// NumFrames = 1 with 9000 markers per row in a 10 KB file: rows beyond NumFrames must not grow the take by
// 108 KB each (the reader used to reach gigabytes on an 11 KB file).
TEST(HostileTrc, RowsBeyondNumFramesAreBoundedByTheFile) {
  TempDir dir;
  const fs::path file = dir / "t.trc";
  std::string text = trcHeader("1", "9000", "A");
  for (int r = 0; r < 2500; ++r)
    text += std::to_string(r + 1) + "\t0\n";
  take_test::writeText(file, text);
  Take take;
  expectError(engine::readTrc(file, take), file, "corrupt NumMarkers or NumFrames");
}

TEST(HostileTrc, InfiniteCoordinateIsAnErrorAndNanIsMissing) {
  TempDir dir;
  const fs::path file = dir / "t.trc";
  for (const std::string bad : {"inf", "-inf", "1e39"}) {
    take_test::writeText(file, trcHeader("2", "1", "A") + "1\t0\t1\t2\t3\n2\t0.01\t1\t" + bad + "\t3\n");
    Take take;
    const engine::Status s = engine::readTrc(file, take);
    expectError(s, file, "line 7, column");
    EXPECT_NE(s.message.find("marker 'A' y is '" + bad + "'"), std::string::npos) << s.message;
  }
  take_test::writeText(file, trcHeader("2", "1", "A") + "1\t0\t1\t2\t3\n2\t0.01\t1\tnan\t3\n");
  Take take;
  ASSERT_TRUE(engine::readTrc(file, take).ok());
  EXPECT_TRUE(take.present(0, 0));
  EXPECT_FALSE(take.present(1, 0));
  EXPECT_TRUE(std::isnan(take.positions(0, 1))); // all three coordinates, not only y
}

TEST(HostileTrc, FrameNumberBeyondIntIsAnError) {
  TempDir dir;
  const fs::path file = dir / "t.trc";
  take_test::writeText(file, trcHeader("1", "1", "A") + "9999999999\t0\t1\t2\t3\n");
  Take take;
  expectError(engine::readTrc(file, take), file, "Frame# 9999999999 is out of range");
  take_test::writeText(file, trcHeader("1", "1", "A") + "18446744073709551615\t0\t1\t2\t3\n");
  expectError(engine::readTrc(file, take), file, "Frame# is '18446744073709551615', expected an integer");
}

TEST(HostileTrc, AbsurdRatesAreNotUsed) {
  TempDir dir;
  const fs::path file = dir / "t.trc";
  std::string text = trcHeader("1", "1", "A") + "1\t0\t1\t2\t3\n";
  text.replace(text.find("100\t100"), 7, "1e-320\t0");
  take_test::writeText(file, text);
  Take take;
  expectError(engine::readTrc(file, take), file, "no frame rate");
}

// [SECTION] CSV

TEST(HostileCsv, ZeroNegativeDenormalAndAbsurdRatesAreErrors) {
  TempDir dir;
  const fs::path file = dir / "t.csv";
  for (const std::string rate : {"0", "-120", "1e-320", "4e-310", "1e7", "inf", "nan"}) {
    SCOPED_TRACE(rate);
    take_test::writeText(file, "# rate=" + rate + "\nframe,time,A.x,A.y,A.z\n0,0,1,2,3\n1,0.01,1,2,3\n");
    Take take;
    expectError(engine::readTakeCsv(file, take), file, "line 1: '# rate=' is '" + rate + "'");
  }
  // a rate from the time column is checked too: two rows 1e-9 s apart are 1e9 frames per second
  take_test::writeText(file, "frame,time,A.x,A.y,A.z\n0,0,1,2,3\n1,1e-9,1,2,3\n");
  Take take;
  expectError(engine::readTakeCsv(file, take), file, "outside 0.001 to 1000000");
}

// 20,000 copies of one label: each repeat used to scan suffixes from _2 up (quadratic, 11-44 s).
TEST(HostileCsv, TwentyThousandRepeatedLabelsAreRenamedInLinearTime) {
  TempDir dir;
  const fs::path file = dir / "t.csv";
  constexpr int kMarkers = 20000;
  std::string header = "# rate=100\nframe,time";
  std::string row = "\n0,0";
  for (int m = 0; m < kMarkers; ++m) {
    header += ",A.x,A.y,A.z";
    row += ",1,2,3";
  }
  take_test::writeText(file, header + row + "\n");
  Take take;
  const engine::Status s = engine::readTakeCsv(file, take);
  ASSERT_TRUE(s.ok()) << s.text();
  ASSERT_EQ(take.markerCount(), kMarkers);
  EXPECT_EQ(take.labels[0], "A");
  EXPECT_EQ(take.labels[1], "A_2");
  EXPECT_EQ(take.labels[kMarkers - 1], "A_" + std::to_string(kMarkers));
}

TEST(HostileCsv, FrameNumberBeyondIntIsAnError) {
  TempDir dir;
  const fs::path file = dir / "t.csv";
  take_test::writeText(file, "# rate=100\nframe,time,A.x,A.y,A.z\n2147483648,0,1,2,3\n");
  Take take;
  expectError(engine::readTakeCsv(file, take), file, "frame 2147483648 is out of range");
}

TEST(HostileCsv, ControlCharactersInEchoedTextAreEscaped) {
  TempDir dir;
  const fs::path file = dir / "t.csv";
  take_test::writeText(file, "frame,time,A.x,\x1B[31m\xFF.y,A.z\n");
  Take take;
  const engine::Status s = engine::readTakeCsv(file, take);
  expectError(s, file, "expected 'A.y', found '\\x1B[31m\\xFF.y'");
  EXPECT_EQ(s.message.find('\x1B'), std::string::npos);
}

// [SECTION] FIFOs and folders: refused without opening (opening a FIFO blocks until a writer comes)

TEST(HostileFiles, FifoAndFolderTakesAreRefusedWithoutBlocking) {
  TempDir dir;
  for (const char* name : {"take.trc", "take.csv", "take.c3d"}) {
    SCOPED_TRACE(name);
    const fs::path fifo = dir / (std::string("fifo_") + name);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    Take take;
    expectError(engine::readTake(fifo, take), fifo, "not a regular file");
    const fs::path folder = dir / (std::string("folder_") + name);
    fs::create_directories(folder);
    expectError(engine::readTake(folder, take), folder, "is a directory");
  }
  const fs::path obj = dir / "fifo.obj";
  ASSERT_EQ(::mkfifo(obj.c_str(), 0600), 0);
  engine::Mesh mesh;
  expectError(engine::readObjMesh(obj, mesh), obj, "not a regular file");
  const fs::path png = dir / "fifo.png";
  ASSERT_EQ(::mkfifo(png.c_str(), 0600), 0);
  engine::MaskPng mask;
  expectError(engine::readMaskPng(png, mask), png, "not a regular file");
}

// [SECTION] C3D, built byte by byte (Intel): a header, one parameter block, data from block 3

struct C3dBuilder {
  int points = 0;
  int header_analog_words = 0;
  int first = 1, last = 1;
  int analog_per_frame = 0;
  float rate = 100.0f;
  std::vector<unsigned char> parameters; // entries after the 4-byte section header
  std::vector<unsigned char> data;

  static void put16(std::vector<unsigned char>& b, size_t at, int v) {
    b[at] = static_cast<unsigned char>(v & 0xFF);
    b[at + 1] = static_cast<unsigned char>((v >> 8) & 0xFF);
  }
  static void putFloat(std::vector<unsigned char>& b, size_t at, float v) { std::memcpy(&b[at], &v, 4); }
  void group(int id, const std::string& name) {
    parameters.push_back(static_cast<unsigned char>(name.size()));
    parameters.push_back(static_cast<unsigned char>(-id));
    parameters.insert(parameters.end(), name.begin(), name.end());
    parameters.insert(parameters.end(), {3, 0, 0}); // offset 3, empty description
  }
  void parameter(int group_id, const std::string& name, int type, const std::vector<unsigned char>& value) {
    parameters.push_back(static_cast<unsigned char>(name.size()));
    parameters.push_back(static_cast<unsigned char>(group_id));
    parameters.insert(parameters.end(), name.begin(), name.end());
    const int offset = 2 + 1 + 1 + static_cast<int>(value.size()) + 1;
    parameters.insert(parameters.end(), {static_cast<unsigned char>(offset), 0, static_cast<unsigned char>(type), 0});
    parameters.insert(parameters.end(), value.begin(), value.end());
    parameters.push_back(0);
  }
  void floatParameter(int group_id, const std::string& name, float v) {
    std::vector<unsigned char> bytes(4);
    putFloat(bytes, 0, v);
    parameter(group_id, name, 4, bytes);
  }
  void int16Parameter(int group_id, const std::string& name, int v) {
    std::vector<unsigned char> bytes(2);
    put16(bytes, 0, v);
    parameter(group_id, name, 2, bytes);
  }
  std::vector<unsigned char> bytes() const {
    std::vector<unsigned char> b(1024, 0);
    b[0] = 2;
    b[1] = 0x50;
    put16(b, 2, points);
    put16(b, 4, header_analog_words);
    put16(b, 6, first);
    put16(b, 8, last);
    putFloat(b, 12, -1.0f); // float storage
    put16(b, 16, 3);        // data from block 3
    put16(b, 18, analog_per_frame);
    putFloat(b, 20, rate);
    b[512 + 1] = 0x50;
    b[512 + 2] = 1;
    b[512 + 3] = 84; // Intel
    EXPECT_LE(parameters.size(), 508u);
    std::copy(parameters.begin(), parameters.end(), b.begin() + 516);
    b.insert(b.end(), data.begin(), data.end());
    return b;
  }
  // One point frame: x, y, z, residual.
  void addPoint(float x, float y, float z, float residual = 0.0f) {
    const size_t at = data.size();
    data.resize(at + 16);
    putFloat(data, at, x);
    putFloat(data, at + 4, y);
    putFloat(data, at + 8, z);
    putFloat(data, at + 12, residual);
  }
};

TEST(HostileC3d, TheBuilderMakesAReadableFile) {
  TempDir dir;
  C3dBuilder c3d;
  c3d.points = 1;
  c3d.first = 1;
  c3d.last = 2;
  c3d.addPoint(1, 2, 3);
  c3d.addPoint(4, 5, 6);
  const fs::path file = dir / "t.c3d";
  take_test::writeBytes(file, c3d.bytes());
  Take take;
  const engine::Status s = engine::readC3d(file, take);
  ASSERT_TRUE(s.ok()) << s.text();
  EXPECT_EQ(take.frameCount(), 2);
  EXPECT_EQ(take.positions(2, 1), 6.0f);
}

// Zero points and zero analog words: a frame takes no bytes, so the data section bounded nothing and a 1 KB file
// was a 2e9-frame take (convert wrote until the disk was full).
TEST(HostileC3d, ZeroPointsWithBillionsOfFramesIsAnError) {
  TempDir dir;
  C3dBuilder c3d;
  c3d.last = 65535; // the count is in POINT:FRAMES
  c3d.group(1, "POINT");
  c3d.floatParameter(1, "FRAMES", 2.0e9f);
  c3d.parameters[c3d.parameters.size() - 9] = 0; // last entry: offset 0
  const fs::path file = dir / "t.c3d";
  take_test::writeBytes(file, c3d.bytes());
  Take take;
  expectError(engine::readC3d(file, take), file, "POINT:FRAMES declares 2000000000 frames of 0 points");
}

// 32767 analog channels x 65535 samples per frame x 2e9 frames: the layout size overflowed int64.
TEST(HostileC3d, LayoutThatOverflowsInt64IsAnError) {
  TempDir dir;
  C3dBuilder c3d;
  c3d.points = 1;
  c3d.last = 65535;
  c3d.analog_per_frame = 65535;
  c3d.group(1, "POINT");
  c3d.floatParameter(1, "FRAMES", 2.0e9f);
  c3d.group(2, "ANALOG");
  c3d.int16Parameter(2, "USED", 32767); // x 65535 samples x 4 bytes x 2e9 frames > 2^63
  c3d.parameters[c3d.parameters.size() - 7] = 0;
  c3d.addPoint(1, 2, 3);
  const fs::path file = dir / "t.c3d";
  take_test::writeBytes(file, c3d.bytes());
  Take take;
  engine::Status s;
  EXPECT_NO_THROW(s = engine::readC3d(file, take));
  expectError(s, file, "POINT:FRAMES declares 2000000000 frames");
  EXPECT_NE(s.message.find("corrupt frame count or layout"), std::string::npos) << s.message;
}

TEST(HostileC3d, BillionsOfFramesInAOneKilobyteFileIsAnError) {
  TempDir dir;
  C3dBuilder c3d;
  c3d.points = 1;
  c3d.last = 65535;
  c3d.group(1, "POINT");
  c3d.floatParameter(1, "FRAMES", 2.0e9f);
  c3d.parameters[c3d.parameters.size() - 9] = 0;
  c3d.addPoint(1, 2, 3);
  const fs::path file = dir / "t.c3d";
  take_test::writeBytes(file, c3d.bytes());
  Take take;
  expectError(engine::readC3d(file, take), file, "POINT:FRAMES declares 2000000000 frames of 16 bytes");
}

TEST(HostileC3d, InfiniteCoordinateIsAnErrorAndNanIsMissing) {
  TempDir dir;
  const fs::path file = dir / "t.c3d";
  const float inf = std::numeric_limits<float>::infinity();
  C3dBuilder c3d;
  c3d.points = 1;
  c3d.last = 2;
  c3d.addPoint(1, 2, 3);
  c3d.addPoint(1, -inf, 3);
  take_test::writeBytes(file, c3d.bytes());
  Take take;
  expectError(engine::readC3d(file, take), file, "point 1 ('uname*1') of frame 2 (byte 1040) has an infinite");
  C3dBuilder nan;
  nan.points = 1;
  nan.last = 1;
  nan.addPoint(1, std::numeric_limits<float>::quiet_NaN(), 3);
  take_test::writeBytes(file, nan.bytes());
  const engine::Status s = engine::readC3d(file, take);
  ASSERT_TRUE(s.ok()) << s.text();
  EXPECT_FALSE(take.present(0, 0)); // x is NaN too: the sample is missing, not half there
}

TEST(HostileC3d, AbsurdRateIsAnError) {
  TempDir dir;
  const fs::path file = dir / "t.c3d";
  for (const float rate : {0.0f, -100.0f, 1e-40f, 1e7f}) {
    C3dBuilder c3d;
    c3d.points = 1;
    c3d.rate = rate;
    c3d.addPoint(1, 2, 3);
    take_test::writeBytes(file, c3d.bytes());
    Take take;
    expectError(engine::readC3d(file, take), file, "no frame rate");
  }
}

// [SECTION] Mask PNGs: the size is read from IHDR before any pixel is decoded

// A PNG signature and an IHDR chunk for a 16-bit grey image of `width` x `height`, then IEND: no pixel data.
std::vector<unsigned char> pngHeaderOnly(uint32_t width, uint32_t height) {
  std::vector<unsigned char> b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8)
      b.push_back(static_cast<unsigned char>(v >> shift));
  b.insert(b.end(), {16, 0, 0, 0, 0, 0, 0, 0, 0}); // depth 16, grey, no interlace, CRC (stb does not check it)
  b.insert(b.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82});
  return b;
}

TEST(HostileMaskPng, AbsurdSizeIsRefusedFromTheHeader) {
  TempDir dir;
  const fs::path file = dir / "huge.png";
  take_test::writeBytes(file, pngHeaderOnly(20000, 20000));
  engine::MaskPng png;
  expectError(engine::readMaskPng(file, png), file, "is 20000x20000 pixels; masks are at most 16384x16384");
  int width = 0, height = 0;
  expectError(engine::readMaskPngSize(file, width, height), file, "at most 16384x16384");
}

// The second mask's header says 20000x10000 (within the limit, 400 MB to decode): the mismatch with the first
// mask is reported from the header, before decoding (which here would fail on the missing pixel data instead).
TEST(HostileMaskPng, SizeMismatchIsReportedBeforeDecoding) {
  TempDir dir;
  engine::MaskImage image(4, 4, 1, 1.0f);
  const fs::path first = dir / "first.png";
  ASSERT_TRUE(engine::writeMaskPng16(first, image, 0).ok());
  const fs::path second = dir / "second.png";
  take_test::writeBytes(second, pngHeaderOnly(20000, 10000));
  int width = 0, height = 0;
  ASSERT_TRUE(engine::readMaskPngSize(second, width, height).ok());
  EXPECT_EQ(width, 20000);
  EXPECT_EQ(height, 10000);
  engine::MaskSet set;
  const engine::Status s = engine::loadMaskSet({{"a", first}, {"b", second}}, set);
  expectError(s, second, "is 20000x10000, but");
}

// A chunk with a big-endian length, a type and a zero CRC (stb_image does not check CRCs).
void appendChunk(std::vector<unsigned char>& png, const char* type, uint32_t length,
                 const std::vector<unsigned char>& data) {
  for (int shift = 24; shift >= 0; shift -= 8)
    png.push_back(static_cast<unsigned char>(length >> shift));
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  png.insert(png.end(), {0, 0, 0, 0});
}

// pngHeaderOnly's signature and IHDR, without its IEND.
std::vector<unsigned char> pngSignatureAndHeader(uint32_t width, uint32_t height) {
  std::vector<unsigned char> png = pngHeaderOnly(width, height);
  png.resize(png.size() - 12);
  return png;
}

// What the fuzzer found in CI: a small IDAT, then one that claims 1 GiB in a file of a few hundred bytes.
// stb_image doubled its IDAT buffer up to the claim and asked for 2 GiB before reading a byte of it.
TEST(HostileMaskPng, ChunkClaimingMoreBytesThanTheFileIsRefused) {
  TempDir dir;
  const fs::path file = dir / "claims.png";
  std::vector<unsigned char> png = pngSignatureAndHeader(4, 4);
  appendChunk(png, "IDAT", 8, {0x78, 0x9c, 0x63, 0x60, 0x00, 0x00, 0x00, 0x02});
  appendChunk(png, "IDAT", uint32_t(1) << 30, std::vector<unsigned char>(200, 0));
  take_test::writeBytes(file, png);
  engine::MaskPng mask;
  expectError(engine::readMaskPng(file, mask), file, "chunk 3 (IDAT) claims 1073741824 bytes, but the file has only");
}

// A 16384x16384 16-bit header over 16 bytes of IDAT: 512 MiB of rows cannot inflate from 16 bytes (deflate
// expands at most 1032:1), so the file is refused before stb_image allocates for it.
TEST(HostileMaskPng, PixelDataTooSmallForTheHeaderIsRefusedBeforeDecoding) {
  TempDir dir;
  const fs::path file = dir / "thin.png";
  std::vector<unsigned char> png = pngSignatureAndHeader(16384, 16384);
  appendChunk(png, "IDAT", 16, std::vector<unsigned char>(16, 0));
  appendChunk(png, "IEND", 0, {});
  take_test::writeBytes(file, png);
  engine::MaskPng mask;
  expectError(engine::readMaskPng(file, mask), file,
              "has 16 bytes of compressed pixels, too few for 16384x16384 pixels (refused before decoding)");
}

// The check does not refuse well-compressed real masks: a constant 2048^2 mask (the best case for deflate).
TEST(HostileMaskPng, ConstantMaskStillReads) {
  TempDir dir;
  const fs::path file = dir / "flat.png";
  ASSERT_TRUE(engine::writeMaskPng16(file, engine::MaskImage(2048, 2048, 1, 0.0f), 0).ok());
  engine::MaskPng mask;
  ASSERT_TRUE(engine::readMaskPng(file, mask).ok());
  EXPECT_EQ(mask.width, 2048);
}

// [SECTION] OBJ

TEST(HostileObj, NonFiniteVertexIsAnError) {
  TempDir dir;
  const fs::path file = dir / "m.obj";
  take_test::writeText(file, "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nvt 0 0\nf 1/1 2/1 3/1\n");
  engine::Mesh mesh;
  expectError(engine::readObjMesh(file, mesh), file, "vertex 3 has a non-finite coordinate");
}

} // namespace
