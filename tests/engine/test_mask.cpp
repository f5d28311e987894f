// Mask images: PNG reading (8/16-bit, colour types, errors), normalization across regions, the UV/texel convention
// and the 16-bit PNG writer.
#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "engine/io/mask_png_reader.h"
#include "engine/io/mask_png_writer.h"
#include "engine/mask/mask_bilinear.h"
#include "engine/mask/mask_image.h"
#include "engine/mask/mask_set.h"

#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

// Writes an 8-bit PNG with stb_image_write (an encoder independent of the reader's decoder path).
fs::path write8(const fs::path& path, int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  EXPECT_EQ(pixels.size(), static_cast<size_t>(width * height * channels));
  EXPECT_NE(stbi_write_png(path.string().c_str(), width, height, channels, pixels.data(), width * channels), 0);
  return path;
}

TEST(MaskImage, LayoutAndTexelConvention) {
  engine::MaskImage image(4, 2, 3);
  EXPECT_EQ(image.data.size(), 24u);
  image.at(2, 3, 1) = 7.0f;
  // Planar [region][y][x].
  EXPECT_EQ(image.data[(2 * 2 + 1) * 4 + 3], 7.0f);
  EXPECT_EQ(image.plane(2)[1 * 4 + 3], 7.0f);
  // Texel (x, y), y from the top row, has UV centre ((x + 0.5) / W, 1 - (y + 0.5) / H).
  EXPECT_FLOAT_EQ(image.texelCenterU(0), 0.125f);
  EXPECT_FLOAT_EQ(image.texelCenterU(3), 0.875f);
  EXPECT_FLOAT_EQ(image.texelCenterV(0), 0.75f); // top row is high v
  EXPECT_FLOAT_EQ(image.texelCenterV(1), 0.25f);
  // The texel under a UV: floor(u * W), floor((1 - v) * H), clamped.
  EXPECT_EQ(image.texelX(0.3f), 1);
  EXPECT_EQ(image.texelY(0.9f), 0);
  EXPECT_EQ(image.texelY(0.1f), 1);
  EXPECT_EQ(image.texelX(1.0f), 3);
  EXPECT_EQ(image.texelX(-2.0f), 0);
  EXPECT_EQ(image.texelY(-0.5f), 1);
  EXPECT_EQ(image.texelY(1.0f), 0);
  for (int x = 0; x < 4; ++x)
    EXPECT_EQ(image.texelX(image.texelCenterU(x)), x);
  for (int y = 0; y < 2; ++y)
    EXPECT_EQ(image.texelY(image.texelCenterV(y)), y);
}

TEST(MaskImage, NormalizeSumsToOneAndZeroTexelsGetEqualShares) {
  engine::MaskImage image(2, 1, 3);
  image.at(0, 0, 0) = 0.2f;
  image.at(1, 0, 0) = 0.6f;
  image.at(2, 0, 0) = -1.0f; // negative counts as 0
  // texel (1, 0): all zero
  image.normalize();
  EXPECT_FLOAT_EQ(image.at(0, 0, 0), 0.25f);
  EXPECT_FLOAT_EQ(image.at(1, 0, 0), 0.75f);
  EXPECT_FLOAT_EQ(image.at(2, 0, 0), 0.0f);
  for (int k = 0; k < 3; ++k)
    EXPECT_FLOAT_EQ(image.at(k, 1, 0), 1.0f / 3.0f);
}

