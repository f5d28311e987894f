#include "render/gl_renderer.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>
#include <set>
#include <unordered_map>
#include <utility>

namespace render {
namespace {

// Texture units, fixed for every program.
constexpr int kMaskUnit = 0, kNeutralUnit = 1, kDeltasUnit = 2, kRegionsUnit = 3, kWeightsUnit = 4, kCellsUnit = 5,
              kCellValuesUnit = 6;
constexpr int kMaxDrawnRegions = 32; // engine::kMaxSuggestedRegions; the shaders declare the same size

// One GL vertex of the head: a (position, UV) corner pair.
struct MeshVertex {
  std::int32_t source; // rig position index
  float u, v;
  float paintable;
};

struct MarkerVertex {
  std::int32_t corners[3];
  float barycentric[3];
  float colour[3];
};

struct UvVertex {
  float u, v;
  float r, g, b;
};

void deleteVertexArray(GLuint& vao, GLuint& vbo) {
  if (vbo != 0) glDeleteBuffers(1, &vbo);
  if (vao != 0) glDeleteVertexArrays(1, &vao);
  vao = vbo = 0;
}

// Creates a VAO and its buffer on first use, binds both and uploads the vertices (the caller sets the attributes).
template <typename Vertex>
void uploadVertexArray(GLuint& vao, GLuint& vbo, const std::vector<Vertex>& vertices) {
  if (vao == 0) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
  }
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.empty() ? nullptr : vertices.data(), GL_DYNAMIC_DRAW);
}

// A VAO with one buffer of UvVertex (location 0: uv, 1: colour).
void makeUvVertexArray(GLuint& vao, GLuint& vbo, const std::vector<UvVertex>& vertices) {
  uploadVertexArray(vao, vbo, vertices);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(UvVertex), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(UvVertex), reinterpret_cast<void*>(2 * sizeof(float)));
  glBindVertexArray(0);
}

// A VAO with one buffer of MarkerVertex (location 0: corners, 1: barycentric, 2: colour).
void makeMarkerVertexArray(GLuint& vao, GLuint& vbo, const std::vector<MarkerVertex>& vertices) {
  uploadVertexArray(vao, vbo, vertices);
  glEnableVertexAttribArray(0);
  glVertexAttribIPointer(0, 3, GL_INT, sizeof(MarkerVertex), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MarkerVertex), reinterpret_cast<void*>(12));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(MarkerVertex), reinterpret_cast<void*>(24));
  glBindVertexArray(0);
}

} // namespace

GlRenderer::~GlRenderer() {
  deleteVertexArray(mesh_vao_, mesh_vbo_);
  if (mesh_ibo_ != 0) glDeleteBuffers(1, &mesh_ibo_);
  deleteVertexArray(marker_vao_, marker_vbo_);
  deleteVertexArray(compare_marker_vao_, compare_marker_vbo_);
  deleteVertexArray(uv_quad_vao_, uv_quad_vbo_);
  deleteVertexArray(uv_lines_vao_, uv_lines_vbo_);
  deleteVertexArray(uv_points_vao_, uv_points_vbo_);
  if (cell_texture_ != 0) glDeleteTextures(1, &cell_texture_);
}

