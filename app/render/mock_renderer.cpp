#include "render/mock_renderer.h"

namespace render {

engine::Status MockRenderer::setRig(const engine::Rig& rig, const engine::Mesh::RowsX3f& normals,
                                    const std::vector<engine::Mesh::RowsX3f>& shape_normals) {
  ++rig_calls;
  vertex_count = rig.vertexCount();
  shape_count = rig.shapeCount();
  // The same preconditions the GL renderer relies on, so a studio bug fails here too.
  if (normals.rows() != rig.vertexCount() || static_cast<int>(shape_normals.size()) != rig.shapeCount())
    return engine::Status::failure("", "the normals or normal deltas do not fit the rig");
  return engine::Status::success();
}

void MockRenderer::setRegionWeights(const Eigen::MatrixXf& region_weights) {
  ++region_weight_calls;
  last_region_weights = region_weights;
}

void MockRenderer::setFrameWeights(const Eigen::MatrixXf& weights) {
  ++frame_weight_calls;
  last_frame_weights = weights;
}

void MockRenderer::setCompareFrameWeights(const Eigen::MatrixXf& weights) {
  ++compare_weight_calls;
  last_compare_weights = weights;
}

void MockRenderer::setCells(const engine::MarkerCells& cells) {
  ++cell_calls;
  cells_width = cells.width, cells_height = cells.height, cells_markers = cells.marker_count;
}

void MockRenderer::setCellValues(const std::vector<float>& values) {
  ++cell_value_calls;
  last_cell_values = values;
}

void MockRenderer::updateMask(const engine::MaskImage& mask, const engine::TexelRect& rect) {
  ++mask_calls;
  if (mask.width != mask_width || mask.height != mask_height || mask.regions != mask_regions) {
    // reallocation uploads everything
    mask_width = mask.width, mask_height = mask.height, mask_regions = mask.regions;
    mask_texels_uploaded += static_cast<long long>(mask.width) * mask.height;
    last_mask_rect = {0, 0, mask.width, mask.height};
    return;
  }
  mask_texels_uploaded += static_cast<long long>(rect.width()) * rect.height();
  last_mask_rect = rect;
}

void MockRenderer::setRegionStyles(const std::vector<RegionStyle>& styles) {
  ++style_calls;
  last_styles = styles;
}

void MockRenderer::setMarkers(const std::vector<MarkerDot>& markers) {
  ++marker_calls;
  marker_count = markers.size();
  last_markers = markers;
}

std::uintptr_t MockRenderer::renderViewport(const ViewportRequest& request) {
  ++viewport_calls;
  last_viewport = request;
  return 0;
}

std::uintptr_t MockRenderer::renderUvView(const UvViewRequest& request) {
  ++uv_view_calls;
  last_uv_view = request;
  return 0;
}

} // namespace render
