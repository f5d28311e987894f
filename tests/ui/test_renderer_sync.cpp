// RendererSync: each renderer cache is uploaded when the revision of its source moves, and only then; the masks go up
// whole when their source changes and otherwise by the rectangle the session reports changed since the last upload
// (ProjectSession::maskChangeSince).
#include <gtest/gtest.h>

#include <memory>

#include "document.h"
#include "render/mock_renderer.h"
#include "renderer_sync.h"
#include "studio_test_support.h"
#include "tools/paint_tool.h"

namespace {

struct SyncFixture {
  test_support::TempDir dir;
  std::unique_ptr<studio::Document> doc;
  render::MockRenderer renderer;
  studio::RendererSync sync;

  SyncFixture() {
    const engine::Status status = engine::openProjectSession(test_support::writeSample(dir), doc);
    EXPECT_TRUE(status.ok()) << status.text();
  }
  // One frame's mask sync of the document's own masks.
  void syncMasks() { sync.masks(renderer, doc->masks.image, {0, doc->masks.image.regions}, *doc); }
  // A short stroke across the middle of the layout, as the UV view feeds it.
  void paint(studio::PaintTool& tool, bool release) {
    engine::Brush brush;
    brush.radius = 0.03f;
    for (float u = 0.40f; u <= 0.46f; u += 0.02f)
      EXPECT_TRUE(tool.input(*doc, brush, false, true, {true, glm::vec2(u, 0.55f), -1, 1.0 / 60.0}).ok());
    if (release) tool.input(*doc, brush, false, true, {});
  }
};

TEST(RendererSync, UploadsTheRigAndTheWholeMasksOncePerDocument) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  for (int frame = 0; frame < 3; ++frame) {
    const engine::Status status = f.sync.rig(f.renderer, *f.doc, 1);
    EXPECT_TRUE(status.ok()) << status.text();
    f.syncMasks(); // the masks as opened are no edit: after the first upload, nothing goes up
    f.sync.regionWeights(f.renderer, f.doc->vertex_weights, f.doc->revisions().mask_weights);
  }
  EXPECT_EQ(f.renderer.rig_calls, 1);
  EXPECT_EQ(f.renderer.mask_calls, 1);
  EXPECT_EQ(f.renderer.mask_texels_uploaded, static_cast<long long>(f.doc->masks.width()) * f.doc->masks.height());
  EXPECT_EQ(f.renderer.region_weight_calls, 1);
  // Another document (generation): everything goes up again.
  EXPECT_TRUE(f.sync.rig(f.renderer, *f.doc, 2).ok());
  f.syncMasks();
  f.sync.regionWeights(f.renderer, f.doc->vertex_weights, f.doc->revisions().mask_weights);
  EXPECT_EQ(f.renderer.rig_calls, 2);
  EXPECT_EQ(f.renderer.mask_calls, 2);
  EXPECT_EQ(f.renderer.region_weight_calls, 2);
}

TEST(RendererSync, PaintedTexelsGoUpByTheSessionsRectangle) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  f.sync.rig(f.renderer, *f.doc, 1);
  f.syncMasks();
  const long long whole = f.renderer.mask_texels_uploaded;
  std::uint64_t seen = f.doc->revisions().masks;
  const std::uint64_t steps = f.doc->revisions().steps;
  studio::PaintTool tool;
  f.paint(tool, false);
  const engine::TexelRect painted = f.doc->maskChangeSince(seen);
  ASSERT_FALSE(painted.empty());
  EXPECT_EQ(f.doc->revisions().steps, steps) << "the stroke is still open";
  f.syncMasks();
  EXPECT_EQ(f.renderer.mask_calls, 2);
  EXPECT_EQ(f.renderer.last_mask_rect.x0, painted.x0);
  EXPECT_EQ(f.renderer.last_mask_rect.y1, painted.y1);
  EXPECT_LT(f.renderer.mask_texels_uploaded - whole, whole / 4) << "a partial upload";
  // Releasing pushes the undo step; undo reports its rectangle, which goes up.
  f.paint(tool, true);
  EXPECT_GT(f.doc->revisions().steps, steps);
  f.syncMasks();
  seen = f.doc->revisions().masks;
  ASSERT_TRUE(f.doc->undo.undo());
  const engine::TexelRect undone = f.doc->maskChangeSince(seen);
  EXPECT_FALSE(undone.empty());
  int calls = f.renderer.mask_calls;
  f.syncMasks();
  EXPECT_EQ(f.renderer.mask_calls, calls + 1);
  EXPECT_EQ(f.renderer.last_mask_rect.x0, undone.x0);
  EXPECT_EQ(f.renderer.last_mask_rect.y1, undone.y1);
  // Nothing new: nothing goes up.
  calls = f.renderer.mask_calls;
  f.syncMasks();
  EXPECT_EQ(f.renderer.mask_calls, calls);
  // A whole replacement (an accepted suggestion, recovered masks) goes up whole: the session reports all of it.
  engine::MaskSet recovered = f.doc->masks;
  ASSERT_TRUE(f.doc->replaceMasks(std::move(recovered), "Recover masks", true).ok());
  f.syncMasks();
  EXPECT_EQ(f.renderer.mask_calls, calls + 1);
  EXPECT_EQ(f.renderer.last_mask_rect.width(), f.doc->masks.width());
  EXPECT_EQ(f.renderer.last_mask_rect.height(), f.doc->masks.height());
}