engine::Status GlRenderer::init(const std::filesystem::path& shader_dir) {
  const std::vector<std::string> blend{"blend.glsl"};
  if (engine::Status s = mesh_program_.load(shader_dir, "mesh", "mesh", blend, {"v_position"}); !s) return s;
  if (engine::Status s = marker_program_.load(shader_dir, "markers", "markers", blend); !s) return s;
  if (engine::Status s = uv_program_.load(shader_dir, "uv_view", "uv_view"); !s) return s;
  if (engine::Status s = uv_lines_program_.load(shader_dir, "uv_lines", "uv_lines"); !s) return s;
  // Sampler units never change: set them once.
  for (const GlProgram* program : {&mesh_program_, &marker_program_, &uv_program_}) {
    glUseProgram(program->id());
    glUniform1i(program->uniform("u_mask"), kMaskUnit);
    glUniform1i(program->uniform("u_neutral"), kNeutralUnit);
    glUniform1i(program->uniform("u_deltas"), kDeltasUnit);
    glUniform1i(program->uniform("u_regions"), kRegionsUnit);
    glUniform1i(program->uniform("u_weights"), kWeightsUnit);
  }
  glUseProgram(uv_program_.id());
  glUniform1i(uv_program_.uniform("u_cells"), kCellsUnit);
  glUniform1i(uv_program_.uniform("u_cell_values"), kCellValuesUnit);
  glUseProgram(0);
  // The UV square, as two triangles.
  const std::vector<UvVertex> quad{{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0},
                                   {0, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {0, 1, 0, 0, 0}};
  makeUvVertexArray(uv_quad_vao_, uv_quad_vbo_, quad);
  return engine::Status::success();
}

engine::Status GlRenderer::setRig(const engine::Rig& rig, const engine::Mesh::RowsX3f& normals,
                                  const std::vector<engine::Mesh::RowsX3f>& shape_normals) {
  assert(normals.rows() == rig.vertexCount() && "one normal per vertex");
  assert(static_cast<int>(shape_normals.size()) == rig.shapeCount() && "one normal delta per shape");
  const engine::Mesh& mesh = rig.neutral;
  vertex_count_ = rig.vertexCount();
  shape_count_ = rig.shapeCount();
  region_count_ = 0;
  marker_count_ = 0;
  uv_point_count_ = 0;

  // The deltas buffer is the big one: 2 texels per (vertex, shape). GL 3.3 only promises 65536 texels.
  GLint max_texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  const long long needed = 2LL * vertex_count_ * std::max(shape_count_, 1);
  if (needed > max_texels) {
    const std::string why = "the rig needs " + std::to_string(needed) + " texels of blendshape deltas (" +
                            std::to_string(vertex_count_) + " vertices x " + std::to_string(shape_count_) +
                            " shapes x 2), more than this GPU's GL_MAX_TEXTURE_BUFFER_SIZE " +
                            std::to_string(max_texels);
    vertex_count_ = shape_count_ = 0;
    mesh_index_count_ = 0;
    return engine::Status::failure("", why);
  }

  // [SECTION] Texture buffers: neutral (position, normal) per vertex; (delta, normal delta) per vertex and shape
  std::vector<float> packed(static_cast<size_t>(vertex_count_) * 6);
  for (int v = 0; v < vertex_count_; ++v)
    for (int a = 0; a < 3; ++a) {
      packed[6 * v + a] = mesh.V(v, a);
      packed[6 * v + 3 + a] = normals(v, a);
    }
  neutral_.upload(GL_RGB32F, packed.data(), packed.size());
  packed.assign(static_cast<size_t>(vertex_count_) * shape_count_ * 6, 0.0f);
  for (int v = 0; v < vertex_count_; ++v)
    for (int i = 0; i < shape_count_; ++i) {
      float* out = packed.data() + (static_cast<size_t>(v) * shape_count_ + i) * 6;
      for (int a = 0; a < 3; ++a) {
        out[a] = rig.shapes[i].delta(v, a);
        out[3 + a] = shape_normals[i](v, a);
      }
    }
  deltas_.upload(GL_RGB32F, packed.data(), packed.size());
  std::vector<float> ones(static_cast<size_t>(vertex_count_), 1.0f);
  regions_.upload(GL_R32F, ones.data(), ones.size());
  region_count_ = 1;
  std::vector<float> zeros(static_cast<size_t>(std::max(shape_count_, 1)), 0.0f);
  weights_.upload(GL_R32F, zeros.data(), zeros.size());
  compare_weights_.upload(GL_R32F, zeros.data(), zeros.size());
  const float no_value = 0.0f;
  cell_values_.upload(GL_R32F, &no_value, 1);

  // [SECTION] Unweld: one GL vertex per distinct (position, UV, paintable) corner, since UV seams split positions.
  std::unordered_map<std::uint64_t, std::uint32_t> corner_vertex;
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
  indices.reserve(static_cast<size_t>(mesh.faceCount()) * 3);
  const bool all_paintable = rig.paintable_faces.empty();
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const bool paintable = all_paintable || rig.paintable_faces[f];
    for (int c = 0; c < 3; ++c) {
      const int p = mesh.F(f, c), t = mesh.FUV(f, c);
      const std::uint64_t key =
          ((static_cast<std::uint64_t>(p) << 32) | static_cast<std::uint32_t>(t)) * 2 + (paintable ? 1 : 0);
      auto [it, inserted] = corner_vertex.try_emplace(key, static_cast<std::uint32_t>(vertices.size()));
      if (inserted) vertices.push_back({p, mesh.UV(t, 0), mesh.UV(t, 1), paintable ? 1.0f : 0.0f});
      indices.push_back(it->second);
    }
  }
  gl_vertex_source_.resize(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i)
    gl_vertex_source_[i] = vertices[i].source;
  if (mesh_vao_ == 0) {
    glGenVertexArrays(1, &mesh_vao_);
    glGenBuffers(1, &mesh_vbo_);
    glGenBuffers(1, &mesh_ibo_);
  }
  glBindVertexArray(mesh_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)), vertices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribIPointer(0, 1, GL_INT, sizeof(MeshVertex), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(4));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(12));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  mesh_index_count_ = static_cast<GLsizei>(indices.size());
  mesh_vertex_count_ = static_cast<GLsizei>(vertices.size());

  // [SECTION] UV layout edges of the paintable faces, each drawn once.
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (!all_paintable && !rig.paintable_faces[f]) continue;
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.FUV(f, c), b = mesh.FUV(f, (c + 1) % 3);
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  std::vector<UvVertex> lines;
  lines.reserve(edges.size() * 2);
  for (const auto& [a, b] : edges) {
    lines.push_back({mesh.UV(a, 0), mesh.UV(a, 1), 0.85f, 0.88f, 0.92f});
    lines.push_back({mesh.UV(b, 0), mesh.UV(b, 1), 0.85f, 0.88f, 0.92f});
  }
  makeUvVertexArray(uv_lines_vao_, uv_lines_vbo_, lines);
  uv_line_vertex_count_ = static_cast<GLsizei>(lines.size());
  return engine::Status::success();
}

