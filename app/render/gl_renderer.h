#pragma once
// GlRenderer: the OpenGL 3.3 core Renderer. The localized blend runs in the vertex shader (shaders/blend.glsl):
// deltas, neutral, r_k(v) and this frame's w_k(i) live in texture buffers; the masks in a 2D texture array.
// Both views render into offscreen framebuffers whose textures the UI shows (and tests read back).
#include <epoxy/gl.h>
#include <filesystem>
#include <memory>

#include "render/framebuffer.h"
#include "render/gl_program.h"
#include "render/mask_texture.h"
#include "render/renderer.h"
#include "render/texture_buffer.h"

namespace render {

class GlRenderer final : public Renderer {
public:
  GlRenderer() = default;
  ~GlRenderer() override;

  // Loads the shader programs. Needs a current OpenGL 3.3 core context (which must outlive the renderer).
  // @param[in] shader_dir  folder with the .vert/.frag files (shaderDirectory())
  // @return ok, or the failing shader's name, GLSL version and driver log (it is also printed to stderr)
  engine::Status init(const std::filesystem::path& shader_dir);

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

  // [SECTION] Read-back for tests and screenshots
  // The GPU-blended positions of every rig vertex (transform feedback of mesh.vert with the current weights).
  // @param[out] out  #V by 3
  // @return false if no rig is set
  bool captureBlendedPositions(engine::Mesh::RowsX3f& out);
  // The last rendered images: width * height * 4 bytes RGBA, row 0 = top.
  void readViewport(std::vector<std::uint8_t>& out, int& width, int& height);
  void readUvView(std::vector<std::uint8_t>& out, int& width, int& height);

private:
  void bindBlendInputs(const GlProgram& program, const TextureBuffer& weights);
  // The head (and markers, wireframe) into the bound framebuffer's current glViewport.
  // @param[in] markers  the marker vertex array to draw (marker_vao_, or compare_marker_vao_ for the left pane)
  void drawScene(const ViewportRequest& request, const TextureBuffer& weights, GLuint markers);
  void setRegionUniforms(const GlProgram& program, float mask_opacity);

  GlProgram mesh_program_, marker_program_, uv_program_, uv_lines_program_;
  Framebuffer viewport_fb_, uv_fb_;
  MaskTexture mask_;
  TextureBuffer neutral_, deltas_, regions_, weights_, compare_weights_;
  // [SECTION] Cell overlay: marker labels (R32I, row 0 = the top row, -1 = no cell) and one value per marker.
  GLuint cell_texture_ = 0;
  int cell_width_ = 0, cell_height_ = 0;
  TextureBuffer cell_values_;
  int vertex_count_ = 0, shape_count_ = 0, region_count_ = 0;

  // [SECTION] Geometry
  GLuint mesh_vao_ = 0, mesh_vbo_ = 0, mesh_ibo_ = 0;
  GLsizei mesh_index_count_ = 0, mesh_vertex_count_ = 0;
  std::vector<int> gl_vertex_source_; // GL vertex -> rig position index
  GLuint marker_vao_ = 0, marker_vbo_ = 0;
  GLuint compare_marker_vao_ = 0, compare_marker_vbo_ = 0; // the same markers in their compare colours
  GLsizei marker_count_ = 0;
  GLuint uv_quad_vao_ = 0, uv_quad_vbo_ = 0;
  GLuint uv_lines_vao_ = 0, uv_lines_vbo_ = 0;
  GLsizei uv_line_vertex_count_ = 0;
  GLuint uv_points_vao_ = 0, uv_points_vbo_ = 0;
  GLsizei uv_point_count_ = 0;

  std::vector<RegionStyle> styles_;
};

} // namespace render
