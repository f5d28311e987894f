#pragma once
// ProjectSession: the open project and everything derived from it, and every edit of it. The engine objects are the
// single source of truth (project, masks, painter, undo); a view (the studio, its renderer) only holds caches.
//
// Edits are operations of the session; each pushes exactly one named step on `undo` (or nothing when it changes
// nothing) and refreshes the derived data (r_k(v), m_k(q), the region influence, the marker cells) before it
// returns. Undo and redo (undo.undo(), undo.redo()) refresh them too. What changed is told by value plus revision:
// revisions() says which parts changed since a revision the caller remembers; maskChangeSince() gives the texels.
//
//   std::unique_ptr<engine::ProjectSession> session;
//   if (engine::Status s = engine::openProjectSession("project.json", session); !s) return s;
//   session->addRegion("brow");                     // one step, "Add region brow"
//   const std::uint64_t seen = session->revisions().latest;
//   session->undo.undo();                           // the masks and names as before, the weights refreshed
//   if (session->revisions().regions > seen) ...    // the region list changed since `seen`
//   engine::saveProjectSession(*session, session->project.file);
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/core/texel_rect.h"
#include "engine/mask/live_mask_weights.h"
#include "engine/mask/marker_cells.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/region_influence.h"
#include "engine/mask/uv_coverage.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/paint/brush.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/project_edit_command.h"
#include "engine/paint/stroke_sample.h"
#include "engine/paint/stroke_undo_scope.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/suggest/marker_placement.h"
#include "engine/suggest/mask_suggestion.h"

namespace engine {

// Where a face marker sits on the neutral surface for drawing: the first paintable triangle whose UV contains it.
struct MarkerLayoutPoint {
  int face = -1; // triangle index, -1 when the marker has no UV on the layout
  Eigen::Vector3f barycentric = Eigen::Vector3f(1, 0, 0);
};

// The parts of a session an edit changes (bit flags, see SessionRevisions).
enum SessionPart : unsigned {
  kPartMasks = 1u << 0,   // mask texels
  kPartRegions = 1u << 1, // the region list: count, order, names
  kPartMarkers = 1u << 2, // marker UVs
  kPartBasis = 1u << 3,   // basis poses
  kPartFile = 1u << 4,    // project.file and the masks' paths
};

// What changed, by revision. The session counts its changes; each field is the count at the last change of its part
// (0: never changed since the open), so `revisions().masks > seen` asks "did the masks change since I saw revision
// `seen`" whatever else changed in between. Undo and redo are changes like any other.
struct SessionRevisions {
  std::uint64_t masks = 0;        // mask texels: a stroke (at each feed), a region edit, an import, their undo/redo
  std::uint64_t regions = 0;      // the region list (add, remove, rename, reorder, a replacement of the masks)
  std::uint64_t mask_weights = 0; // vertex_weights, marker_weights, influence, solved_shapes were recomputed
  std::uint64_t markers = 0;      // marker UVs, and marker_uv, cells and marker_points with them
  std::uint64_t basis = 0;        // the basis poses
  std::uint64_t project = 0;      // the newest of markers and basis: the project fields a retarget set-up reads
  std::uint64_t file = 0;         // project.file and the masks' paths (a save)
  std::uint64_t steps = 0;        // the last undo step done, undone or redone (a stroke's feeds and a cancel are none)
  std::uint64_t latest = 0;       // the newest of all
};

class ProjectSession {
public:
  static constexpr int kMaxRegions = 16; // the region masks a project may have (the renderer's limit)

  ProjectSession();
  ProjectSession(const ProjectSession&) = delete;
  ProjectSession& operator=(const ProjectSession&) = delete;

  // [SECTION] State. Read it freely; change it only through the operations below, which keep the derived data, the
  // undo stack and the revisions in step.
  Project project;
  Rig rig;
  MaskSet masks;                        // region_names + the normalized image the painter edits
  std::unique_ptr<MaskPainter> painter; // paints masks.image
  MaskUndoStack undo;