void GlRenderer::setRegionWeights(const Eigen::MatrixXf& region_weights) {
  assert(region_weights.rows() == vertex_count_ && "r must be #V by #K");
  // Row-major v * #K + k, the layout blend.glsl reads.
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = region_weights;
  regions_.upload(GL_R32F, rows.data(), static_cast<size_t>(rows.size()));
  region_count_ = static_cast<int>(region_weights.cols());
}

void GlRenderer::setFrameWeights(const Eigen::MatrixXf& weights) {
  assert(weights.rows() == region_count_ && weights.cols() == shape_count_ && "w must be #K by #S");
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = weights; // k * #S + i
  weights_.upload(GL_R32F, rows.data(), static_cast<size_t>(rows.size()));
}

void GlRenderer::setCompareFrameWeights(const Eigen::MatrixXf& weights) {
  assert(weights.rows() == region_count_ && weights.cols() == shape_count_ && "w must be #K by #S");
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = weights; // k * #S + i
  compare_weights_.upload(GL_R32F, rows.data(), static_cast<size_t>(rows.size()));
}

void GlRenderer::setCells(const engine::MarkerCells& cells) {
  if (cell_texture_ == 0) glGenTextures(1, &cell_texture_);
  glActiveTexture(GL_TEXTURE0 + kCellsUnit);
  glBindTexture(GL_TEXTURE_2D, cell_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); // integer textures cannot be filtered
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  cell_width_ = cells.width, cell_height_ = cells.height;
  const bool empty = cells.label.empty() || cells.width <= 0 || cells.height <= 0;
  const int no_cell = -1;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32I, empty ? 1 : cells.width, empty ? 1 : cells.height, 0, GL_RED_INTEGER, GL_INT,
               empty ? &no_cell : cells.label.data());
  if (empty) cell_width_ = cell_height_ = 0;
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
}

void GlRenderer::setCellValues(const std::vector<float>& values) {
  const float none = 0.0f;
  cell_values_.upload(GL_R32F, values.empty() ? &none : values.data(), values.empty() ? 1 : values.size());
}

void GlRenderer::updateMask(const engine::MaskImage& mask, const engine::TexelRect& rect) {
  mask_.update(mask, rect);
}

void GlRenderer::setRegionStyles(const std::vector<RegionStyle>& styles) {
  styles_ = styles;
}

void GlRenderer::setMarkers(const std::vector<MarkerDot>& markers) {
  std::vector<MarkerVertex> vertices, compare_vertices;
  std::vector<UvVertex> points;
  vertices.reserve(markers.size());
  for (const MarkerDot& m : markers) {
    MarkerVertex mv{};
    for (int c = 0; c < 3; ++c) {
      mv.corners[c] = std::clamp(m.corners[c], 0, std::max(vertex_count_ - 1, 0));
      mv.barycentric[c] = m.barycentric[c];
      mv.colour[c] = m.colour[c];
    }
    vertices.push_back(mv);
    for (int c = 0; c < 3; ++c)
      mv.colour[c] = m.compare_colour[c];
    compare_vertices.push_back(mv);
    const glm::vec3 colour = m.highlighted ? glm::vec3(1.0f) : m.colour;
    points.push_back({m.uv.x, m.uv.y, colour.r, colour.g, colour.b});
  }
  makeMarkerVertexArray(marker_vao_, marker_vbo_, vertices);
  makeMarkerVertexArray(compare_marker_vao_, compare_marker_vbo_, compare_vertices);
  marker_count_ = static_cast<GLsizei>(vertices.size());
  makeUvVertexArray(uv_points_vao_, uv_points_vbo_, points);
  uv_point_count_ = static_cast<GLsizei>(points.size());
}