TEST(MaskPngReader, Reads8BitGrayValuesOverMax) {
  TempDir dir;
  const fs::path path = write8(dir / "g.png", 3, 2, 1, {0, 51, 255, 1, 128, 254});
  engine::MaskPng png;
  const engine::Status s = engine::readMaskPng(path, png);
  ASSERT_TRUE(s.ok()) << s.text();
  EXPECT_EQ(png.width, 3);
  EXPECT_EQ(png.height, 2);
  EXPECT_EQ(png.bit_depth, 8);
  EXPECT_EQ(png.channels, 1);
  const std::vector<float> expected = {0.0f, 51 / 255.0f, 1.0f, 1 / 255.0f, 128 / 255.0f, 254 / 255.0f};
  ASSERT_EQ(png.values.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_FLOAT_EQ(png.values[i], expected[i]) << i;
}

TEST(MaskPngReader, RgbAndGrayAlphaUseTheFirstChannel) {
  TempDir dir;
  engine::MaskPng png;
  // RGB: red holds the mask, green and blue are noise.
  ASSERT_TRUE(engine::readMaskPng(write8(dir / "rgb.png", 2, 1, 3, {10, 200, 30, 250, 0, 99}), png).ok());
  EXPECT_EQ(png.channels, 3);
  EXPECT_FLOAT_EQ(png.values[0], 10 / 255.0f);
  EXPECT_FLOAT_EQ(png.values[1], 250 / 255.0f);
  ASSERT_TRUE(engine::readMaskPng(write8(dir / "ga.png", 2, 1, 2, {77, 0, 5, 255}), png).ok());
  EXPECT_EQ(png.channels, 2);
  EXPECT_FLOAT_EQ(png.values[0], 77 / 255.0f);
  EXPECT_FLOAT_EQ(png.values[1], 5 / 255.0f);
  ASSERT_TRUE(engine::readMaskPng(write8(dir / "rgba.png", 1, 1, 4, {33, 1, 2, 3}), png).ok());
  EXPECT_FLOAT_EQ(png.values[0], 33 / 255.0f);
}

TEST(MaskPngReader, SixteenBitRoundTripKeepsFullPrecision) {
  TempDir dir;
  // Values that 8 bits cannot hold: k / 65535 for k not a multiple of 257.
  engine::MaskImage image(5, 3, 2);
  const int raw[15] = {0, 1, 2, 300, 12345, 32768, 65534, 65535, 40000, 7, 999, 60001, 257, 514, 3};
  for (int i = 0; i < 15; ++i)
    image.at(1, i % 5, i / 5) = raw[i] / 65535.0f;
  const fs::path path = dir / "m16.png";
  const engine::Status written = engine::writeMaskPng16(path, image, 1);
  ASSERT_TRUE(written.ok()) << written.text();
  engine::MaskPng png;
  const engine::Status s = engine::readMaskPng(path, png);
  ASSERT_TRUE(s.ok()) << s.text();
  EXPECT_EQ(png.bit_depth, 16);
  EXPECT_EQ(png.channels, 1);
  ASSERT_EQ(png.width, 5);
  ASSERT_EQ(png.height, 3);
  for (int i = 0; i < 15; ++i)
    EXPECT_EQ(std::lround(png.values[i] * 65535.0f), raw[i]) << i;
  // Out-of-range values are clamped.
  image.at(0, 0, 0) = 2.0f;
  image.at(0, 1, 0) = -1.0f;
  ASSERT_TRUE(engine::writeMaskPng16(path, image, 0).ok());
  ASSERT_TRUE(engine::readMaskPng(path, png).ok());
  EXPECT_EQ(png.values[0], 1.0f);
  EXPECT_EQ(png.values[1], 0.0f);
}

TEST(MaskPngWriter, FailureLeavesNoFile) {
  TempDir dir;
  engine::MaskImage image(2, 2, 1, 0.5f);
  const fs::path path = dir / "no_such_folder" / "m.png";
  const engine::Status s = engine::writeMaskPng16(path, image, 0);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.file, path.string());
  EXPECT_FALSE(fs::exists(path));
}

TEST(MaskPngReader, RejectsNonPngByItsSignature) {
  TempDir dir;
  engine::MaskPng png;
  // A BMP named .png: stb_image could decode it, but a mask must be a PNG.
  const std::vector<std::uint8_t> pixels = {1, 2, 3, 4};
  const fs::path bmp = dir / "fake.png";
  ASSERT_NE(stbi_write_bmp(bmp.string().c_str(), 2, 2, 1, pixels.data()), 0);
  engine::Status s = engine::readMaskPng(bmp, png);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.file, bmp.string());
  EXPECT_NE(s.message.find("not a PNG"), std::string::npos) << s.text();
  std::ofstream(dir / "text.png") << "hello";
  s = engine::readMaskPng(dir / "text.png", png);
  EXPECT_NE(s.message.find("not a PNG"), std::string::npos) << s.text();
  s = engine::readMaskPng(dir / "absent.png", png);
  EXPECT_NE(s.message.find("no such file"), std::string::npos) << s.text();
  // A PNG signature followed by garbage: the decoder's failure is reported.
  std::ofstream(dir / "broken.png", std::ios::binary) << "\x89PNG\r\n\x1a\nnot really a png";
  s = engine::readMaskPng(dir / "broken.png", png);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("cannot decode"), std::string::npos) << s.text();
  EXPECT_TRUE(png.values.empty());
}

