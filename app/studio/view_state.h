#pragma once
// ViewState: the studio's state for its views beyond the tools' own - the ray cast for painting on the 3D mesh, the
// live single-frame re-solve while painting, residual heat, the cell view's hover and the global solve for the
// side-by-side comparison. Caches of engine data; the Document stays the source of truth.
#include <Eigen/Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/project/mesh_ray_cast.h"
#include "engine/solve/frame_resolve.h"
#include "engine/solve/localized_blend.h"
#include "solve_job.h"

namespace studio {

// The Voronoi cell under the mouse in the UV view.
struct CellHover {
  int marker = -1;    // the cell's marker, -1 = no cell (off the layout, or the cell view is off)
  int region = 0;     // the region the cells are coloured by (the brush region)
  float value = 0.0f; // m_region(marker)
};

struct ViewState {
  // [SECTION] Painting on the 3D mesh
  engine::MeshRayCast ray_cast;
  bool ray_cast_built = false;
  // What the ray cast's positions are: pane, frame, mask-weights revision and the weights' source; rebuilt on change.
  std::string ray_surface_key;
  std::unique_ptr<engine::LocalizedBlend> cpu_blend; // the blended surface on the CPU (the GPU draws it)
  std::uint64_t cpu_blend_revision = 0;
  engine::Mesh::RowsX3f blended;

  // [SECTION] Live feedback while painting
  engine::FrameResolve frame_resolve;
  // The setup frame_resolve was built from (held, so a later setup can never reuse its address).
  std::shared_ptr<const engine::RetargetSetup> frame_resolve_setup;
  Eigen::MatrixXf live_weights_frame; // #K by #S for live_frame
  int live_frame = -1;
  std::uint64_t live_mask_revision = 0; // the mask weights the live solve used
  int live_solves = 0;
  double live_ms = 0.0;

  // [SECTION] Residual heat
  Eigen::VectorXf residuals;         // #face markers, mm
  Eigen::VectorXf compare_residuals; // #face markers, mm: the global solve's (side by side), else empty
  float heat_scale = 1.0f;
  // The current frame's fit per region (engine::regionFits: NaN for a region that weights no marker) and their mean:
  // the same quantity as the take's "fit" in the timeline, for this frame
  Eigen::VectorXd region_fits;
  double frame_fit = 0.0;
  bool residuals_dirty = true;
  bool heat_shown = false;                       // the marker colours show the heat
  bool heat_side_by_side = false;                // ... with the global pane's own heat
  int residual_frame = -1, residual_solves = -1; // what the residuals were computed for
  std::uint64_t residual_solve = 0;
  std::uint64_t residuals_revision = 0; // bumped whenever the residuals (and so the heat colours) are recomputed

  // [SECTION] Cell view
  CellHover cell_hover;

  // [SECTION] Global solve for the side-by-side view
  SolveJob compare_job;
  std::optional<SolveResult> compare;
  bool compare_started = false;
  int compare_take = -1;
  std::uint64_t compare_project_revision = 0;
  Eigen::MatrixXf compare_weights;    // #K by #S, of the global solve's current frame
  std::uint64_t compare_revision = 0; // bumped when the global solve lands or is dropped
};

} // namespace studio
