#include "engine/project/project_session.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <system_error>
#include <utility>

#include "engine/io/file_transaction.h"
#include "engine/io/mask_png_writer.h"
#include "engine/mask/add_mask_region.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/mask/mask_set_import.h"
#include "engine/mask/remove_mask_region.h"
#include "engine/mask/reorder_mask_regions.h"
#include "engine/paint/project_edit_command.h"
#include "engine/paint/region_edit_command.h"
#include "engine/project/project_marker_placement.h"
#include "engine/project/vertex_normals.h"

namespace engine {
namespace {

constexpr size_t kRememberedMaskChanges = 64; // maskChangeSince() answers exactly this far back

template <typename T>
bool contains(const std::vector<T>& items, const T& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

// A region name becomes a PNG's file name.
bool validRegionName(const std::string& name) {
  return !name.empty() && name.find_first_of("/\\:*?\"<>|") == std::string::npos;
}

} // namespace

ProjectSession::ProjectSession()
    : mask_weights_revision(revisions_.mask_weights), project_revision(revisions_.project) {
  // Every step - an operation's, a stroke's, an undo, a redo - reaches the revisions and the derived data here.
  undo.setChangeCallback([this] { stepApplied(); });
}

// [SECTION] Open and save

Status openProjectSession(const std::filesystem::path& path, std::unique_ptr<ProjectSession>& out) {
  auto session = std::make_unique<ProjectSession>();
  ProjectSession& s = *session;
  if (Status status = readProject(path, s.project); !status) return status;
  if (Status status = loadRig(s.project.rig, s.rig); !status) return status;
  if (s.project.masks.empty())
    return Status::failure(path.string(), "the project has no masks (\"masks\" is empty): add at least one");
  std::vector<UnreadableMask> unreadable;
  if (Status status = loadMaskSet(s.project.masks, s.masks, &unreadable); !status) return status;
  for (const UnreadableMask& u : unreadable) {
    const std::string& region = s.project.masks[static_cast<size_t>(u.region)].region;
    s.unreadable_masks.push_back({region, s.project.masks[static_cast<size_t>(u.region)].path});
    s.mask_warnings.push_back(u.status.text() + ": region \"" + region +
                              "\" opens empty; saving keeps the file unless you paint the region");
  }
  if (s.rig.vertexCount() == 0) return Status::failure(s.project.rig.neutral.string(), "has no vertices");

  const Mesh& mesh = s.rig.neutral;
  s.normals = vertexNormals(mesh.V, mesh.F);
  for (const RigShape& shape : s.rig.shapes) {
    const Mesh::RowsX3f moved = mesh.V + shape.delta;
    s.shape_normals.push_back(vertexNormals(moved, mesh.F) - s.normals);
  }
  s.bounds_min = mesh.V.colwise().minCoeff().transpose();
  s.bounds_max = mesh.V.colwise().maxCoeff().transpose();
  s.sampling = vertexMaskSampling(mesh, s.rig.paintable_faces);
  s.shape_motion = ShapeMotion(s.rig, s.sampling.paintable);
  s.coverage = uvCoverage(mesh, s.rig.paintable_faces, s.masks.width(), s.masks.height());
  s.painter = std::make_unique<MaskPainter>(&s.masks.image);
  // The open is every part's first change (revision 1): a view that saw nothing (0) takes everything.
  s.changed(kPartMasks | kPartRegions | kPartMarkers | kPartBasis | kPartFile);
  s.undo.markSaved();
  out = std::move(session);
  return Status::success();
}

Status saveProjectSession(ProjectSession& s, const std::filesystem::path& path_in) {
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::absolute(path_in, ec);
  const std::filesystem::path folder = path.parent_path();
  const bool moved = s.project.file.empty() || s.project.file.parent_path() != folder;
  // The project's mask list follows the painted regions (names may have been edited, regions added or reordered).
  // A region keeps its include/exclude lists and, saved in place, its file: both matched by name, not by slot, so a
  // renamed or reordered region never writes into another region's file. A region without a file of its own (new,
  // renamed, or saved elsewhere) gets masks/<name>.png, or masks/<name>-2.png, ... when that path is taken.
  std::vector<MaskSource> sources(static_cast<size_t>(s.regionCount()));
  std::vector<bool> keep_file(sources.size(), false); // unreadable and not painted: the file is left as it is
  for (int k = 0; k < s.regionCount(); ++k) {
    MaskSource& source = sources[static_cast<size_t>(k)];
    source.region = s.masks.region_names[k];
    for (const MaskSource& old : s.project.masks)
      if (old.region == source.region) {
        source.include_shapes = old.include_shapes;
        source.exclude_shapes = old.exclude_shapes;
        if (!moved && !old.path.empty()) source.path = old.path;
      }
    if (const KeptMaskFile* kept = s.keptMaskFile(source.region); kept != nullptr && !moved) {
      source.path = kept->file;
      keep_file[static_cast<size_t>(k)] = true;
    }
  }
  // Taken: the paths given above, and, saved in place, those of regions that are gone (their files stay on disk,
  // nothing is deleted), so an older project.json that still names them keeps its masks.
  std::vector<std::filesystem::path> taken;
  for (const MaskSource& source : sources)
    if (!source.path.empty()) taken.push_back(source.path.lexically_normal());
  if (!moved)
    for (const MaskSource& old : s.project.masks)
      if (!old.path.empty()) taken.push_back(old.path.lexically_normal());
  for (MaskSource& source : sources) {
    for (int n = 1; source.path.empty(); ++n) {
      std::string file_name = source.region;
      if (n > 1) file_name.append("-").append(std::to_string(n)); // append, not "-" + ...: GCC 12's -Wrestrict
      const std::filesystem::path candidate = folder / "masks" / (file_name + ".png");
      if (!contains(taken, candidate.lexically_normal())) source.path = candidate;
    }
    taken.push_back(source.path.lexically_normal());
  }
  // the project and its masks are one set: staged, then committed together (FileTransaction), so a failed or killed
  // save leaves the previous project and masks, never new masks beside an old project.json
  FileTransaction tx;
  if (Status status = tx.begin(folder); !status) return status;
  for (int k = 0; k < s.regionCount(); ++k) {
    if (keep_file[static_cast<size_t>(k)]) continue;
    if (Status status = writeMaskPng16(tx.stage(sources[k].path), s.masks.image, k); !status) {
      status.file = sources[k].path.string();
      return status;
    }
  }
  Project copy = s.project;
  copy.masks = sources;
  if (Status status = writeProject(path, copy, tx.stage(path)); !status) return status;
  if (Status status = tx.commit(); !status) return status;
  s.project = std::move(copy);
  // Saved elsewhere, every region was written: none is unreadable any more.
  if (moved) s.unreadable_masks.clear();
  s.undo.markSaved();
  s.changed(kPartFile);
  return Status::success();
}

const KeptMaskFile* ProjectSession::keptMaskFile(const std::string& region) const {
  const auto it = std::find_if(unreadable_masks.begin(), unreadable_masks.end(),
                               [&](const KeptMaskFile& kept) { return kept.region == region; });
  return it == unreadable_masks.end() ? nullptr : &*it;
}

void ProjectSession::forgetKeptMaskFile(const std::string& region) {
  std::erase_if(unreadable_masks, [&](const KeptMaskFile& kept) { return kept.region == region; });
}

// [SECTION] Revisions and derived data

void ProjectSession::stepApplied() {
  // Strokes (MaskTileCommand) and the engine's whole-image mask commands name no parts: they change texels.
  const unsigned parts = pending_parts_ != 0 ? pending_parts_ : kPartMasks;
  pending_parts_ = 0;
  changed(parts);
  revisions_.steps = revisions_.latest;
}

void ProjectSession::changed(unsigned parts) {
  const std::uint64_t revision = ++counter_;
  revisions_.latest = revision;
  if (parts & (kPartMasks | kPartRegions)) {
    // What painting, a cancel, an undo or a redo reports; a region edit reallocates the image, so all of it.
    TexelRect rect = painter->takeDirtyRect();
    rect.unite(undo.takeDirtyRect());
    if ((parts & kPartMasks) && (parts & kPartRegions)) rect = {0, 0, masks.width(), masks.height()};
    if (!rect.empty()) {
      mask_changes_.push_back({revision, rect});
      if (mask_changes_.size() > kRememberedMaskChanges) {
        mask_changes_floor_ = mask_changes_.front().revision;
        mask_changes_.pop_front();
      }
    }
    if (parts & kPartMasks) revisions_.masks = revision;
  }
  if (parts & kPartRegions) revisions_.regions = revision;
  if (parts & kPartBasis) revisions_.basis = revision;
  if (parts & kPartFile) revisions_.file = revision;
  // The coverage and the cells are at the masks' resolution, which a replacement of the masks may change.
  if (coverage.width != masks.width() || coverage.height != masks.height()) {
    coverage = uvCoverage(rig.neutral, rig.paintable_faces, masks.width(), masks.height());
    parts |= kPartMarkers;
  }
  if (parts & kPartMarkers) {
    refreshMarkers();
    revisions_.markers = revision;
  }
  if (parts & (kPartMarkers | kPartBasis)) revisions_.project = revision;
  if (parts & (kPartMasks | kPartRegions | kPartMarkers)) {
    refreshMaskWeights();
    revisions_.mask_weights = revision;
  }
}

TexelRect ProjectSession::maskChangeSince(std::uint64_t since) const {
  if (since >= revisions_.masks) return {};
  const TexelRect whole{0, 0, masks.width(), masks.height()};
  if (since < mask_changes_floor_) return whole;
  TexelRect out;
  for (const MaskChange& change : mask_changes_)
    if (change.revision > since) out.unite(change.rect);
  // (a rectangle of an image since reallocated smaller)
  out.x1 = std::min(out.x1, whole.x1);
  out.y1 = std::min(out.y1, whole.y1);
  return out;
}

void ProjectSession::refreshMaskWeights() {
  // While a stroke paints, only the texels it changed since the last feed (LiveMaskWeights), from the first feed on.
  const bool incremental = painter->inStroke() && live_weights_valid_ &&
                           live_weights_.vertexWeights().cols() == regionCount() &&
                           live_weights_.markerWeights().rows() == marker_uv.rows();
  if (incremental) {
    live_weights_.update(masks.image, live_rect_);
    vertex_weights = live_weights_.vertexWeights();
    marker_weights = live_weights_.markerWeights();
    refreshInfluence();
    return;
  }
  vertex_weights = vertexRegionWeights(sampling, masks.image);
  if (markers_complete && marker_uv.rows() > 0)
    marker_weights = markerRegionWeights(cells, masks.image, marker_uv);
  else
    marker_weights = Eigen::MatrixXf::Constant(static_cast<Eigen::Index>(project.face_markers.size()), regionCount(),
                                               1.0f / std::max(regionCount(), 1));
  refreshInfluence();
  const bool cells_match = markers_complete && cells.width == masks.width() && cells.height == masks.height() &&
                           cells.marker_count == marker_uv.rows();
  if (painter->inStroke() && cells_match) {
    live_weights_.reset(sampling, cells, masks.image, marker_uv);
    live_weights_valid_ = true;
  }
}

void ProjectSession::refreshInfluence() {
  std::vector<MaskSource> lists(static_cast<size_t>(regionCount()));
  for (int k = 0; k < regionCount(); ++k)
    for (const auto& m : project.masks)
      if (m.region == masks.region_names[static_cast<size_t>(k)]) lists[static_cast<size_t>(k)] = m;
  std::vector<std::string> shape_names;
  for (const auto& s : rig.shapes)
    shape_names.push_back(s.name);
  influence = shape_motion.influence(vertex_weights);
  solved_shapes = solvedShapes(influence, project.min_influence, lists, shape_names);
}

void ProjectSession::refreshMarkers() {
  const std::vector<std::string>& names = project.face_markers;
  const Mesh& mesh = rig.neutral;
  marker_uv.setZero(static_cast<Eigen::Index>(names.size()), 2);
  marker_points.assign(names.size(), {});
  markers_complete = !names.empty();
  for (size_t q = 0; q < names.size(); ++q) {
    const auto it = project.marker_uv.find(names[q]);
    if (it == project.marker_uv.end()) {
      markers_complete = false;
      continue;
    }
    const Eigen::Vector2d uv = it->second;
    marker_uv.row(static_cast<Eigen::Index>(q)) = uv.cast<float>().transpose();
    // The paintable triangle whose UV contains the marker, so the marker rides on the blended surface.
    for (int f = 0; f < mesh.faceCount(); ++f) {
      if (!rig.paintable_faces.empty() && !rig.paintable_faces[f]) continue;
      const Eigen::Vector2f a = mesh.UV.row(mesh.FUV(f, 0)).transpose();
      const Eigen::Vector2f b = mesh.UV.row(mesh.FUV(f, 1)).transpose();
      const Eigen::Vector2f c = mesh.UV.row(mesh.FUV(f, 2)).transpose();
      if (!uvTriangleContains(a, b, c, uv.x(), uv.y())) continue;
      const Eigen::Vector2d ab = (b - a).cast<double>(), ac = (c - a).cast<double>(), ap = uv - a.cast<double>();
      const double det = ab.x() * ac.y() - ab.y() * ac.x();
      if (std::abs(det) < 1e-20) continue;
      const double s = (ap.x() * ac.y() - ap.y() * ac.x()) / det, t = (ab.x() * ap.y() - ab.y() * ap.x()) / det;
      marker_points[q].face = f;
      marker_points[q].barycentric =
          Eigen::Vector3f(static_cast<float>(1.0 - s - t), static_cast<float>(s), static_cast<float>(t));
      break;
    }
  }
  if (markers_complete) cells = markerCells(coverage, marker_uv);
}

Status ProjectSession::refuseDuringEdit(const char* what) const {
  if (stroke_) return Status::failure(project.file.string(), std::string(what) + ": a stroke is being painted");
  if (moving_marker_ >= 0)
    return Status::failure(project.file.string(), std::string(what) + ": a marker is being moved");
  return Status::success();
}

// [SECTION] Paint strokes

Status ProjectSession::beginStroke(const Brush& brush, bool mirror) {
  if (Status s = refuseDuringEdit("paint"); !s) return s;
  if (Status s = painter->setMirror(mirror, 0.5f); !s) return s;
  stroke_.emplace(*painter, &undo, brush);
  if (Status s = stroke_->status(); !s) {
    stroke_.reset();
    return s;
  }
  stroke_brush_ = brush;
  live_weights_valid_ = false;
  return Status::success();
}

Status ProjectSession::feedStroke(std::span<const StrokeSample> samples) {
  if (!stroke_) return Status::failure(project.file.string(), "no stroke is being painted");
  if (Status s = stroke_->addSamples(samples); !s) return s;
  live_rect_ = painter->dirtyRect();
  if (!live_rect_.empty()) changed(kPartMasks);
  return Status::success();
}

bool ProjectSession::endStroke() {
  if (!stroke_) return false;
  // The push reaches stepApplied with the painter out of its stroke: the weights are recomputed whole.
  const bool pushed = stroke_->endStroke();
  stroke_.reset();
  live_weights_valid_ = false;
  if (!pushed) return false;
  // Painting a region whose file could not be read makes it the user's: the next save writes it.
  if (stroke_brush_.mode != BrushMode::kSmooth && stroke_brush_.region < regionCount())
    forgetKeptMaskFile(masks.region_names[static_cast<size_t>(stroke_brush_.region)]);
  return true;
}

void ProjectSession::cancelStroke() {
  if (!stroke_) return;
  stroke_->cancelStroke();
  stroke_.reset();
  live_weights_valid_ = false;
  if (!painter->dirtyRect().empty()) changed(kPartMasks); // the texels are back as they were: so are the weights
}

// [SECTION] Regions

void ProjectSession::pushRegionEdit(std::optional<MaskImage> mask_before, std::vector<std::string> names_before,
                                    std::vector<KeptMaskFile> unreadable_before, const std::string& label) {
  auto command = std::make_unique<RegionEditCommand>(this, std::move(mask_before), std::move(names_before),
                                                     std::move(unreadable_before), label);
  notePending(command->parts());
  undo.pushCommand(std::move(command));
}

Status ProjectSession::addRegion(const std::string& name_in) {
  if (Status s = refuseDuringEdit("add a region"); !s) return s;
  if (regionCount() >= kMaxRegions)
    return Status::failure(project.file.string(), "a project has at most " + std::to_string(kMaxRegions) + " regions");
  std::string name = name_in;
  for (int n = regionCount() + 1; name.empty(); ++n)
    if (const std::string candidate = "region" + std::to_string(n); !contains(masks.region_names, candidate))
      name = candidate;
  if (!validRegionName(name) || contains(masks.region_names, name))
    return Status::failure(project.file.string(),
                           "region name \"" + name + "\" is empty, already used or not a valid file name");
  MaskImage before = masks.image;
  std::vector<std::string> names_before = masks.region_names;
  if (Status s = addMaskRegion(masks.image, regionCount()); !s) return s;
  masks.region_names.push_back(name);
  pushRegionEdit(std::move(before), std::move(names_before), unreadable_masks, "Add region " + name);
  return Status::success();
}

Status ProjectSession::removeRegion(int region) {
  if (Status s = refuseDuringEdit("remove a region"); !s) return s;
  if (region < 0 || region >= regionCount() || regionCount() < 2)
    return Status::failure(project.file.string(), "cannot remove region " + std::to_string(region) + " of " +
                                                      std::to_string(regionCount()) + " (the last one stays)");
  MaskImage before = masks.image;
  std::vector<std::string> names_before = masks.region_names;
  if (Status s = removeMaskRegion(masks.image, region); !s) return s;
  const std::string name = masks.region_names[static_cast<size_t>(region)];
  masks.region_names.erase(masks.region_names.begin() + region);
  std::vector<KeptMaskFile> unreadable_before = unreadable_masks;
  forgetKeptMaskFile(name);
  pushRegionEdit(std::move(before), std::move(names_before), std::move(unreadable_before), "Remove region " + name);
  return Status::success();
}

Status ProjectSession::renameRegion(int region, const std::string& name) {
  if (Status s = refuseDuringEdit("rename a region"); !s) return s;
  if (region < 0 || region >= regionCount())
    return Status::failure(project.file.string(), "region " + std::to_string(region) + " does not exist (there are " +
                                                      std::to_string(regionCount()) + ")");
  const std::string old_name = masks.region_names[static_cast<size_t>(region)];
  if (old_name == name) return Status::success();
  if (!validRegionName(name) || contains(masks.region_names, name))
    return Status::failure(project.file.string(),
                           "region name \"" + name + "\" is empty, already used or not a valid file name");
  std::vector<std::string> names_before = masks.region_names;
  std::vector<KeptMaskFile> unreadable_before = unreadable_masks;
  // An unreadable region keeps its protection, and its file, under its new name.
  for (KeptMaskFile& kept : unreadable_masks)
    if (kept.region == old_name) kept.region = name;
  masks.region_names[static_cast<size_t>(region)] = name;
  pushRegionEdit(std::nullopt, std::move(names_before), std::move(unreadable_before), "Rename region " + name);
  return Status::success();
}

Status ProjectSession::reorderRegions(std::span<const int> order) {
  if (Status s = refuseDuringEdit("reorder the regions"); !s) return s;
  MaskImage before = masks.image;
  if (Status s = reorderMaskRegions(masks.image, order); !s) return Status::failure(project.file.string(), s.message);
  std::vector<std::string> names_before = masks.region_names;
  for (size_t k = 0; k < order.size(); ++k)
    masks.region_names[k] = names_before[static_cast<size_t>(order[k])];
  if (masks.region_names == names_before) return Status::success(); // the identity: nothing moved
  pushRegionEdit(std::move(before), std::move(names_before), unreadable_masks, "Reorder regions");
  return Status::success();
}

Status ProjectSession::replaceMasks(MaskSet&& replacement, const std::string& label, bool keep_unreadable) {
  if (Status s = refuseDuringEdit(label.c_str()); !s) return s;
  const MaskImage& image = replacement.image;
  const int regions = image.regions;
  if (regions < 1 || regions > kMaxRegions || image.width <= 0 || image.height <= 0 ||
      image.data.size() != image.texelCount() * static_cast<size_t>(regions) ||
      replacement.region_names.size() != static_cast<size_t>(regions))
    return Status::failure(project.file.string(),
                           label + ": expected 1 to " + std::to_string(kMaxRegions) +
                               " mask planes with one name each, got " + std::to_string(regions) + " planes of " +
                               std::to_string(image.width) + "x" + std::to_string(image.height) + " and " +
                               std::to_string(replacement.region_names.size()) + " names");
  for (size_t k = 0; k < replacement.region_names.size(); ++k) {
    const std::string& name = replacement.region_names[k];
    if (!validRegionName(name) ||
        std::count(replacement.region_names.begin(), replacement.region_names.end(), name) > 1)
      return Status::failure(project.file.string(), label + ": region " + std::to_string(k) + " name \"" + name +
                                                        "\" is empty, repeated or not a valid file name");
  }
  // One step for the masks and the names (as a region edit), so undo gives back exactly what was painted.
  MaskImage before = std::move(masks.image);
  std::vector<std::string> names_before = std::move(masks.region_names);
  masks.image = std::move(replacement.image);
  masks.region_names = std::move(replacement.region_names);
  std::vector<KeptMaskFile> unreadable_before = unreadable_masks;
  if (!keep_unreadable) unreadable_masks.clear(); // every region holds new content: a save writes them all
  pushRegionEdit(std::move(before), std::move(names_before), std::move(unreadable_before), label);
  return Status::success();
}

Status ProjectSession::importMasks(const std::filesystem::path& dir) {
  if (Status s = refuseDuringEdit("import masks"); !s) return s;
  MaskSetImportSource source;
  if (Status s = readMaskSetImport(dir, source); !s) return s;
  MaskSet imported;
  if (Status s = loadMaskSet(source.sources, imported); !s) return s;
  return replaceMasks(std::move(imported), "Import masks");
}

Status ProjectSession::acceptMaskSuggestion(MaskSuggestion& suggestion, const std::string& label) {
  const int regions = static_cast<int>(suggestion.regions.size());
  if (suggestion.masks.width != masks.width() || suggestion.masks.height != masks.height() ||
      suggestion.masks.regions != regions)
    return Status::failure(project.file.string(),
                           "the suggestion's masks do not match the project's resolution: compute it again");
  MaskSet accepted;
  for (const SuggestedRegion& region : suggestion.regions)
    accepted.region_names.push_back(region.name);
  accepted.image = std::move(suggestion.masks);
  const Status status = replaceMasks(std::move(accepted), label);
  if (!status) suggestion.masks = std::move(accepted.image); // refused: the suggestion keeps its masks
  return status;
}

// [SECTION] Markers

bool ProjectSession::pushProjectEdit(ProjectPoses before, const std::string& label) {
  auto command = std::make_unique<ProjectEditCommand>(this, std::move(before), label);
  if (command->parts() == 0) return false; // the edit changed nothing
  notePending(command->parts());
  undo.pushCommand(std::move(command));
  return true;
}

Status ProjectSession::beginMarkerMove(int marker) {
  if (Status s = refuseDuringEdit("move a marker"); !s) return s;
  if (marker < 0 || marker >= static_cast<int>(project.face_markers.size()) ||
      !project.marker_uv.count(project.face_markers[static_cast<size_t>(marker)]))
    return Status::failure(project.file.string(),
                           "face marker " + std::to_string(marker) + " does not exist or has no UV to move");
  moving_marker_ = marker;
  move_before_ = ProjectPoses::of(project);
  return Status::success();
}

bool ProjectSession::dragMarker(const Eigen::Vector2d& uv) {
  if (moving_marker_ < 0) return false;
  // Only over the paintable layout: a marker off it would have no cell and no surface point.
  if (uv.x() < 0.0 || uv.x() >= 1.0 || uv.y() <= 0.0 || uv.y() > 1.0 || coverage.covered.empty()) return false;
  const int x = std::min(static_cast<int>(uv.x() * coverage.width), coverage.width - 1);
  const int y = std::min(static_cast<int>((1.0 - uv.y()) * coverage.height), coverage.height - 1);
  if (!coverage.at(x, y)) return false;
  project.marker_uv[project.face_markers[static_cast<size_t>(moving_marker_)]] = uv;
  marker_uv.row(moving_marker_) = uv.cast<float>().transpose();
  return true;
}

bool ProjectSession::endMarkerMove() {
  if (moving_marker_ < 0) return false;
  const std::string name = project.face_markers[static_cast<size_t>(moving_marker_)];
  moving_marker_ = -1;
  // One step, whose push refreshes the cells, m_k(q) and the surface points; nothing if the marker is back.
  return pushProjectEdit(std::move(move_before_), "Move " + name);
}

void ProjectSession::cancelMarkerMove() {
  if (moving_marker_ < 0) return;
  moving_marker_ = -1;
  project.marker_uv = std::move(move_before_.marker_uv);
  refreshMarkers(); // marker_uv as it was: the cells and weights never left that state
}

Status ProjectSession::moveMarker(int marker, const Eigen::Vector2d& uv) {
  if (Status s = beginMarkerMove(marker); !s) return s;
  if (!dragMarker(uv)) {
    cancelMarkerMove();
    return Status::failure(project.file.string(), "marker \"" + project.face_markers[static_cast<size_t>(marker)] +
                                                      "\" cannot move off the paintable UV layout");
  }
  endMarkerMove();
  return Status::success();
}

Status ProjectSession::applyMarkerPlacement(const std::vector<std::string>& face_markers,
                                            const MarkerPlacement& placement) {
  if (Status s = refuseDuringEdit("place the markers"); !s) return s;
  ProjectPoses before = ProjectPoses::of(project);
  if (Status s = engine::applyMarkerPlacement(project, face_markers, placement); !s) return s;
  pushProjectEdit(std::move(before), "Place markers");
  return Status::success();
}

// [SECTION] Basis

BasisFrames ProjectSession::basisPose(int pose) const {
  if (pose == kNeutralPose) return project.basis_neutral;
  if (pose < 0 || pose >= static_cast<int>(project.rig.shapes.size())) return {};
  const auto it = project.basis_shapes.find(project.rig.shapes[static_cast<size_t>(pose)].name);
  return it == project.basis_shapes.end() ? BasisFrames{} : it->second;
}

Status ProjectSession::setBasisPose(int pose, const BasisFrames& frames, int take_frames, const std::string& label) {
  const int shapes = static_cast<int>(project.rig.shapes.size());
  const auto fail = [&](std::string text) { return Status::failure("", std::move(text)); };
  if (pose != kNeutralPose && (pose < 0 || pose >= shapes))
    return fail("basis pose " + std::to_string(pose) + " does not exist (the rig has " + std::to_string(shapes) +
                " shapes)");
  const std::string name = pose == kNeutralPose ? "neutral" : project.rig.shapes[static_cast<size_t>(pose)].name;
  if (frames.from_rig && pose == kNeutralPose)
    return fail("basis pose \"neutral\": the neutral must be a captured frame (rig poses are built on it)");
  if (!frames.from_rig) {
    if (frames.take.empty()) return fail("basis pose \"" + name + "\": choose a take");
    if (frames.first < 0 || frames.last < frames.first)
      return fail("basis pose \"" + name + "\": frames " + std::to_string(frames.first) + ".." +
                  std::to_string(frames.last) + " are not a range (need 0 <= first <= last)");
    if (take_frames >= 0 && frames.last >= take_frames)
      return Status::failure(frames.take.string(), "basis pose \"" + name + "\" frame " + std::to_string(frames.last) +
                                                       " is out of range (the take has " + std::to_string(take_frames) +
                                                       " frames)");
  }
  ProjectPoses before = ProjectPoses::of(project);
  if (pose == kNeutralPose)
    project.basis_neutral = frames;
  else
    project.basis_shapes[name] = frames;
  // A rig pose is the neutral frame's markers plus the shape's delta at each marker: no take, no frames.
  pushProjectEdit(std::move(before), !label.empty() ? label : frames.from_rig ? name + " from rig" : "Basis " + name);
  return Status::success();
}

Status ProjectSession::setBasisShapes(const std::map<std::string, BasisFrames>& poses, const std::string& label) {
  // Iterating pairs, not a structured binding: clang 14 (the sanitizer build) cannot capture a binding in a lambda.
  for (const auto& pose : poses) {
    const std::string& name = pose.first;
    if (std::none_of(project.rig.shapes.begin(), project.rig.shapes.end(),
                     [&](const RigShapeSource& shape) { return shape.name == name; }))
      return Status::failure(project.file.string(), "basis pose \"" + name + "\" is not a shape of the rig");
  }
  ProjectPoses before = ProjectPoses::of(project);
  for (const auto& [name, frames] : poses)
    project.basis_shapes[name] = frames;
  pushProjectEdit(std::move(before), label);
  return Status::success();
}

} // namespace engine
