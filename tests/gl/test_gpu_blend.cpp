// (d) The GPU localized blend (shaders/blend.glsl, read back by transform feedback) matches engine::LocalizedBlend.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "document.h"
#include "engine/solve/localized_blend.h"
#include "gl_test_context.h"
#include "render/gl_renderer.h"
#include "render/shader_directory.h"
#include "studio_test_support.h"

namespace {

TEST(GpuBlend, MatchesTheCpuLocalizedBlend) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  std::unique_ptr<studio::Document> doc;
  const engine::Status status = studio::loadDocument(test_support::writeSample(dir), doc);
  ASSERT_TRUE(status.ok()) << status.text();
  const engine::Rig& rig = doc->rig;
  render::GlRenderer renderer;
  std::string error;
  ASSERT_TRUE(renderer.init(render::shaderDirectory(), &error)) << error;
  ASSERT_TRUE(renderer.setRig(rig, doc->normals, doc->shape_normals, &error)) << error;
  renderer.setRegionWeights(doc->vertex_weights);

  // Vertices of no triangle are never drawn, so they cannot be read back.
  std::vector<bool> used(static_cast<size_t>(rig.vertexCount()), false);
  for (int f = 0; f < rig.neutral.faceCount(); ++f)
    for (int c = 0; c < 3; ++c)
      used[rig.neutral.F(f, c)] = true;

  engine::LocalizedBlend cpu(rig, doc->vertex_weights);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float tolerance = 1e-4f * doc->headSize();
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::MatrixXf w(doc->regionCount(), rig.shapeCount());
    for (int k = 0; k < w.rows(); ++k)
      for (int i = 0; i < w.cols(); ++i)
        w(k, i) = trial == 0 ? 0.0f : unit(random);
    renderer.setFrameWeights(w);
    engine::Mesh::RowsX3f gpu, expected(rig.vertexCount(), 3);
    ASSERT_TRUE(renderer.captureBlendedPositions(gpu));
    cpu.evaluate(w, expected);
    float worst = 0.0f;
    int worst_vertex = -1;
    for (int v = 0; v < rig.vertexCount(); ++v) {
      if (!used[v]) continue;
      const float d = (gpu.row(v) - expected.row(v)).cwiseAbs().maxCoeff();
      if (d > worst) worst = d, worst_vertex = v;
    }
    std::printf("trial %d: GPU vs CPU max |diff| %.3g (tolerance %.3g, head size %.3g)\n", trial, worst, tolerance,
                doc->headSize());
    EXPECT_LE(worst, tolerance) << "trial " << trial << ": vertex " << worst_vertex << " GPU (" << gpu.row(worst_vertex)
                                << ") vs CPU (" << expected.row(worst_vertex) << ")";
    // The blend must actually move the head for random weights (not a trivially equal pair of neutrals).
    if (trial > 0) {
      EXPECT_GT((expected - rig.neutral.V).cwiseAbs().maxCoeff(), 100.0f * tolerance);
    }
  }
}

} // namespace