TEST(RendererSync, APreviewShowsItsMasksAndTheDocumentsComeBackWhole) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  f.sync.rig(f.renderer, *f.doc, 1);
  f.syncMasks();
  engine::MaskImage suggested = f.doc->masks.image;
  f.sync.masks(f.renderer, suggested, {7, suggested.regions}, *f.doc);
  EXPECT_EQ(f.renderer.mask_calls, 2);
  // The document's edits during the preview wait for its end.
  studio::PaintTool tool;
  f.paint(tool, true);
  f.sync.masks(f.renderer, suggested, {7, suggested.regions}, *f.doc);
  EXPECT_EQ(f.renderer.mask_calls, 2);
  f.syncMasks();
  EXPECT_EQ(f.renderer.mask_calls, 3);
  EXPECT_EQ(f.renderer.last_mask_rect.width(), f.doc->masks.width()) << "the document's masks, whole";
}

TEST(RendererSync, FrameWeightsStylesAndMarkersFollowTheirRevisions) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  f.sync.rig(f.renderer, *f.doc, 1);
  const Eigen::MatrixXf weights = Eigen::MatrixXf::Zero(f.doc->regionCount(), f.doc->rig.shapeCount());
  studio::FrameWeightsRevision frame{1, 0, f.doc->revisions().mask_weights, 0};
  EXPECT_TRUE(f.sync.frameWeightsStale(frame));
  f.sync.frameWeights(f.renderer, weights, frame);
  EXPECT_FALSE(f.sync.frameWeightsStale(frame));
  f.sync.frameWeights(f.renderer, weights, frame);
  EXPECT_EQ(f.renderer.frame_weight_calls, 1);
  for (const auto& next : {studio::FrameWeightsRevision{1, 0, frame.mask_weights, 5},
                           studio::FrameWeightsRevision{2, 0, frame.mask_weights, 5},
                           studio::FrameWeightsRevision{2, 1, frame.mask_weights, 5},
                           studio::FrameWeightsRevision{2, 1, frame.mask_weights + 1, 5}}) {
    EXPECT_TRUE(f.sync.frameWeightsStale(next));
    f.sync.frameWeights(f.renderer, weights, next);
  }
  EXPECT_EQ(f.renderer.frame_weight_calls, 5);

  int made = 0;
  auto styles = [&] {
    ++made;
    return std::vector<render::RegionStyle>(2);
  };
  f.sync.regionStyles(f.renderer, {0, 0}, styles);
  f.sync.regionStyles(f.renderer, {0, 0}, styles);
  EXPECT_EQ(made, 1) << "the styles are made only when their revision moved";
  f.sync.regionStyles(f.renderer, {1, 0}, styles);
  f.sync.regionStyles(f.renderer, {1, 3}, styles);
  EXPECT_EQ(made, 3);
  EXPECT_EQ(f.renderer.style_calls, 3);

  int dots = 0;
  auto markers = [&] {
    ++dots;
    return std::vector<render::MarkerDot>(3);
  };
  studio::MarkerDotsRevision revision;
  f.sync.markerDots(f.renderer, revision, markers);
  f.sync.markerDots(f.renderer, revision, markers);
  revision.heat_shown = true; // a value, not only counters, is part of the revision
  f.sync.markerDots(f.renderer, revision, markers);
  revision.moves = 4;
  f.sync.markerDots(f.renderer, revision, markers);
  EXPECT_EQ(dots, 3);
  EXPECT_EQ(f.renderer.marker_count, 3u);
}

} // namespace
