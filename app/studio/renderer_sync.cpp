#include "renderer_sync.h"

#include <utility>

namespace studio {

void RendererSync::forget() {
  *this = RendererSync{};
}

engine::Status RendererSync::rig(render::Renderer& renderer, const Document& doc, std::uint64_t document) {
  if (rig_ == document) return engine::Status::success();
  // Another document: every cache on the renderer, and every revision seen, belongs to the old one.
  forget();
  rig_ = document;
  return renderer.setRig(doc.rig, doc.normals, doc.shape_normals);
}

void RendererSync::masks(render::Renderer& renderer, const engine::MaskImage& shown,
                         const MaskTextureRevision& revision, const Document& doc) {
  if (mask_texture_ != revision) {
    renderer.updateMask(shown, {0, 0, shown.width, shown.height});
    mask_texture_ = revision;
    masks_ = doc.revisions().masks;
    return;
  }
  // (while a preview is shown, the document's changed texels wait: they go up with the whole image at its end)
  if (revision.preview != 0) return;
  const engine::TexelRect changed = doc.maskChangeSince(masks_);
  masks_ = doc.revisions().masks;
  if (!changed.empty()) renderer.updateMask(doc.masks.image, changed);
}

void RendererSync::regionWeights(render::Renderer& renderer, const Eigen::MatrixXf& vertex_weights,
                                 std::uint64_t revision) {
  if (region_weights_ == revision) return;
  renderer.setRegionWeights(vertex_weights);
  region_weights_ = revision;
}

bool RendererSync::frameWeightsStale(const FrameWeightsRevision& revision) const {
  return frame_weights_ != revision;
}

void RendererSync::frameWeights(render::Renderer& renderer, const Eigen::MatrixXf& weights,
                                const FrameWeightsRevision& revision) {
  if (!frameWeightsStale(revision)) return;
  renderer.setFrameWeights(weights);
  frame_weights_ = revision;
}

void RendererSync::regionStyles(render::Renderer& renderer, const RegionStylesRevision& revision,
                                const std::function<std::vector<render::RegionStyle>()>& make) {
  if (styles_ == revision) return;
  renderer.setRegionStyles(make());
  styles_ = revision;
}

void RendererSync::markerDots(render::Renderer& renderer, const MarkerDotsRevision& revision,
                              const std::function<std::vector<render::MarkerDot>()>& make) {
  if (markers_ == revision) return;
  renderer.setMarkers(make());
  markers_ = revision;
}

void RendererSync::cells(render::Renderer& renderer, const engine::MarkerCells& cells, std::uint64_t revision) {
  if (cells_ == revision) return;
  renderer.setCells(cells);
  cells_ = revision;
  cell_values_.reset();
}

void RendererSync::cellValues(render::Renderer& renderer, std::vector<float> values) {
  if (cell_values_ == values) return;
  renderer.setCellValues(values);
  cell_values_ = std::move(values);
}

bool RendererSync::compareWeightsStale(const CompareWeightsRevision& revision) const {
  return compare_weights_ != revision;
}

void RendererSync::compareWeights(render::Renderer& renderer, const Eigen::MatrixXf& weights,
                                  const CompareWeightsRevision& revision) {
  if (!compareWeightsStale(revision)) return;
  renderer.setCompareFrameWeights(weights);
  compare_weights_ = revision;
}

} // namespace studio