void GlRenderer::bindBlendInputs(const GlProgram& program, const TextureBuffer& weights) {
  neutral_.bind(kNeutralUnit);
  deltas_.bind(kDeltasUnit);
  regions_.bind(kRegionsUnit);
  weights.bind(kWeightsUnit);
  glUniform1i(program.uniform("u_shape_count"), shape_count_);
  glUniform1i(program.uniform("u_region_count"), region_count_);
}

void GlRenderer::setRegionUniforms(const GlProgram& program, float mask_opacity) {
  mask_.bind(kMaskUnit);
  const int regions = std::min(mask_.regions(), kMaxDrawnRegions);
  float colours[3 * kMaxDrawnRegions] = {};
  float visible[kMaxDrawnRegions] = {};
  for (int k = 0; k < regions; ++k) {
    const RegionStyle style = k < static_cast<int>(styles_.size()) ? styles_[k] : RegionStyle{};
    colours[3 * k] = style.colour.r, colours[3 * k + 1] = style.colour.g, colours[3 * k + 2] = style.colour.b;
    visible[k] = style.visible ? 1.0f : 0.0f;
  }
  glUniform1i(program.uniform("u_mask_regions"), regions);
  glUniform3fv(program.uniform("u_region_colour"), kMaxDrawnRegions, colours);
  glUniform1fv(program.uniform("u_region_visible"), kMaxDrawnRegions, visible);
  glUniform1f(program.uniform("u_mask_opacity"), mask_opacity);
}

