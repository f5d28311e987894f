// Suggested masks on synthetic rigs whose shapes each act in a known patch, mirrored left/right: the regions recover
// the patches and the sides, are connected, are named after the patches, and their masks sum to 1 per texel.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include "engine/mask/mask_set.h"
#include "engine/mask/mask_set_export.h"
#include "engine/suggest/mask_suggestion.h"
#include "engine/suggest/mirror_plane.h"
#include "engine/suggest/region_report.h"
#include "temp_dir.h"

namespace {

// A face-like bowl: an N x N grid over x, y in [-1, 1], z = -0.3 (x^2 + y^2) - 0.15 y^3 (so that x = 0 is its only
// mirror plane), UV = ((x + 1) / 2, (y + 1) / 2). The performer's left is +x.
engine::Mesh bowl(int n) {
  engine::Mesh mesh;
  mesh.V.resize(n * n, 3);
  mesh.UV.resize(n * n, 2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = -1.0f + 2.0f * i / (n - 1), y = -1.0f + 2.0f * j / (n - 1);
      mesh.V.row(j * n + i) << x, y, -0.3f * (x * x + y * y) - 0.15f * y * y * y;
      mesh.UV.row(j * n + i) << (x + 1) / 2, (y + 1) / 2;
    }
  mesh.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      mesh.F.row(f++) << a, b, d;
      mesh.F.row(f++) << a, d, c;
    }
  mesh.FUV = mesh.F;
  return mesh;
}

// A shape that lifts the vertices of a disk (centre cx, cy; radius r) by up to `amount`, fading to 0 at the rim.
engine::RigShape patch(const std::string& name, const engine::Mesh& mesh, float cx, float cy, float r, float amount) {
  engine::RigShape shape{name, engine::Mesh::RowsX3f::Zero(mesh.vertexCount(), 3)};
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const float d = std::hypot(mesh.V(v, 0) - cx, mesh.V(v, 1) - cy) / r;
    if (d < 1.0f) shape.delta(v, 1) = amount * (1.0f - d * d);
  }
  return shape;
}

// Four patches: brows high on each side, smiles low on each side. `split` gives one shape per side (browUp_L, ...),
// else symmetric shapes moving both sides (browUp = both brow patches).
engine::Rig patchRig(bool split, int n = 41) {
  engine::Rig rig;
  rig.neutral = bowl(n);
  rig.paintable_faces.assign(static_cast<size_t>(rig.neutral.faceCount()), true);
  const auto add = [&](const std::string& name, float cy, float amount) {
    engine::RigShape left = patch(name + "_L", rig.neutral, 0.5f, cy, 0.35f, amount);
    engine::RigShape right = patch(name + "_R", rig.neutral, -0.5f, cy, 0.35f, amount);
    if (split) {
      rig.shapes.push_back(left);
      rig.shapes.push_back(right);
    } else {
      rig.shapes.push_back({name, left.delta + right.delta});
    }
  };
  add("browUp", 0.55f, 0.1f);
  add("mouthSmile", -0.5f, 0.2f);
  return rig;
}

engine::MaskSuggestion suggest(const engine::Rig& rig, int regions,
                               engine::SideSplit sides = engine::SideSplit::automatic, double feather = 0.03) {
  engine::MaskSuggestionOptions options;
  options.regions = regions;
  options.sides = sides;
  options.feather = feather;
  options.width = options.height = 128;
  engine::MaskSuggestion out;
  const engine::Status s = engine::suggestMasks(rig, engine::vertexMaskSampling(rig.neutral, {}), options, out);
  EXPECT_TRUE(s.ok()) << s.text();
  return out;
}

int regionNamed(const engine::MaskSuggestion& s, const std::string& name) {
  for (size_t k = 0; k < s.regions.size(); ++k)
    if (s.regions[k].name == name) return static_cast<int>(k);
  return -1;
}

std::set<std::string> names(const engine::MaskSuggestion& s) {
  std::set<std::string> out;
  for (const auto& r : s.regions)
    out.insert(r.name);
  return out;
}

// Every vertex where a patch shape moves by at least half its peak lies in the region named `region`.
void expectPatchIn(const engine::Rig& rig, const engine::MaskSuggestion& s, const std::string& shape,
                   const std::string& region) {
  const int k = regionNamed(s, region);
  ASSERT_GE(k, 0) << "no region " << region;
  const auto& delta = rig.shapes[static_cast<size_t>(rig.shapeIndex(shape))].delta;
  const float peak = delta.rowwise().norm().maxCoeff();
  int inside = 0, total = 0;
  for (int v = 0; v < rig.vertexCount(); ++v)
    if (delta.row(v).norm() >= 0.5f * peak && std::abs(rig.neutral.V(v, 0)) > 0.05f) {
      ++total;
      inside += s.vertex_region[static_cast<size_t>(v)] == k;
    }
  EXPECT_GT(total, 10);
  EXPECT_EQ(inside, total) << shape << " in " << region;
}

