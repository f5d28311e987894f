#pragma once
// Document: the open project and everything derived from it that the studio shows and edits. The engine objects are
// the single source of truth (masks, painter, undo); the renderer only holds caches of them.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/marker_cells.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/region_influence.h"
#include "engine/mask/uv_coverage.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"

namespace studio {

// Where a face marker sits on the neutral surface: the paintable triangle containing its UV.
struct MarkerSurfacePoint {
  int face = -1; // triangle index, -1 when the marker has no UV on the layout
  Eigen::Vector3f barycentric = Eigen::Vector3f(1, 0, 0);
};

struct Document {
  engine::Project project;
  engine::Rig rig;
  engine::MaskSet masks;                        // region_names + the normalized image the painter edits
  std::unique_ptr<engine::MaskPainter> painter; // paints masks.image
  engine::MaskUndoStack undo;

  // [SECTION] Derived from the rig (fixed while the project is open)
  engine::Mesh::RowsX3f normals;                    // #V by 3, neutral
  std::vector<engine::Mesh::RowsX3f> shape_normals; // #S normal deltas
  engine::VertexMaskSampling sampling;
  engine::ShapeMotion shape_motion; // |delta_i(v)| at the paintable vertices, for the region influence
  engine::UvCoverage coverage;      // at the masks' resolution
  Eigen::Vector3f bounds_min = Eigen::Vector3f::Zero(), bounds_max = Eigen::Vector3f::Zero();

  // [SECTION] Derived from the markers (recomputed when a marker's UV changes)
  bool markers_complete = false;   // every face marker has a UV
  engine::Mesh::RowsX2f marker_uv; // #face markers by 2 (0 where unknown)
  engine::MarkerCells cells;
  std::vector<MarkerSurfacePoint> marker_points; // #face markers

  // [SECTION] Derived from the masks (recomputed after every paint step, see refreshMaskWeights)
  Eigen::MatrixXf vertex_weights;          // #V by #K, r_k(v)
  Eigen::MatrixXf marker_weights;          // #face markers by #K, m_k(q)
  Eigen::MatrixXd influence;               // #K by #S region influence I(k, i) of the masks as painted
  solver::ShapeMask solved_shapes;         // #S by #K: the shapes each region solves (min_influence, the lists)
  std::uint64_t mask_weights_revision = 0; // bumped whenever the ones above change

  // [SECTION] Mask files that could not be read at open (missing, corrupt, another size): the region opened empty.
  // A save does not overwrite such a file unless the region was painted (the studio erases its name here then).
  std::vector<std::string> unreadable_masks; // region names
  std::vector<std::string> mask_warnings;    // one message per unreadable file, naming it and saying what happens

  // Bumped when the project's basis poses or marker UVs change (ProjectEditCommand and its undo/redo): the studio
  // then rebuilds the marker cells and the retarget setup.
  std::uint64_t project_revision = 0;

  int regionCount() const { return masks.regionCount(); }
  // Diagonal of the neutral's bounding box (model units).
  float headSize() const { return (bounds_max - bounds_min).norm(); }
};

// Opens a project: reads and validates it, loads the rig and the masks and builds the derived data.
// @param[in]  path  the project file
// @param[out] out   the document (allocated here: the painter points into it, so it must not move)
// @return ok, or the first problem naming the file (readProject, loadRig, loadMaskSet messages). A mask file that
//         cannot be read is not a failure while another one can: its region opens empty and
//         Document::mask_warnings says so.
engine::Status loadDocument(const std::filesystem::path& path, std::unique_ptr<Document>& out);

// The takes the timeline lists: the project's takes, then the takes its basis poses come from (a training take), each
// once. The timeline's take index counts in this list.
std::vector<std::filesystem::path> timelineTakes(const engine::Project& project);

// The project as the background solves get it: the document's project with takes = timelineTakes() (the take index
// counts there), and the mask path of each unreadable region replaced by a readable one of the same size
// (engine::prepareRetarget reads the mask files; the solve then uses the live m_k(q) of the masks as painted, so
// the substitute's content never reaches the result).
engine::Project projectForSolve(const Document& document);

// Recomputes r_k(v) and m_k(q) from the current masks (after painting, undo, redo, region edits), and the region
// influence.
void refreshMaskWeights(Document& document);

// Recomputes the region influence and the shapes each region solves from vertex_weights (refreshMaskWeights does it;
// the live path while painting calls it after its incremental update). The include/exclude lists are the project's
// masks[] entries of the same region name.
void refreshInfluence(Document& document);

// One row of the Regions panel's shape list: a shape, its region influence in the region, whether the region solves
// it (the panel greys the others).
struct RegionShapeRow {
  std::string name;
  double influence = 0.0;
  bool solved = true;
};
// The rows for region `region`, in rig order; empty when the influence is not known.
std::vector<RegionShapeRow> regionShapeRows(const Document& document, int region);

// Recomputes the marker cells and surface points from project.marker_uv (after markers moved).
void refreshMarkers(Document& document);

// Writes the masks (16-bit PNGs at the project's mask paths) and the project file as one engine::FileTransaction
// (after a failure or a kill: the previous project and masks, or the new ones, never a mix), and marks the undo
// stack saved. Saving to another folder writes the masks into <folder>/masks/. In the same folder, the file of a
// region in Document::unreadable_masks is left as it is (and the project keeps naming it).
// @param[in,out] document  project.file and the mask paths are updated to the new location
// @param[in]     path      the project file to write
// @return ok, or the first write failure (naming the file)
engine::Status saveDocument(Document& document, const std::filesystem::path& path);

} // namespace studio