  // Derived from the rig (fixed while the project is open)
  Mesh::RowsX3f normals;                    // #V by 3, neutral
  std::vector<Mesh::RowsX3f> shape_normals; // #S normal deltas
  VertexMaskSampling sampling;
  ShapeMotion shape_motion; // |delta_i(v)| at the paintable vertices, for the region influence
  UvCoverage coverage;      // at the masks' resolution
  Eigen::Vector3f bounds_min = Eigen::Vector3f::Zero(), bounds_max = Eigen::Vector3f::Zero();

  // Derived from the markers (recomputed when a marker's UV changes)
  bool markers_complete = false;                // every face marker has a UV
  Mesh::RowsX2f marker_uv;                      // #face markers by 2 (0 where unknown)
  MarkerCells cells;                            // at the masks' resolution, when markers_complete
  std::vector<MarkerLayoutPoint> marker_points; // #face markers

  // Derived from the masks (recomputed after every change of the masks, the regions or the markers)
  Eigen::MatrixXf vertex_weights;  // #V by #K, r_k(v)
  Eigen::MatrixXf marker_weights;  // #face markers by #K, m_k(q)
  Eigen::MatrixXd influence;       // #K by #S region influence I(k, i) of the masks as painted
  solver::ShapeMask solved_shapes; // #S by #K: the shapes each region solves (min_influence, the lists)

  // Mask files that could not be read at open (missing, corrupt, another size): the region opened empty. A save does
  // not overwrite such a file unless the region was painted (a stroke or a replacement of the masks erases its name
  // here; a rename follows it, and the region keeps naming its file).
  std::vector<KeptMaskFile> unreadable_masks;
  // The entry of unreadable_masks for `region` (a name), or null.
  const KeptMaskFile* keptMaskFile(const std::string& region) const;
  std::vector<std::string> mask_warnings; // one message per unreadable file, naming it and saying what happens

  // The revisions of the derived weights and of the project edits (basis, markers), under the names the studio's
  // views and jobs have always read (revisions() holds them).
  const std::uint64_t& mask_weights_revision;
  const std::uint64_t& project_revision;

  int regionCount() const { return masks.regionCount(); }
  // Diagonal of the neutral's bounding box (model units).
  float headSize() const { return (bounds_max - bounds_min).norm(); }

  // [SECTION] What changed
  const SessionRevisions& revisions() const { return revisions_; }
  // The mask texels changed after revision `since` (a revisions().masks value the caller saw): the union of the
  // changes' rectangles, the whole image when the image was reallocated (regions or size changed) or when `since`
  // is older than the changes the session remembers, empty when nothing changed.
  TexelRect maskChangeSince(std::uint64_t since) const;

  // [SECTION] Paint strokes: beginStroke -> feedStroke* -> endStroke | cancelStroke, one undo step per stroke
  // (the painter's "Paint region 2" and so on). While the stroke is open, every feed updates r_k(v) and m_k(q)
  // incrementally over the painted texels; endStroke recomputes them whole.
  // @param[in] brush   the stroke's brush (copied); brush.region in [0, regionCount())
  // @param[in] mirror  repeat every dab mirrored across u = 0.5
  // @return ok, or why no stroke opened (a stroke or a marker move is open, the brush does not fit the masks)
  Status beginStroke(const Brush& brush, bool mirror);
  // @param[in] samples  in order, continuing the path (see StrokeUndoScope::addSamples)
  // @return ok, or why the samples were refused (none is painted then; the stroke stays open)
  Status feedStroke(std::span<const StrokeSample> samples);
  // Commits the stroke. @return true if it pushed a step (a stroke that changed nothing pushes none)
  bool endStroke();
  // Rolls the stroke back exactly; pushes nothing.
  void cancelStroke();
  bool strokeOpen() const { return stroke_.has_value(); }