TEST(MaskSuggestion, FourRegionsRecoverThePatchesAndTheSides) {
  const engine::Rig rig = patchRig(true);
  const engine::MaskSuggestion s = suggest(rig, 4);
  EXPECT_TRUE(s.split);
  EXPECT_EQ(names(s), (std::set<std::string>{"brow_left", "brow_right", "mouth_left", "mouth_right"}));
  expectPatchIn(rig, s, "browUp_L", "brow_left");
  expectPatchIn(rig, s, "browUp_R", "brow_right");
  expectPatchIn(rig, s, "mouthSmile_L", "mouth_left");
  expectPatchIn(rig, s, "mouthSmile_R", "mouth_right");
  // top to bottom, left before right
  EXPECT_EQ(s.regions[0].name, "brow_left");
  EXPECT_EQ(s.regions[1].name, "brow_right");
  // the split follows the mirror plane x = 0: +x is the left (the _L shapes move it)
  for (int v = 0; v < rig.vertexCount(); ++v) {
    const float x = rig.neutral.V(v, 0);
    if (std::abs(x) < 1e-4f) continue;
    EXPECT_EQ(s.regions[static_cast<size_t>(s.vertex_region[static_cast<size_t>(v)])].side,
              x > 0 ? engine::FaceSide::left : engine::FaceSide::right);
  }
  EXPECT_NE(s.left_evidence.find("browUp_L"), std::string::npos) << s.left_evidence;
}

TEST(MaskSuggestion, SymmetricShapesAreSplitAlongTheMirrorPlaneToo) {
  const engine::Rig rig = patchRig(false);
  const engine::MaskSuggestion s = suggest(rig, 4);
  EXPECT_EQ(names(s), (std::set<std::string>{"brow_left", "brow_right", "mouth_left", "mouth_right"}));
  // the pairs are mirror images: vertex (x, y) and (-x, y) are in the same pair
  const int n = 41;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n / 2; ++i) {
      const auto& a = s.regions[static_cast<size_t>(s.vertex_region[static_cast<size_t>(j * n + i)])];
      const auto& b = s.regions[static_cast<size_t>(s.vertex_region[static_cast<size_t>(j * n + (n - 1 - i))])];
      EXPECT_EQ(a.name.substr(0, a.name.find('_')), b.name.substr(0, b.name.find('_')));
      EXPECT_NE(a.side, b.side);
    }
  EXPECT_NE(s.left_evidence.find("no shape names a side"), std::string::npos) << s.left_evidence;
}

TEST(MaskSuggestion, TwoRegionsAreTheSides_UnsplitTheyAreUpperAndLower) {
  const engine::Rig rig = patchRig(true);
  const engine::MaskSuggestion sides = suggest(rig, 2);
  EXPECT_EQ(names(sides), (std::set<std::string>{"face_left", "face_right"}));
  const engine::MaskSuggestion whole = suggest(rig, 2, engine::SideSplit::none);
  EXPECT_FALSE(whole.split);
  // unsplit, the two clusters are the brow patches (both sides) and the smile patches
  const engine::Rig symmetric = patchRig(false);
  const engine::MaskSuggestion upper_lower = suggest(symmetric, 2, engine::SideSplit::none);
  EXPECT_EQ(names(upper_lower), (std::set<std::string>{"brow", "mouth"}));
  expectPatchIn(symmetric, upper_lower, "browUp", "brow");
  expectPatchIn(symmetric, upper_lower, "mouthSmile", "mouth");
}

TEST(MaskSuggestion, OddCountWithSplitKeepsOneRegionAcrossTheMiddle) {
  engine::Rig rig = patchRig(true);
  rig.shapes.push_back(patch("noseSneer", rig.neutral, 0.0f, 0.0f, 0.3f, 0.1f)); // a middle patch
  const engine::MaskSuggestion s = suggest(rig, 5, engine::SideSplit::split);
  EXPECT_TRUE(s.split);
  ASSERT_EQ(s.regions.size(), 5u);
  const int middle = regionNamed(s, "nose");
  ASSERT_GE(middle, 0) << ::testing::PrintToString(names(s));
  EXPECT_EQ(s.regions[static_cast<size_t>(middle)].side, engine::FaceSide::none);
  EXPECT_EQ(s.vertex_region[20 * 41 + 20], middle); // the centre vertex
}

