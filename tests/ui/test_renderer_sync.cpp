// RendererSync: each renderer cache is uploaded when the revision of its source moves, and only then; the masks go up
// whole when their source changes and by dirty rectangle otherwise.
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
    const engine::Status status = studio::loadDocument(test_support::writeSample(dir), doc);
    EXPECT_TRUE(status.ok()) << status.text();
  }
  // One frame's mask sync of the document's own masks.
  studio::MaskEdits syncMasks(std::uint64_t replaced = 0) {
    const studio::MaskEdits edits = sync.takeMaskEdits(*doc);
    sync.masks(renderer, doc->masks.image, {0, replaced, doc->masks.image.regions}, doc->masks.image, edits.rect);
    return edits;
  }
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
  std::string error;
  for (int frame = 0; frame < 3; ++frame) {
    EXPECT_TRUE(f.sync.rig(f.renderer, *f.doc, 1, &error)) << error;
    const studio::MaskEdits edits = f.syncMasks();
    EXPECT_FALSE(edits.changed) << "the masks as opened are no edit";
    f.sync.regionWeights(f.renderer, f.doc->vertex_weights, f.doc->mask_weights_revision);
  }
  EXPECT_EQ(f.renderer.rig_calls, 1);
  EXPECT_EQ(f.renderer.mask_calls, 1);
  EXPECT_EQ(f.renderer.mask_texels_uploaded, static_cast<long long>(f.doc->masks.width()) * f.doc->masks.height());
  EXPECT_EQ(f.renderer.region_weight_calls, 1);
  // Another document (generation): everything goes up again.
  EXPECT_TRUE(f.sync.rig(f.renderer, *f.doc, 2, &error));
  f.syncMasks();
  f.sync.regionWeights(f.renderer, f.doc->vertex_weights, f.doc->mask_weights_revision);
  EXPECT_EQ(f.renderer.rig_calls, 2);
  EXPECT_EQ(f.renderer.mask_calls, 2);
  EXPECT_EQ(f.renderer.region_weight_calls, 2);
}

TEST(RendererSync, PaintedTexelsGoUpByTheirRectangleAndAStepIsSeen) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  std::string error;
  f.sync.rig(f.renderer, *f.doc, 1, &error);
  f.syncMasks();
  const long long whole = f.renderer.mask_texels_uploaded;
  studio::PaintTool tool;
  f.paint(tool, false);
  studio::MaskEdits edits = f.syncMasks();
  EXPECT_TRUE(edits.changed);
  EXPECT_FALSE(edits.step_done) << "the stroke is still open";
  ASSERT_FALSE(edits.rect.empty());
  EXPECT_EQ(f.renderer.mask_calls, 2);
  EXPECT_EQ(f.renderer.last_mask_rect.x0, edits.rect.x0);
  EXPECT_EQ(f.renderer.last_mask_rect.y1, edits.rect.y1);
  EXPECT_LT(f.renderer.mask_texels_uploaded - whole, whole / 4) << "a partial upload";
  // Releasing pushes the undo step; undo reports its rectangle.
  f.paint(tool, true);
  edits = f.syncMasks();
  EXPECT_TRUE(edits.step_done);
  ASSERT_TRUE(f.doc->undo.undo());
  edits = f.syncMasks();
  EXPECT_TRUE(edits.step_done);
  EXPECT_FALSE(edits.rect.empty());
  // Nothing new: nothing goes up.
  const int calls = f.renderer.mask_calls;
  edits = f.syncMasks();
  EXPECT_FALSE(edits.changed);
  EXPECT_EQ(f.renderer.mask_calls, calls);
  // A whole replacement (an accepted suggestion, recovered masks) reports no rectangle: its revision says it.
  f.syncMasks(1);
  EXPECT_EQ(f.renderer.mask_calls, calls + 1);
  EXPECT_EQ(f.renderer.last_mask_rect.width(), f.doc->masks.width());
}

TEST(RendererSync, APreviewShowsItsMasksAndTheDocumentsComeBackWhole) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  std::string error;
  f.sync.rig(f.renderer, *f.doc, 1, &error);
  f.syncMasks();
  engine::MaskImage suggested = f.doc->masks.image;
  f.sync.masks(f.renderer, suggested, {7, 0, suggested.regions}, f.doc->masks.image, {});
  EXPECT_EQ(f.renderer.mask_calls, 2);
  // The document's edits during the preview wait for its end.
  f.sync.masks(f.renderer, suggested, {7, 0, suggested.regions}, f.doc->masks.image, {0, 0, 8, 8});
  EXPECT_EQ(f.renderer.mask_calls, 2);
  f.syncMasks();
  EXPECT_EQ(f.renderer.mask_calls, 3);
  EXPECT_EQ(f.renderer.last_mask_rect.width(), f.doc->masks.width()) << "the document's masks, whole";
}

TEST(RendererSync, FrameWeightsStylesAndMarkersFollowTheirRevisions) {
  SyncFixture f;
  ASSERT_NE(f.doc, nullptr);
  std::string error;
  f.sync.rig(f.renderer, *f.doc, 1, &error);
  const Eigen::MatrixXf weights = Eigen::MatrixXf::Zero(f.doc->regionCount(), f.doc->rig.shapeCount());
  studio::FrameWeightsRevision frame{1, 0, f.doc->mask_weights_revision, 0};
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