  // [SECTION] Regions, each one step ("Add region <name>", "Remove region <name>", "Rename region <name>",
  // "Reorder regions"); refused while a stroke is open.
  // Appends an empty region. @param[in] name  "" picks "regionN", the first unused N from #regions + 1
  // @return ok, or a failure for kMaxRegions regions, a name already used or not a valid file name
  Status addRegion(const std::string& name = "");
  // Removes a region, giving its share of each texel to the others. @return a failure for a bad index or the last one
  Status removeRegion(int region);
  // @return ok (also when the name is unchanged: no step then), or a failure for a bad index or an empty, duplicate or
  //         not-a-file-name name (it becomes the PNG's name)
  Status renameRegion(int region, const std::string& name);
  // New region i is old region order[i] (planes and names). @return a failure for an order that is not a
  // permutation of 0 .. #regions - 1
  Status reorderRegions(std::span<const int> order);
  // Replaces the masks and names (any size and number of regions, 1 to kMaxRegions) as one step `label`. Used by
  // importMasks, acceptMaskSuggestion and the studio's mask recovery.
  // @param[in] replacement      normalized masks, one unique valid name per plane; moved from on success only
  // @param[in] keep_unreadable  false: every region holds new content, a save writes them all; true: the regions
  //                             whose files could not be read keep them (a recovery of what this session had)
  Status replaceMasks(MaskSet&& replacement, const std::string& label, bool keep_unreadable = false);
  // "Import masks": the mask set in `dir` (`mocapblend export-masks`, read by readMaskSetImport) replaces the masks
  // and names, as `mocapblend import-masks` does on the files. @return ok, or the set's first problem
  Status importMasks(const std::filesystem::path& dir);
  // Accepts suggested regions (engine::suggestMasks at this session's mask resolution) as one step `label` (the
  // studio's "Suggest 4 regions"); their masks are moved out of `suggestion` on success.
  // @return a failure when the suggestion's size does not match the masks' (`suggestion` is then unchanged)
  Status acceptMaskSuggestion(MaskSuggestion& suggestion, const std::string& label);

  // [SECTION] Markers
  // Moving a marker: beginMarkerMove -> dragMarker* -> endMarkerMove, one step "Move <marker>" if it moved.
  // @param[in] marker  index into project.face_markers, with a UV
  Status beginMarkerMove(int marker);
  // Moves the marker being moved to `uv` (project.marker_uv and marker_uv follow; the cells and m_k(q) at the end).
  // @return false, leaving it where it is, when `uv` is off the paintable layout (outside [0,1)x(0,1] or uncovered)
  bool dragMarker(const Eigen::Vector2d& uv);
  // @return true if it pushed a step
  bool endMarkerMove();
  // Puts the marker back where beginMarkerMove found it; pushes nothing.
  void cancelMarkerMove();
  int movingMarker() const { return moving_marker_; } // -1 when none
  // begin, drag, end at once. @return a failure when it could not move there
  Status moveMarker(int marker, const Eigen::Vector2d& uv);
  // "Place markers": a placement of the face markers (placeMarkers()) becomes their UVs, one step.
  // @param[in] face_markers  the markers the placement placed, in its order (must be project.face_markers)
  Status applyMarkerPlacement(const std::vector<std::string>& face_markers, const MarkerPlacement& placement);

  // [SECTION] Basis
  static constexpr int kNeutralPose = -1; // a pose is kNeutralPose or the index of a rig shape
  // @return the pose's take and frames (an empty take when the project has none for it)
  BasisFrames basisPose(int pose) const;
  // Maps a pose to a take frame range, or a shape to the rig (BasisFrames::rig()), one step `label` ("" = "Basis
  // <pose>", or "<pose> from rig"); nothing when the pose already is `frames`.
  // @param[in] take_frames  the length of frames.take when the caller knows it, else -1
  // @return a failure naming the pose for a bad pose, no take, first > last, a frame beyond take_frames, or the
  //         neutral from the rig
  Status setBasisPose(int pose, const BasisFrames& frames, int take_frames = -1, const std::string& label = "");
  // Several shapes' poses at once (accepting suggestions), one step `label`; nothing when all are as given.
  // @param[in] poses  rig shape name -> its pose (each a rig shape of the project)
  Status setBasisShapes(const std::map<std::string, BasisFrames>& poses, const std::string& label);

private:
  friend class ProjectEditCommand;
  friend class RegionEditCommand;
  friend Status openProjectSession(const std::filesystem::path& path, std::unique_ptr<ProjectSession>& out);
  friend Status saveProjectSession(ProjectSession& session, const std::filesystem::path& path);