// Connected on the surface: each region's vertices form one piece along the grid's edges.
TEST(MaskSuggestion, EveryRegionIsOnePieceAndEveryVertexHasOne) {
  const engine::Rig rig = patchRig(true);
  for (const int K : {2, 4, 6}) {
    const engine::MaskSuggestion s = suggest(rig, K);
    ASSERT_EQ(static_cast<int>(s.regions.size()), K);
    const int n = 41;
    for (int k = 0; k < K; ++k) {
      std::vector<int> members;
      for (int v = 0; v < n * n; ++v)
        if (s.vertex_region[static_cast<size_t>(v)] == k) members.push_back(v);
      ASSERT_FALSE(members.empty()) << "K " << K << " region " << k;
      std::vector<bool> seen(static_cast<size_t>(n * n), false);
      std::vector<int> stack{members[0]};
      seen[static_cast<size_t>(members[0])] = true;
      int reached = 0;
      while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        ++reached;
        const int i = v % n, j = v / n;
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}}) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= n || b >= n) continue;
          const int w = b * n + a;
          if (!seen[static_cast<size_t>(w)] && s.vertex_region[static_cast<size_t>(w)] == k) {
            seen[static_cast<size_t>(w)] = true;
            stack.push_back(w);
          }
        }
      }
      EXPECT_EQ(reached, static_cast<int>(members.size())) << "K " << K << " region " << s.regions[size_t(k)].name;
    }
  }
}

TEST(MaskSuggestion, MasksSumToOneAndFeatherSetsTheBlendWidth) {
  const engine::Rig rig = patchRig(true);
  const engine::MaskSuggestion hard = suggest(rig, 2, engine::SideSplit::automatic, 0.0);
  const engine::MaskSuggestion soft = suggest(rig, 2, engine::SideSplit::automatic, 0.2);
  for (const auto* s : {&hard, &soft}) {
    ASSERT_EQ(s->masks.width, 128);
    ASSERT_EQ(s->masks.regions, 2);
    for (size_t t = 0; t < s->masks.texelCount(); ++t)
      ASSERT_NEAR(s->masks.plane(0)[t] + s->masks.plane(1)[t], 1.0f, 1e-5f);
  }
  // along the middle row, the share of the left region goes from 0 to 1 across u = 0.5: the 10%-90% width is about
  // two texels without feather and about 0.2 of the layout (25.6 texels) with it
  const auto width = [](const engine::MaskSuggestion& s) {
    const int left = s.regions[0].side == engine::FaceSide::left ? 0 : 1;
    int first = -1, last = -1;
    for (int x = 0; x < 128; ++x) {
      const float m = s.masks.at(left, x, 64);
      if (first < 0 && m >= 0.1f) first = x;
      if (m <= 0.9f) last = x;
    }
    return last - first + 1;
  };
  EXPECT_LE(width(hard), 3);
  EXPECT_NEAR(width(soft), 25.6, 3.0);
  // deep inside a region its mask is 1
  const int left = soft.regions[0].side == engine::FaceSide::left ? 0 : 1;
  EXPECT_NEAR(soft.masks.at(left, 120, 64), 1.0f, 1e-4f);
}

TEST(MaskSuggestion, UnmovedVerticesJoinTheNearestRegion) {
  engine::Rig rig = patchRig(true);
  // nothing moves below y = -0.9 or above 0.95: those rows still get the region next to them
  const engine::MaskSuggestion s = suggest(rig, 4);
  const int n = 41;
  EXPECT_EQ(s.regions[static_cast<size_t>(s.vertex_region[0 * n + 35])].name, "mouth_left");
  EXPECT_EQ(s.regions[static_cast<size_t>(s.vertex_region[40 * n + 5])].name, "brow_right");
}

TEST(MaskSuggestion, IsDeterministic) {
  const engine::Rig rig = patchRig(true);
  const engine::MaskSuggestion a = suggest(rig, 6), b = suggest(rig, 6);
  EXPECT_EQ(a.vertex_region, b.vertex_region);
  EXPECT_EQ(a.masks.data, b.masks.data);
}

TEST(MaskSuggestion, BadRequestsAreErrors) {
  const engine::Rig rig = patchRig(true);
  engine::MaskSuggestionOptions options;
  engine::MaskSuggestion out;
  const auto sampling = engine::vertexMaskSampling(rig.neutral, {});
  options.regions = 0;
  EXPECT_NE(engine::suggestMasks(rig, sampling, options, out).message.find("from 1 to 32, not 0"), std::string::npos);
  options.regions = 33;
  EXPECT_FALSE(engine::suggestMasks(rig, sampling, options, out).ok());
  options.regions = 4;
  engine::Rig still = rig;
  for (auto& shape : still.shapes)
    shape.delta.setZero();
  EXPECT_NE(engine::suggestMasks(still, sampling, options, out).message.find("no shape of the rig moves"),
            std::string::npos);
}

