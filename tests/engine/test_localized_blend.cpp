// The localized blend against a naive reference loop (double precision), on random rigs with awkward sizes, with
// 1..3 threads, and on the ICT rig; plus the thread pool it runs on.
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <string>
#include <vector>

#include "engine/core/thread_pool.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"
#include "engine/solve/localized_blend.h"
#include "shared_data.h"

namespace {

using engine::Mesh;

// position(v) = neutral(v) + sum_k r_k(v) sum_i w_k(i) delta_i(v), term by term.
Mesh::RowsX3f naiveBlend(const engine::Rig& rig, const Eigen::MatrixXf& r, const Eigen::MatrixXf& w) {
  Mesh::RowsX3f out(rig.vertexCount(), 3);
  for (int v = 0; v < rig.vertexCount(); ++v)
    for (int a = 0; a < 3; ++a) {
      double p = rig.neutral.V(v, a);
      for (int k = 0; k < r.cols(); ++k)
        for (int i = 0; i < rig.shapeCount(); ++i)
          p += double(r(v, k)) * w(k, i) * rig.shapes[i].delta(v, a);
      out(v, a) = static_cast<float>(p);
    }
  return out;
}

engine::Rig randomRig(int vertices, int shapes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  engine::Rig rig;
  rig.neutral.V.resize(vertices, 3);
  for (int i = 0; i < rig.neutral.V.size(); ++i)
    rig.neutral.V.data()[i] = 10 * value(rng);
  for (int s = 0; s < shapes; ++s) {
    // (Appending instead of "s" + to_string avoids a GCC 12 -Wrestrict false positive.)
    std::string name = "s";
    name += std::to_string(s);
    engine::RigShape shape{name, Mesh::RowsX3f(vertices, 3)};
    for (int i = 0; i < shape.delta.size(); ++i)
      shape.delta.data()[i] = value(rng);
    rig.shapes.push_back(std::move(shape));
  }
  return rig;
}

Eigen::MatrixXf randomRegionWeights(int vertices, int regions, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  Eigen::MatrixXf r(vertices, regions);
  for (int i = 0; i < r.size(); ++i)
    r.data()[i] = value(rng);
  r = r.array().colwise() / r.rowwise().sum().array();
  return r;
}

TEST(ThreadPool, RunsEveryTaskExactlyOnceRepeatedly) {
  for (int threads : {1, 2, 3, 5}) {
    engine::ThreadPool pool(threads);
    EXPECT_EQ(pool.threadCount(), threads);
    std::vector<std::atomic<int>> hits(1000);
    for (int round = 0; round < 50; ++round) {
      const int count = round * 20;
      pool.run(count, [&](int i) { hits[i].fetch_add(1); });
      for (int i = 0; i < count; ++i)
        ASSERT_EQ(hits[i].exchange(0), 1) << threads << " " << round << " " << i;
      for (int i = count; i < 1000; ++i)
        ASSERT_EQ(hits[i].load(), 0);
    }
  }
}

TEST(LocalizedBlend, MatchesNaiveLoop) {
  // #V not a multiple of the block size, so the padded last block is exercised.
  for (const int vertices : {1, 63, 64, 65, 1000, 4097}) {
    for (const int threads : {1, 2, 3}) {
      const engine::Rig rig = randomRig(vertices, 7, vertices);
      const Eigen::MatrixXf r = randomRegionWeights(vertices, 3, vertices + 1);
      engine::LocalizedBlend blend(rig, r, threads);
      EXPECT_EQ(blend.vertexCount(), vertices);
      EXPECT_EQ(blend.shapeCount(), 7);
      EXPECT_EQ(blend.regionCount(), 3);
      Mesh::RowsX3f out(vertices, 3);
      for (unsigned frame = 0; frame < 3; ++frame) {
        std::mt19937 rng(frame);
        std::uniform_real_distribution<float> weight(-0.5f, 1.5f);
        Eigen::MatrixXf w(3, 7);
        for (int i = 0; i < w.size(); ++i)
          w.data()[i] = weight(rng);
        out.setConstant(12345.0f);
        blend.evaluate(w, out);
        ASSERT_LT((out - naiveBlend(rig, r, w)).cwiseAbs().maxCoeff(), 1e-4f) << vertices << " " << threads;
      }
    }
  }
}

TEST(LocalizedBlend, OneRegionIsTheOrdinaryBlendAndOneHotRegionsSeparate) {
  const engine::Rig rig = randomRig(200, 4, 9);
  // One region with r = 1: neutral + sum_i w(i) delta_i.
  engine::LocalizedBlend plain(rig, Eigen::MatrixXf::Ones(200, 1), 2);
  Eigen::MatrixXf w(1, 4);
  w << 0.5f, 0.0f, 1.0f, 0.25f;
  Mesh::RowsX3f out(200, 3);
  plain.evaluate(w, out);
  const Mesh::RowsX3f expected =
      rig.neutral.V + 0.5f * rig.shapes[0].delta + rig.shapes[2].delta + 0.25f * rig.shapes[3].delta;
  EXPECT_LT((out - expected).cwiseAbs().maxCoeff(), 1e-5f);

  // Two one-hot regions: the first 100 vertices only see region 0's weights, the rest region 1's.
  Eigen::MatrixXf r = Eigen::MatrixXf::Zero(200, 2);
  r.col(0).head(100).setOnes();
  r.col(1).tail(100).setOnes();
  engine::LocalizedBlend local(rig, r, 2);
  Eigen::MatrixXf w2 = Eigen::MatrixXf::Zero(2, 4);
  w2(0, 1) = 1.0f; // region 0: shape 1
  w2(1, 3) = 1.0f; // region 1: shape 3
  local.evaluate(w2, out);
  EXPECT_LT((out.topRows(100) - (rig.neutral.V + rig.shapes[1].delta).topRows(100)).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_LT((out.bottomRows(100) - (rig.neutral.V + rig.shapes[3].delta).bottomRows(100)).cwiseAbs().maxCoeff(), 1e-5f);

  // Repainting swaps the regions.
  local.setRegionWeights(r.rowwise().reverse());
  local.evaluate(w2, out);
  EXPECT_LT((out.topRows(100) - (rig.neutral.V + rig.shapes[3].delta).topRows(100)).cwiseAbs().maxCoeff(), 1e-5f);

  // The span overload writes the same numbers.
  std::vector<float> flat(600, -1.0f);
  local.evaluate(w2, std::span<float>(flat));
  EXPECT_EQ(Eigen::Map<const Mesh::RowsX3f>(flat.data(), 200, 3), out);
}

TEST(LocalizedBlendIct, FourRegionsMatchNaiveLoop) {
  const auto dir = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(dir / "generic_neutral_mesh.obj");
  engine::RigDescription description{dir / "generic_neutral_mesh.obj", {}, {"M_Face"}};
  for (const char* name : {"jawOpen", "eyeBlink_L", "mouthSmile_R", "browInnerUp_L"})
    description.shapes.push_back({name, {dir / (std::string(name) + ".obj")}});
  engine::Rig rig;
  const engine::Status status = engine::loadRig(description, rig);
  ASSERT_TRUE(status.ok()) << status.text();
  // Four regions from a synthetic mask: quadrants of the face UV tile, sampled per vertex.
  engine::MaskImage masks(64, 64, 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      masks.at((x < 32 ? 0 : 1) + (y < 32 ? 0 : 2), x, y) = 1.0f;
  const Eigen::MatrixXf r =
      engine::vertexRegionWeights(engine::vertexMaskSampling(rig.neutral, rig.paintable_faces), masks);
  engine::LocalizedBlend blend(rig, r);
  Eigen::MatrixXf w(4, 4);
  w << 1.0f, 0.0f, 0.3f, 0.0f, //
      0.0f, 1.0f, 0.0f, 0.7f,  //
      0.5f, 0.5f, 0.5f, 0.5f,  //
      0.2f, 0.0f, 1.0f, 0.0f;
  Mesh::RowsX3f out(rig.vertexCount(), 3);
  blend.evaluate(w, out);
  EXPECT_LT((out - naiveBlend(rig, r, w)).cwiseAbs().maxCoeff(), 1e-4f);
  // The blend is localized: with only region 0 weighting eyeBlink_L, a left-eye-lid vertex moved by eyeBlink_L
  // (x > 0) gets region 1's weights (u > 0.5), so it does not blink.
  Eigen::MatrixXf blink_region0 = Eigen::MatrixXf::Zero(4, 4);
  blink_region0(0, 1) = 1.0f;
  blend.evaluate(blink_region0, out);
  const Mesh::RowsX3f& delta = rig.shapes[1].delta;
  int checked = 0;
  for (int v = 0; v <= 9408; ++v) {
    if (delta.row(v).norm() < 0.5f || r(v, 0) > 0.0f || r(v, 2) > 0.0f) continue;
    EXPECT_LT((out.row(v) - rig.neutral.V.row(v)).norm(), 1e-6f) << v;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

} // namespace