  // A step of an edit command was applied (pushed, undone or redone): what it changes.
  void notePending(unsigned parts) { pending_parts_ |= parts; }
  // The undo stack's change callback: applies the pending parts (a step that names none is a stroke's, or an engine
  // mask command's: the texels).
  void stepApplied();
  // Bumps the revisions of `parts` and refreshes what derives from them.
  void changed(unsigned parts);
  void refreshMarkers();
  // r_k(v), m_k(q), then the influence: incrementally over live_rect_ during a stroke, else whole.
  void refreshMaskWeights();
  void refreshInfluence();
  // Drops `region`'s entry of unreadable_masks (painted or removed: the file is no longer kept as it is).
  void forgetKeptMaskFile(const std::string& region);
  // One step for a region edit already applied: the masks (when the image changed), the names and the unreadable
  // list as they were before it.
  void pushRegionEdit(std::optional<MaskImage> mask_before, std::vector<std::string> names_before,
                      std::vector<KeptMaskFile> unreadable_before, const std::string& label);
  // One step for a project edit already applied. @return false (nothing pushed) when it changed nothing
  bool pushProjectEdit(ProjectPoses before, const std::string& label);
  // A failure while a stroke or a marker move is open ("<what>: a stroke is being painted"), else ok.
  Status refuseDuringEdit(const char* what) const;

  SessionRevisions revisions_;
  std::uint64_t counter_ = 0;
  unsigned pending_parts_ = 0;
  struct MaskChange {
    std::uint64_t revision = 0;
    TexelRect rect;
  };
  std::deque<MaskChange> mask_changes_;  // the newest, oldest first
  std::uint64_t mask_changes_floor_ = 0; // changes at or before this revision are forgotten
  // [SECTION] The open stroke and marker move
  std::optional<StrokeUndoScope> stroke_;
  Brush stroke_brush_;
  LiveMaskWeights live_weights_;    // r_k(v) and m_k(q) kept up to date during a stroke (when the cells match)
  bool live_weights_valid_ = false; // live_weights_ was reset for the open stroke
  TexelRect live_rect_;             // the texels the last feed changed
  int moving_marker_ = -1;
  ProjectPoses move_before_; // at beginMarkerMove
};

// Opens a project: reads and validates it, loads the rig and the masks and builds the derived data.
// @param[in]  path  the project file
// @param[out] out   the session (allocated here: the painter points into it, so it must not move)
// @return ok, or the first problem naming the file (readProject, loadRig, loadMaskSet messages). A mask file that
//         cannot be read is not a failure while another one can: its region opens empty and
//         ProjectSession::mask_warnings says so.
Status openProjectSession(const std::filesystem::path& path, std::unique_ptr<ProjectSession>& out);

// Writes the masks (16-bit PNGs at the project's mask paths) and the project file as one FileTransaction (after a
// failure or a kill: the previous project and masks, or the new ones, never a mix), and marks the undo stack saved.
// Each region writes the file the project names for its name; a new or renamed region, or every region when saved
// to another folder, writes <folder>/masks/<name>.png (<name>-2.png, ... when taken). Files of removed or renamed
// regions are not deleted. In the same folder, the file of a region in unreadable_masks is left as it is (and the
// project keeps naming it).
// @param[in,out] session  project.file and the mask paths are updated to the new location
// @param[in]     path     the project file to write
// @return ok, or the first write failure (naming the file)
Status saveProjectSession(ProjectSession& session, const std::filesystem::path& path);

} // namespace engine
