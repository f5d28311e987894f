#include "document.h"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "engine/io/file_transaction.h"
#include "engine/io/mask_png_writer.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/project/vertex_normals.h"

namespace studio {

engine::Status loadDocument(const std::filesystem::path& path, std::unique_ptr<Document>& out) {
  auto doc = std::make_unique<Document>();
  if (engine::Status s = engine::readProject(path, doc->project); !s) return s;
  if (engine::Status s = engine::loadRig(doc->project.rig, doc->rig); !s) return s;
  if (doc->project.masks.empty())
    return engine::Status::failure(path.string(), "the project has no masks (\"masks\" is empty): add at least one");
  std::vector<engine::UnreadableMask> unreadable;
  if (engine::Status s = engine::loadMaskSet(doc->project.masks, doc->masks, &unreadable); !s) return s;
  for (const engine::UnreadableMask& u : unreadable) {
    const std::string& region = doc->project.masks[static_cast<size_t>(u.region)].region;
    doc->unreadable_masks.push_back(region);
    doc->mask_warnings.push_back(u.status.text() + ": region \"" + region +
                                 "\" opens empty; saving keeps the file unless you paint the region");
  }
  if (doc->rig.vertexCount() == 0) return engine::Status::failure(doc->project.rig.neutral.string(), "has no vertices");

  const engine::Mesh& mesh = doc->rig.neutral;
  doc->normals = engine::vertexNormals(mesh.V, mesh.F);
  for (const engine::RigShape& shape : doc->rig.shapes) {
    const engine::Mesh::RowsX3f moved = mesh.V + shape.delta;
    doc->shape_normals.push_back(engine::vertexNormals(moved, mesh.F) - doc->normals);
  }
  doc->bounds_min = mesh.V.colwise().minCoeff().transpose();
  doc->bounds_max = mesh.V.colwise().maxCoeff().transpose();
  doc->sampling = engine::vertexMaskSampling(mesh, doc->rig.paintable_faces);
  doc->shape_motion = engine::ShapeMotion(doc->rig, doc->sampling.paintable);
  doc->coverage = engine::uvCoverage(mesh, doc->rig.paintable_faces, doc->masks.width(), doc->masks.height());
  doc->painter = std::make_unique<engine::MaskPainter>(&doc->masks.image);
  refreshMarkers(*doc);
  refreshMaskWeights(*doc);
  doc->undo.markSaved();
  out = std::move(doc);
  return engine::Status::success();
}

void refreshMaskWeights(Document& doc) {
  doc.vertex_weights = engine::vertexRegionWeights(doc.sampling, doc.masks.image);
  if (doc.markers_complete && doc.marker_uv.rows() > 0)
    doc.marker_weights = engine::markerRegionWeights(doc.cells, doc.masks.image, doc.marker_uv);
  else
    doc.marker_weights = Eigen::MatrixXf::Constant(static_cast<Eigen::Index>(doc.project.face_markers.size()),
                                                   doc.regionCount(), 1.0f / std::max(doc.regionCount(), 1));
  refreshInfluence(doc);
  ++doc.mask_weights_revision;
}

std::vector<RegionShapeRow> regionShapeRows(const Document& doc, int k) {
  const int shapes = doc.rig.shapeCount();
  std::vector<RegionShapeRow> rows;
  if (k < 0 || k >= doc.influence.rows() || doc.influence.cols() != shapes) return rows;
  for (int i = 0; i < shapes; ++i)
    rows.push_back({doc.rig.shapes[static_cast<size_t>(i)].name, doc.influence(k, i),
                    doc.solved_shapes.size() == 0 || doc.solved_shapes(i, k) != 0});
  return rows;
}

void refreshInfluence(Document& doc) {
  std::vector<engine::MaskSource> lists(static_cast<size_t>(doc.regionCount()));
  for (int k = 0; k < doc.regionCount(); ++k)
    for (const auto& m : doc.project.masks)
      if (m.region == doc.masks.region_names[static_cast<size_t>(k)]) lists[static_cast<size_t>(k)] = m;
  std::vector<std::string> shape_names;
  for (const auto& s : doc.rig.shapes)
    shape_names.push_back(s.name);
  doc.influence = doc.shape_motion.influence(doc.vertex_weights);
  doc.solved_shapes = engine::solvedShapes(doc.influence, doc.project.min_influence, lists, shape_names);
}

void refreshMarkers(Document& doc) {
  const std::vector<std::string>& names = doc.project.face_markers;
  const engine::Mesh& mesh = doc.rig.neutral;
  doc.marker_uv.setZero(static_cast<Eigen::Index>(names.size()), 2);
  doc.marker_points.assign(names.size(), {});
  doc.markers_complete = !names.empty();
  for (size_t q = 0; q < names.size(); ++q) {
    const auto it = doc.project.marker_uv.find(names[q]);
    if (it == doc.project.marker_uv.end()) {
      doc.markers_complete = false;
      continue;
    }
    const Eigen::Vector2d uv = it->second;
    doc.marker_uv.row(static_cast<Eigen::Index>(q)) = uv.cast<float>().transpose();
    // The paintable triangle whose UV contains the marker, so the marker rides on the blended surface.
    for (int f = 0; f < mesh.faceCount(); ++f) {
      if (!doc.rig.paintable_faces.empty() && !doc.rig.paintable_faces[f]) continue;
      const Eigen::Vector2f a = mesh.UV.row(mesh.FUV(f, 0)).transpose();
      const Eigen::Vector2f b = mesh.UV.row(mesh.FUV(f, 1)).transpose();
      const Eigen::Vector2f c = mesh.UV.row(mesh.FUV(f, 2)).transpose();
      if (!engine::uvTriangleContains(a, b, c, uv.x(), uv.y())) continue;
      const Eigen::Vector2d ab = (b - a).cast<double>(), ac = (c - a).cast<double>(), ap = uv - a.cast<double>();
      const double det = ab.x() * ac.y() - ab.y() * ac.x();
      if (std::abs(det) < 1e-20) continue;
      const double s = (ap.x() * ac.y() - ap.y() * ac.x()) / det, t = (ab.x() * ap.y() - ab.y() * ap.x()) / det;
      doc.marker_points[q].face = f;
      doc.marker_points[q].barycentric =
          Eigen::Vector3f(static_cast<float>(1.0 - s - t), static_cast<float>(s), static_cast<float>(t));
      break;
    }
  }
  if (doc.markers_complete) doc.cells = engine::markerCells(doc.coverage, doc.marker_uv);
}

std::vector<std::filesystem::path> timelineTakes(const engine::Project& project) {
  std::vector<std::filesystem::path> takes = project.takes;
  const auto add = [&](const engine::BasisFrames& frames) {
    if (!frames.from_rig && !frames.take.empty() && std::find(takes.begin(), takes.end(), frames.take) == takes.end())
      takes.push_back(frames.take);
  };
  add(project.basis_neutral);
  for (const auto& [name, frames] : project.basis_shapes)
    add(frames);
  return takes;
}

engine::Project projectForSolve(const Document& doc) {
  engine::Project project = doc.project;
  project.takes = timelineTakes(doc.project);
  if (doc.unreadable_masks.empty()) return project;
  const auto unreadable = [&](const engine::MaskSource& m) {
    return std::find(doc.unreadable_masks.begin(), doc.unreadable_masks.end(), m.region) != doc.unreadable_masks.end();
  };
  const auto readable = std::find_if_not(project.masks.begin(), project.masks.end(), unreadable);
  if (readable == project.masks.end()) return project;
  const std::filesystem::path substitute = readable->path;
  for (engine::MaskSource& m : project.masks)
    if (unreadable(m)) m.path = substitute;
  return project;
}

engine::Status saveDocument(Document& doc, const std::filesystem::path& path_in) {
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::absolute(path_in, ec);
  const std::filesystem::path folder = path.parent_path();
  const bool moved = doc.project.file.empty() || doc.project.file.parent_path() != folder;
  // The project's mask list follows the painted regions (names may have been edited, regions added).
  std::vector<engine::MaskSource> sources;
  for (int k = 0; k < doc.regionCount(); ++k) {
    engine::MaskSource source;
    source.region = doc.masks.region_names[k];
    // a region keeps its include/exclude lists (matched by name: they name the region's shapes, not its slot)
    for (const engine::MaskSource& old : doc.project.masks)
      if (old.region == source.region) {
        source.include_shapes = old.include_shapes;
        source.exclude_shapes = old.exclude_shapes;
      }
    if (!moved && k < static_cast<int>(doc.project.masks.size()) && !doc.project.masks[k].path.empty())
      source.path = doc.project.masks[k].path;
    else
      source.path = folder / "masks" / (source.region + ".png");
    sources.push_back(source);
  }
  // the project and its masks are one set: staged, then committed together (engine::FileTransaction), so a failed
  // or killed save leaves the previous project and masks, never new masks beside an old project.json
  engine::FileTransaction tx;
  if (engine::Status s = tx.begin(folder); !s) return s;
  for (int k = 0; k < doc.regionCount(); ++k) {
    const std::string& region = doc.masks.region_names[k];
    const bool kept = !moved && std::find(doc.unreadable_masks.begin(), doc.unreadable_masks.end(), region) !=
                                    doc.unreadable_masks.end();
    if (kept) continue; // the file could not be read and the region was not painted: do not replace it
    if (engine::Status s = engine::writeMaskPng16(tx.stage(sources[k].path), doc.masks.image, k); !s) {
      s.file = sources[k].path.string();
      return s;
    }
  }
  engine::Project copy = doc.project;
  copy.masks = sources;
  if (engine::Status s = engine::writeProject(path, copy, tx.stage(path)); !s) return s;
  if (engine::Status s = tx.commit(); !s) return s;
  doc.project = std::move(copy);
  // Saved elsewhere, every region was written: none is unreadable any more.
  if (moved) doc.unreadable_masks.clear();
  doc.undo.markSaved();
  return engine::Status::success();
}

} // namespace studio
