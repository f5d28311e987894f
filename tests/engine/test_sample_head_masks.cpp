// The sample's region masks: a soft left/right seam at u = 0.5 and a soft upper/lower boundary at the nose base,
// each set summing to one, checked at texels and at the sample's marker UVs.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sample/sample_markers.h"
#include "engine/sample/sample_masks.h"
#include "test_sample_head_support.h"

namespace {

using engine::MaskImage;
using engine::SampleMasks;

TEST(SampleMasks, LeftRightSeamIsSoftAndSymmetric) {
  const SampleMasks masks = engine::makeSampleMasks(200, 100, 0.4f);
  const MaskImage& lr = masks.left_right;
  ASSERT_EQ(lr.width, 200);
  ASSERT_EQ(lr.height, 100);
  ASSERT_EQ(lr.regions, 2);
  ASSERT_EQ(masks.left_right_names, (std::vector<std::string>{"left", "right"}));
  for (int y = 0; y < lr.height; y += 7)
    for (int x = 0; x < lr.width; ++x) {
      const float u = lr.texelCenterU(x), left = lr.at(0, x, y), right = lr.at(1, x, y);
      EXPECT_NEAR(left + right, 1.0f, 1e-6f);
      // Hard outside the 0.04 seam, in between inside it; the mirrored column has the swapped values.
      if (u <= 0.48f) {
        EXPECT_EQ(left, 0.0f) << x;
      }
      if (u >= 0.52f) {
        EXPECT_EQ(left, 1.0f) << x;
      }
      if (std::abs(u - 0.5f) < 0.015f) {
        EXPECT_GT(left, 0.0f);
        EXPECT_LT(left, 1.0f);
      }
      EXPECT_NEAR(left, lr.at(1, lr.width - 1 - x, y), 1e-5f) << x;
    }
  // A value worked by hand: texel 50 of 100 has u = 0.505, t = (0.505 - 0.48) / 0.04 = 0.625,
  // smoothstep = t^2 (3 - 2 t) = 0.390625 * 1.75 = 0.68359375.
  const SampleMasks odd = engine::makeSampleMasks(100, 1, 0.4f);
  EXPECT_NEAR(odd.left_right.at(0, 50, 0), 0.68359375f, 1e-5f);
}

TEST(SampleMasks, UpperLowerBoundaryFollowsTheRows) {
  const SampleMasks masks = engine::makeSampleMasks(64, 500, 0.39f);
  const MaskImage& ul = masks.upper_lower;
  ASSERT_EQ(ul.regions, 2);
  ASSERT_EQ(masks.upper_lower_names, (std::vector<std::string>{"upper", "lower"}));
  for (int y = 0; y < ul.height; ++y) {
    const float v = ul.texelCenterV(y);
    for (int x = 0; x < ul.width; x += 9) {
      EXPECT_EQ(ul.at(0, x, y), ul.at(0, 0, y)); // no dependence on u
      EXPECT_NEAR(ul.at(0, x, y) + ul.at(1, x, y), 1.0f, 1e-6f);
    }
    // The top rows of the image are the top of the head.
    if (v >= 0.41f) {
      EXPECT_EQ(ul.at(0, 0, y), 1.0f) << y;
    }
    if (v <= 0.37f) {
      EXPECT_EQ(ul.at(0, 0, y), 0.0f) << y;
    }
    // Monotone from top to bottom.
    if (y > 0) {
      EXPECT_LE(ul.at(0, 0, y), ul.at(0, 0, y - 1)) << y;
    }
  }
}

TEST(SampleMasks, SplitTheSampleFaceWhereExpected) {
  const engine::SampleHead& head = sample_test::sampleHead();
  const SampleMasks masks = engine::makeSampleMasks(1024, 1024, head.nose_base_v);
  auto value = [](const MaskImage& image, int region, const Eigen::Vector2f& uv) {
    return image.at(region, image.texelX(uv.x()), image.texelY(uv.y()));
  };
  auto startsWith = [](const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; };
  for (const engine::SampleMarker& m : engine::sampleMarkerVertices(head)) {
    const char side = m.name.back();
    const float left = value(masks.left_right, 0, m.uv);
    if (side == 'L') {
      EXPECT_EQ(left, 1.0f) << m.name;
    } else if (side == 'R') {
      EXPECT_EQ(left, 0.0f) << m.name;
    } else {
      EXPECT_NEAR(left, 0.5f, 0.1f) << m.name;
    }
    // The mouth, chin and jaw are below the boundary; the nose, eyes, brows and head above it.
    const float upper = value(masks.upper_lower, 0, m.uv);
    const std::string& n = m.name;
    if (startsWith(n, "Lip") || startsWith(n, "Mouth") || startsWith(n, "Chin") || startsWith(n, "Jaw")) {
      EXPECT_EQ(upper, 0.0f) << n;
    }
    if (startsWith(n, "Nose") || startsWith(n, "Eye") || startsWith(n, "Brow") || startsWith(n, "Lid") ||
        startsWith(n, "Head")) {
      EXPECT_EQ(upper, 1.0f) << n;
    }
  }
}

} // namespace