std::uintptr_t GlRenderer::renderViewport(const ViewportRequest& request) {
  assert(request.width >= 1 && request.height >= 1 && "viewport size must be positive");
  if (!mesh_program_.valid() || !viewport_fb_.bind(request.width, request.height)) return 0;
  glClearColor(request.background.r, request.background.g, request.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (mesh_index_count_ > 0) {
    if (request.side_by_side) {
      // Left pane: the compare (global) weights; right pane: this frame's (localized) weights. Same camera.
      const int left = request.width / 2;
      glViewport(0, 0, std::max(left, 1), request.height);
      drawScene(request, compare_weights_, compare_marker_vao_);
      glViewport(left, 0, std::max(request.width - left, 1), request.height);
      drawScene(request, weights_, marker_vao_);
      glViewport(0, 0, request.width, request.height);
    } else {
      drawScene(request, weights_, marker_vao_);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  return viewport_fb_.colorTexture();
}

void GlRenderer::drawScene(const ViewportRequest& request, const TextureBuffer& weights, GLuint markers) {
  const glm::mat4 view_projection = request.projection * request.view;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE); // the mouth and eye slits show back faces
  glDisable(GL_BLEND);
  glUseProgram(mesh_program_.id());
  bindBlendInputs(mesh_program_, weights);
  setRegionUniforms(mesh_program_, request.mask_opacity);
  glUniformMatrix4fv(mesh_program_.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(mesh_program_.uniform("u_eye"), 1, glm::value_ptr(request.eye));
  glUniform3f(mesh_program_.uniform("u_base_colour"), 0.72f, 0.66f, 0.62f);
  glUniform1i(mesh_program_.uniform("u_flat"), 0);
  glBindVertexArray(mesh_vao_);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f); // keep the wireframe pass in front of the surface
  glDrawElements(GL_TRIANGLES, mesh_index_count_, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (request.wireframe) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glUniform1i(mesh_program_.uniform("u_flat"), 1);
    glUniform4f(mesh_program_.uniform("u_flat_colour"), 0.05f, 0.05f, 0.06f, 0.45f);
    glDrawElements(GL_TRIANGLES, mesh_index_count_, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_BLEND);
  }
  if (request.show_markers && marker_count_ > 0) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(marker_program_.id());
    bindBlendInputs(marker_program_, weights);
    glUniformMatrix4fv(marker_program_.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform1f(marker_program_.uniform("u_point_size"), request.marker_size_px);
    glBindVertexArray(markers);
    glDrawArrays(GL_POINTS, 0, marker_count_);
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
}

std::uintptr_t GlRenderer::renderUvView(const UvViewRequest& request) {
  assert(request.width >= 1 && request.height >= 1 && "UV view size must be positive");
  if (!uv_program_.valid() || !uv_fb_.bind(request.width, request.height)) return 0;
  glClearColor(0.09f, 0.095f, 0.105f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  const float to_ndc[4] = {request.uv_to_ndc_scale.x, request.uv_to_ndc_scale.y, request.uv_to_ndc_offset.x,
                           request.uv_to_ndc_offset.y};
  glUseProgram(uv_program_.id());
  setRegionUniforms(uv_program_, request.mask_opacity);
  glUniform4fv(uv_program_.uniform("u_uv_to_ndc"), 1, to_ndc);
  const bool cells = request.show_cells && cell_width_ > 0;
  glUniform1i(uv_program_.uniform("u_show_cells"), cells ? 1 : 0);
  glUniform3fv(uv_program_.uniform("u_cell_colour"), 1, glm::value_ptr(request.cell_colour));
  glUniform1f(uv_program_.uniform("u_cell_opacity"), request.cell_opacity);
  if (cells) {
    glActiveTexture(GL_TEXTURE0 + kCellsUnit);
    glBindTexture(GL_TEXTURE_2D, cell_texture_);
    glActiveTexture(GL_TEXTURE0);
    cell_values_.bind(kCellValuesUnit);
  }
  glBindVertexArray(uv_quad_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glUseProgram(uv_lines_program_.id());
  glUniform4fv(uv_lines_program_.uniform("u_uv_to_ndc"), 1, to_ndc);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (request.show_wireframe && uv_line_vertex_count_ > 0) {
    glUniform1i(uv_lines_program_.uniform("u_round"), 0);
    glUniform1f(uv_lines_program_.uniform("u_alpha"), 0.38f);
    glBindVertexArray(uv_lines_vao_);
    glDrawArrays(GL_LINES, 0, uv_line_vertex_count_);
  }
  if (request.show_markers && uv_point_count_ > 0) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUniform1i(uv_lines_program_.uniform("u_round"), 1);
    glUniform1f(uv_lines_program_.uniform("u_point_size"), request.marker_size_px);
    glBindVertexArray(uv_points_vao_);
    glDrawArrays(GL_POINTS, 0, uv_point_count_);
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  return uv_fb_.colorTexture();
}

bool GlRenderer::captureBlendedPositions(engine::Mesh::RowsX3f& out) {
  if (mesh_vertex_count_ == 0 || !mesh_program_.valid()) return false;
  // Every GL vertex once, as points, with rasterization off: mesh.vert's v_position is the blend.
  GLuint buffer = 0, feedback = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(mesh_vertex_count_) * 3 * sizeof(float), nullptr,
               GL_STATIC_READ);
  glGenTransformFeedbacks(1, &feedback);
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, feedback);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
  glUseProgram(mesh_program_.id());
  bindBlendInputs(mesh_program_, weights_);
  const glm::mat4 identity(1.0f);
  glUniformMatrix4fv(mesh_program_.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(identity));
  glEnable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(mesh_vao_);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, mesh_vertex_count_);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(0);
  std::vector<float> captured(static_cast<size_t>(mesh_vertex_count_) * 3);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(captured.size() * sizeof(float)),
                     captured.data());
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
  glDeleteTransformFeedbacks(1, &feedback);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  glDeleteBuffers(1, &buffer);
  glUseProgram(0);
  // Map GL vertices back to rig positions (all corners of a position carry the same blend).
  out.setZero(vertex_count_, 3);
  for (size_t g = 0; g < gl_vertex_source_.size(); ++g)
    for (int a = 0; a < 3; ++a)
      out(gl_vertex_source_[g], a) = captured[3 * g + a];
  return true;
}

void GlRenderer::readViewport(std::vector<std::uint8_t>& out, int& width, int& height) {
  viewport_fb_.readPixels(out);
  width = viewport_fb_.width();
  height = viewport_fb_.height();
}

void GlRenderer::readUvView(std::vector<std::uint8_t>& out, int& width, int& height) {
  uv_fb_.readPixels(out);
  width = uv_fb_.width();
  height = uv_fb_.height();
}

} // namespace render
