#pragma once
// Renderer: the narrow interface between the studio and the GPU. The studio pushes engine data when its dirty flags
// say so (once per frame at most) and asks for the two views as textures; GlRenderer implements it with OpenGL 3.3
// core, MockRenderer records the calls so the frame path runs in tests without a GL context.
#include <Eigen/Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "engine/core/texel_rect.h"
#include "engine/mask/marker_cells.h"
#include "engine/mask/mask_image.h"
#include "engine/project/rig.h"

namespace render {

// How one region is drawn.
struct RegionStyle {
  glm::vec3 colour{1.0f, 0.5f, 0.2f}; // linear RGB in [0, 1]
  bool visible = true;                // false: hidden (or another region is soloed)
};

// A marker to draw: where it sits on the surface (a paintable triangle and barycentric coordinates, so it follows the
// blend) and its colour. `uv` places it in the UV view.
struct MarkerDot {
  glm::ivec3 corners{0, 0, 0}; // position indices of the triangle's corners
  glm::vec3 barycentric{1.0f, 0.0f, 0.0f};
  glm::vec2 uv{0.0f, 0.0f};
  glm::vec3 colour{1.0f, 1.0f, 1.0f};
  // Its colour in the left (compare, global) pane of a side-by-side viewport: the same as `colour` except where the
  // colour says something about the solve (residual heat: the global solve's own fit).
  glm::vec3 compare_colour{1.0f, 1.0f, 1.0f};
  bool highlighted = false; // selected or hovered: drawn larger
};

// One 3D viewport image.
struct ViewportRequest {
  int width = 0, height = 0;  // pixels, >= 1
  glm::mat4 view{1.0f};       // model -> camera
  glm::mat4 projection{1.0f}; // camera -> clip
  glm::vec3 eye{0.0f};        // camera position in model space (lighting)
  float mask_opacity = 0.6f;  // [0, 1] strength of the region-colour overlay
  bool wireframe = false;     // overlay the triangle edges
  bool show_markers = true;
  float marker_size_px = 9.0f; // point-sprite diameter
  glm::vec3 background{0.13f, 0.135f, 0.145f};
  // Two panes sharing the camera (the paper's Figure 2): the left half blends with the compare weights
  // (setCompareFrameWeights, the global solve), the right half with the frame weights. `projection` is then the
  // projection of one pane (aspect = (width / 2) / height).
  bool side_by_side = false;
};

// One UV-view image: the unit square [0,1]^2 mapped to pixels by ndc = uv * scale + offset.
struct UvViewRequest {
  int width = 0, height = 0; // pixels, >= 1
  glm::vec2 uv_to_ndc_scale{2.0f, 2.0f};
  glm::vec2 uv_to_ndc_offset{-1.0f, -1.0f};
  float mask_opacity = 0.6f;
  bool show_wireframe = true;
  bool show_markers = true;
  float marker_size_px = 8.0f;
  // Voronoi cell view: each marker's cell (setCells) filled by its value (setCellValues) from dark to cell_colour,
  // with the cell borders drawn, over the masks.
  bool show_cells = false;
  glm::vec3 cell_colour{1.0f, 0.6f, 0.2f};
  float cell_opacity = 0.85f; // [0, 1]
};

class Renderer {
public:
  virtual ~Renderer() = default;

  // Sets the rig (neutral, shape deltas, UV layout); called once per loaded project. Resets everything else.
  // @param[in] rig      the loaded rig (#V vertices, #S shapes, paintable_faces)
  // @param[in] normals  #V by 3 unit normals of the neutral
  // @param[in] shape_normals  #S normal deltas (#V by 3 each): normals of neutral + delta_i minus `normals`
  // @param[out] error   why it failed (e.g. the rig exceeds GL_MAX_TEXTURE_BUFFER_SIZE)
  // @return false on failure; the renderer then draws nothing
  virtual bool setRig(const engine::Rig& rig, const engine::Mesh::RowsX3f& normals,
                      const std::vector<engine::Mesh::RowsX3f>& shape_normals, std::string* error) = 0;
  // Per-vertex region weights r_k(v): #V by #K, each row sums to 1. Called when the masks changed.
  virtual void setRegionWeights(const Eigen::MatrixXf& region_weights) = 0;
  // This frame's shape weights: #K by #S, w(k, i) = weight of shape i in region k.
  virtual void setFrameWeights(const Eigen::MatrixXf& weights) = 0;
  // The weights of the left pane in side-by-side views (the global solve, the same row in every region): #K by #S.
  virtual void setCompareFrameWeights(const Eigen::MatrixXf& weights) = 0;
  // Re-uploads texels of the mask texture. When the mask's size or #regions changed since the last call the whole
  // texture is reallocated and `rect` is ignored.
  // @param[in] mask  normalized masks
  // @param[in] rect  texels that changed (empty: nothing to do unless the size changed)
  virtual void updateMask(const engine::MaskImage& mask, const engine::TexelRect& rect) = 0;
  // Region colours and visibility, #K entries (at most 32 are drawn).
  virtual void setRegionStyles(const std::vector<RegionStyle>& styles) = 0;
  // The markers to draw in both views.
  virtual void setMarkers(const std::vector<MarkerDot>& markers) = 0;
  // The marker cells for the UV view's cell overlay (uploaded when the markers moved or the resolution changed).
  virtual void setCells(const engine::MarkerCells& cells) = 0;
  // One value in [0, 1] per marker of the cells: what the cell overlay shows (m_k(q) of the selected region).
  virtual void setCellValues(const std::vector<float>& values) = 0;

  // Renders the 3D view offscreen. @return the colour texture's GL name (0 if nothing could be drawn)
  virtual std::uintptr_t renderViewport(const ViewportRequest& request) = 0;
  // Renders the UV view offscreen. @return the colour texture's GL name (0 if nothing could be drawn)
  virtual std::uintptr_t renderUvView(const UvViewRequest& request) = 0;
};

} // namespace render