TEST(MirrorPlane, FoundForAMovedAndTurnedFace) {
  engine::Mesh mesh = bowl(31);
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitY()).toRotationMatrix() *
                               Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Eigen::Vector3f shift(0.25f, -3.0f, 1.0f);
  for (int v = 0; v < mesh.vertexCount(); ++v)
    mesh.V.row(v) = (turn * mesh.V.row(v).transpose() + shift).transpose();
  std::vector<int> ids(static_cast<size_t>(mesh.vertexCount()));
  for (int v = 0; v < mesh.vertexCount(); ++v)
    ids[static_cast<size_t>(v)] = v;
  const engine::MirrorPlane plane = engine::findMirrorPlane(mesh.V, ids);
  const Eigen::Vector3d expected = (turn * Eigen::Vector3f::UnitX()).cast<double>();
  EXPECT_GT(std::abs(plane.normal.dot(expected)), 0.9999);
  EXPECT_NEAR(plane.side(shift.cast<double>()), 0.0, 1e-4);
  EXPECT_LT(plane.rms_error, 1e-4);
  EXPECT_DOUBLE_EQ(plane.matched, 1.0);
}

TEST(RegionReport, WarnsWhereARegionWeightsFewerMarkersThanShapes) {
  engine::Rig rig = patchRig(true);
  rig.shapes.push_back(patch("cheekPuff_L", rig.neutral, 0.6f, 0.0f, 0.3f, 0.1f)); // a third shape on the left
  const engine::MaskSuggestion s = suggest(rig, 2);
  std::vector<engine::MaskSource> sources;
  for (const auto& r : s.regions)
    sources.emplace_back(r.name, std::filesystem::path());
  // two markers per side, mirrored: their Voronoi cells are the UV quadrants
  engine::Mesh::RowsX2f uv(4, 2);
  uv << 0.8f, 0.3f, 0.8f, 0.7f, 0.2f, 0.3f, 0.2f, 0.7f;
  const auto reports = engine::regionReports(rig, engine::vertexMaskSampling(rig.neutral, {}), s.masks, sources, 0.05,
                                             {"L1", "L2", "R1", "R2"}, uv);
  ASSERT_EQ(reports.size(), 2u);
  const bool left_first = s.regions[0].side == engine::FaceSide::left;
  const auto& left = reports[left_first ? 0 : 1];
  const auto& right = reports[left_first ? 1 : 0];
  EXPECT_EQ(left.markers, (std::vector<std::string>{"L1", "L2"}));
  EXPECT_EQ(left.shapes.size(), 3u); // browUp_L, mouthSmile_L, cheekPuff_L
  EXPECT_NE(left.warning.find("weights 2 markers but solves 3 shapes"), std::string::npos) << left.warning;
  EXPECT_EQ(right.markers, (std::vector<std::string>{"R1", "R2"}));
  EXPECT_EQ(right.shapes.size(), 2u);
  EXPECT_TRUE(right.warning.empty()) << right.warning;
  EXPECT_NEAR(left.marker_weight + right.marker_weight, 4.0, 1e-4); // each marker's shares sum to 1
}

TEST(MaskSuggestion, ExportedSetReadsBackAsTheSuggestedMasks) {
  const engine::Rig rig = patchRig(true);
  const engine::MaskSuggestion s = suggest(rig, 4);
  test_support::TempDir dir;
  std::vector<std::string> region_names;
  for (const auto& r : s.regions)
    region_names.push_back(r.name);
  ASSERT_TRUE(engine::exportMaskImage(s.masks, region_names, dir / "set").ok());
  engine::MaskSetManifest manifest;
  ASSERT_TRUE(engine::readMaskSetManifest(dir / "set", manifest).ok());
  ASSERT_EQ(manifest.regions.size(), 4u);
  std::vector<engine::MaskSource> sources;
  for (const auto& r : manifest.regions)
    sources.emplace_back(r.name, dir / "set" / r.image);
  engine::MaskSet set;
  ASSERT_TRUE(engine::loadMaskSet(sources, set).ok());
  EXPECT_EQ(set.region_names, region_names);
  float largest = 0.0f;
  for (size_t i = 0; i < set.image.data.size(); ++i)
    largest = std::max(largest, std::abs(set.image.data[i] - s.masks.data[i]));
  EXPECT_LT(largest, 1e-4f);
}

} // namespace
