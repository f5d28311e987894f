#pragma once
// MockRenderer: a Renderer that draws nothing and counts what it was asked to do, so the studio's frame path (dirty
// flags, uploads, panels) runs in tests without a GL context (polyscope's mock_opengl engine does the same).
#include <cstdint>

#include "render/renderer.h"

namespace render {

class MockRenderer final : public Renderer {
public:
  engine::Status setRig(const engine::Rig& rig, const engine::Mesh::RowsX3f& normals,
                        const std::vector<engine::Mesh::RowsX3f>& shape_normals) override;
  void setRegionWeights(const Eigen::MatrixXf& region_weights) override;
  void setFrameWeights(const Eigen::MatrixXf& weights) override;
  void setCompareFrameWeights(const Eigen::MatrixXf& weights) override;
  void updateMask(const engine::MaskImage& mask, const engine::TexelRect& rect) override;
  void setRegionStyles(const std::vector<RegionStyle>& styles) override;
  void setMarkers(const std::vector<MarkerDot>& markers) override;
  void setCells(const engine::MarkerCells& cells) override;
  void setCellValues(const std::vector<float>& values) override;
  std::uintptr_t renderViewport(const ViewportRequest& request) override;
  std::uintptr_t renderUvView(const UvViewRequest& request) override;

  // [SECTION] What was asked, for assertions
  int rig_calls = 0, region_weight_calls = 0, frame_weight_calls = 0, mask_calls = 0, style_calls = 0, marker_calls = 0,
      viewport_calls = 0, uv_view_calls = 0;
  int vertex_count = 0, shape_count = 0;
  long long mask_texels_uploaded = 0;  // sum of the uploaded rects' areas
  Eigen::MatrixXf last_frame_weights;  // #K by #S
  Eigen::MatrixXf last_region_weights; // #V by #K
  engine::TexelRect last_mask_rect;
  int mask_width = 0, mask_height = 0, mask_regions = 0;
  std::vector<RegionStyle> last_styles;
  std::size_t marker_count = 0;
  std::vector<MarkerDot> last_markers;
  int compare_weight_calls = 0, cell_calls = 0, cell_value_calls = 0;
  Eigen::MatrixXf last_compare_weights; // #K by #S
  int cells_width = 0, cells_height = 0, cells_markers = 0;
  std::vector<float> last_cell_values;
  ViewportRequest last_viewport;
  UvViewRequest last_uv_view;
};

} // namespace render