TEST(MaskSet, LoadsNormalizesAndMixesBitDepths) {
  TempDir dir;
  // Region "a" 8-bit, region "b" 16-bit; texel 0: a=255, b=65535 -> 0.5/0.5; texel 1: a=51, b=0 -> 1/0;
  // texel 2: both 0 -> equal shares; texel 3: a = 0, b = 13107 (0.2) -> 0/1.
  write8(dir / "a.png", 4, 1, 1, {255, 51, 0, 0});
  engine::MaskImage b(4, 1, 1);
  b.at(0, 0, 0) = 1.0f;
  b.at(0, 3, 0) = 13107 / 65535.0f;
  ASSERT_TRUE(engine::writeMaskPng16(dir / "b.png", b, 0).ok());
  engine::MaskSet set;
  const engine::Status s = engine::loadMaskSet({{"a", dir / "a.png"}, {"b", dir / "b.png"}}, set);
  ASSERT_TRUE(s.ok()) << s.text();
  EXPECT_EQ(set.region_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(set.width(), 4);
  EXPECT_EQ(set.height(), 1);
  EXPECT_EQ(set.regionCount(), 2);
  EXPECT_FLOAT_EQ(set.image.at(0, 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(set.image.at(1, 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(set.image.at(0, 1, 0), 1.0f);
  EXPECT_FLOAT_EQ(set.image.at(1, 1, 0), 0.0f);
  EXPECT_FLOAT_EQ(set.image.at(0, 2, 0), 0.5f);
  EXPECT_FLOAT_EQ(set.image.at(1, 2, 0), 0.5f);
  EXPECT_FLOAT_EQ(set.image.at(0, 3, 0), 0.0f);
  EXPECT_FLOAT_EQ(set.image.at(1, 3, 0), 1.0f);
}

TEST(MaskSet, PartialSumsAreRescaled) {
  TempDir dir;
  // 8-bit 51 = 0.2 and 102 = 0.4 -> normalized 1/3 and 2/3 (an independent computation: 51 / (51 + 102)).
  write8(dir / "a.png", 1, 1, 1, {51});
  write8(dir / "b.png", 1, 1, 1, {102});
  write8(dir / "c.png", 1, 1, 1, {0});
  engine::MaskSet set;
  ASSERT_TRUE(engine::loadMaskSet({{"a", dir / "a.png"}, {"b", dir / "b.png"}, {"c", dir / "c.png"}}, set).ok());
  EXPECT_FLOAT_EQ(set.image.at(0, 0, 0), 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(set.image.at(1, 0, 0), 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(set.image.at(2, 0, 0), 0.0f);
}

TEST(MaskSet, ErrorsNameTheFileAndSizes) {
  TempDir dir;
  write8(dir / "a.png", 4, 2, 1, std::vector<std::uint8_t>(8, 9));
  write8(dir / "b.png", 2, 4, 1, std::vector<std::uint8_t>(8, 9));
  std::ofstream(dir / "c.png") << "P5 1 1 255\n";
  engine::MaskSet set;
  engine::Status s = engine::loadMaskSet({{"a", dir / "a.png"}, {"b", dir / "b.png"}}, set);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.file, (dir / "b.png").string());
  EXPECT_NE(s.message.find("is 2x4, but " + (dir / "a.png").string() + " is 4x2"), std::string::npos) << s.text();
  EXPECT_EQ(set.regionCount(), 0);
  s = engine::loadMaskSet({{"a", dir / "a.png"}, {"c", dir / "c.png"}}, set);
  EXPECT_EQ(s.file, (dir / "c.png").string());
  EXPECT_NE(s.message.find("not a PNG"), std::string::npos) << s.text();
  s = engine::loadMaskSet({{"a", dir / "a.png"}, {"a", dir / "a.png"}}, set);
  EXPECT_NE(s.message.find("like region 0"), std::string::npos) << s.text();
  s = engine::loadMaskSet({{"", dir / "a.png"}}, set);
  EXPECT_NE(s.message.find("empty name"), std::string::npos) << s.text();
  EXPECT_FALSE(engine::loadMaskSet({}, set).ok());
}

TEST(MaskBilinear, TexelCentresMidpointsAndClamping) {
  // 2x2, one region; rows from the top: [0 1; 2 3] (unnormalized values are fine for sampling).
  engine::MaskImage image(2, 2, 1);
  image.at(0, 0, 0) = 0.0f;
  image.at(0, 1, 0) = 1.0f;
  image.at(0, 0, 1) = 2.0f;
  image.at(0, 1, 1) = 3.0f;
  float out = -1.0f;
  // At texel centres the sample is the texel: (x=1, y=0) has UV (0.75, 0.75).
  engine::maskBilinear(image, 0.75f, 0.75f, &out);
  EXPECT_FLOAT_EQ(out, 1.0f);
  engine::maskBilinear(image, 0.25f, 0.25f, &out); // (x=0, y=1)
  EXPECT_FLOAT_EQ(out, 2.0f);
  // The image centre averages all four.
  engine::maskBilinear(image, 0.5f, 0.5f, &out);
  EXPECT_FLOAT_EQ(out, 1.5f);
  // Between the top two texel centres.
  engine::maskBilinear(image, 0.5f, 0.75f, &out);
  EXPECT_FLOAT_EQ(out, 0.5f);
  // Past the border centres the border is repeated: u = 0 is as u = 0.25, v = 1 as v = 0.75.
  engine::maskBilinear(image, 0.0f, 1.0f, &out);
  EXPECT_FLOAT_EQ(out, 0.0f);
  engine::maskBilinear(image, 5.0f, -3.0f, &out);
  EXPECT_FLOAT_EQ(out, 3.0f);
  engine::maskBilinear(image, 1.0f, 0.5f, &out); // right column, halfway between rows
  EXPECT_FLOAT_EQ(out, 2.0f);
}

} // namespace
