// LiveMaskWeights: after every dab of real strokes (paint, erase, smooth, mirror), the incrementally updated r_k(v)
// and m_k(q) equal a full recomputation (vertexRegionWeights, markerRegionWeights), while touching only the vertices
// and cell runs under the dab.
#include <gtest/gtest.h>

#include <random>

#include "engine/mask/live_mask_weights.h"
#include "engine/mask/marker_cells.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/mask/uv_coverage.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/stroke_undo_scope.h"
#include "engine/project/paintable_faces.h"
#include "engine/sample/sample_head.h"

namespace {

using engine::Mesh;

struct Fixture {
  engine::SampleHead head = engine::makeSampleHead();
  std::vector<bool> paintable;
  engine::VertexMaskSampling sampling;
  engine::MarkerCells cells;
  Mesh::RowsX2f marker_uv;
  engine::MaskImage masks{256, 256, 3};

  Fixture() {
    EXPECT_TRUE(engine::paintableFaces(head.neutral, {"M_Face"}, "sample", paintable).ok());
    sampling = engine::vertexMaskSampling(head.neutral, paintable);
    // 40 markers at paintable face corners, and one far outside the layout (an empty cell).
    std::mt19937 rng(3);
    std::vector<int> faces;
    for (int f = 0; f < head.neutral.faceCount(); ++f)
      if (paintable[f]) faces.push_back(f);
    marker_uv.resize(41, 2);
    for (int q = 0; q < 40; ++q)
      marker_uv.row(q) = head.neutral.UV.row(head.neutral.FUV(faces[rng() % faces.size()], 0));
    marker_uv.row(40) << 0.999f, 0.001f;
    cells = engine::markerCells(engine::uvCoverage(head.neutral, paintable, masks.width, masks.height), marker_uv);
    for (int y = 0; y < masks.height; ++y)
      for (int x = 0; x < masks.width; ++x)
        for (int k = 0; k < masks.regions; ++k)
          masks.at(k, x, y) = 0.2f + (k == (x * 3 / masks.width) ? 1.0f : 0.0f);
    masks.normalize();
  }
};

void expectEqualWeights(const Fixture& f, const engine::LiveMaskWeights& live, const char* when) {
  const Eigen::MatrixXf r = engine::vertexRegionWeights(f.sampling, f.masks);
  const Eigen::MatrixXf m = engine::markerRegionWeights(f.cells, f.masks, f.marker_uv);
  EXPECT_EQ((live.vertexWeights() - r).cwiseAbs().maxCoeff(), 0.0f) << when << ": same bilinear samples";
  EXPECT_LT((live.markerWeights() - m).cwiseAbs().maxCoeff(), 2e-6f) << when;
}

TEST(LiveMaskWeights, ResetEqualsTheFullComputation) {
  Fixture f;
  engine::LiveMaskWeights live;
  live.reset(f.sampling, f.cells, f.masks, f.marker_uv);
  ASSERT_TRUE(live.valid());
  EXPECT_EQ(live.vertexWeights().rows(), f.head.neutral.vertexCount());
  EXPECT_EQ(live.markerWeights().rows(), 41);
  expectEqualWeights(f, live, "reset");
  EXPECT_FALSE(live.update(f.masks, {})) << "an empty rect changes nothing";
}

TEST(LiveMaskWeights, EveryDabOfRealStrokesMatchesAFullRecompute) {
  Fixture f;
  engine::LiveMaskWeights live;
  live.reset(f.sampling, f.cells, f.masks, f.marker_uv);
  engine::MaskPainter painter(&f.masks);
  engine::MaskUndoStack undo;
  const int vertices = f.head.neutral.vertexCount(), runs = static_cast<int>(f.cells.runs.size());
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.05f, 0.95f);
  const engine::BrushMode modes[] = {engine::BrushMode::kPaint, engine::BrushMode::kErase, engine::BrushMode::kSmooth};
  int most_vertices = 0, most_runs = 0;
  for (int stroke = 0; stroke < 6; ++stroke) {
    engine::Brush brush;
    brush.mode = modes[stroke % 3];
    brush.region = stroke % f.masks.regions;
    brush.radius = 0.03f;
    brush.strength = 0.9f;
    ASSERT_TRUE(painter.setMirror(stroke == 4).ok());
    engine::StrokeUndoScope scope(painter, &undo, brush);
    ASSERT_TRUE(scope.status().ok());
    Eigen::Vector2f at(unit(rng), unit(rng));
    for (int i = 0; i < 8; ++i) {
      engine::StrokeSample sample;
      sample.uv = at;
      sample.time = 0.01 * i;
      ASSERT_TRUE(scope.addSamples({&sample, 1}).ok());
      ASSERT_TRUE(live.update(f.masks, painter.takeDirtyRect()));
      most_vertices = std::max(most_vertices, live.lastVertices());
      most_runs = std::max(most_runs, live.lastRuns());
      expectEqualWeights(f, live, "after a dab");
      at += Eigen::Vector2f(0.01f, 0.004f);
    }
    scope.endStroke();
    live.update(f.masks, painter.takeDirtyRect());
    expectEqualWeights(f, live, "after the stroke");
  }
  // Incremental: a dab of radius 0.03 touches a few percent of the vertices and runs (mirror doubles the rect).
  EXPECT_LT(most_vertices, vertices / 3) << most_vertices << " of " << vertices;
  EXPECT_LT(most_runs, runs / 3) << most_runs << " of " << runs;
  // Undo reports its rect through the stack: the tracker follows it too.
  ASSERT_TRUE(undo.undo());
  live.update(f.masks, undo.takeDirtyRect());
  expectEqualWeights(f, live, "after undo");
}

} // namespace
