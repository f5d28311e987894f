#include "engine/mask/region_influence.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "engine/mask/mask_set.h"

namespace engine {

ShapeMotion::ShapeMotion(const Rig& rig, const std::vector<bool>& paintable_vertices)
    : vertex_count_(rig.vertexCount()) {
  for (int v = 0; v < vertex_count_; ++v)
    if (static_cast<size_t>(v) < paintable_vertices.size() && paintable_vertices[static_cast<size_t>(v)])
      paintable_.push_back(v);
  const int shapes = rig.shapeCount(), P = static_cast<int>(paintable_.size());
  magnitude_.resize(P, shapes);
  total_ = Eigen::RowVectorXd::Zero(shapes);
  for (int i = 0; i < shapes; ++i) {
    const Mesh::RowsX3f& delta = rig.shapes[static_cast<size_t>(i)].delta;
    double sum = 0.0;
    for (int p = 0; p < P; ++p) {
      const float m = delta.row(paintable_[static_cast<size_t>(p)]).norm();
      magnitude_(p, i) = m;
      sum += m;
    }
    total_[i] = sum;
  }
}

Eigen::MatrixXd ShapeMotion::influence(const Eigen::MatrixXf& region_weights) const {
  const int regions = static_cast<int>(region_weights.cols()), P = static_cast<int>(paintable_.size());
  Eigen::MatrixXf R(P, regions);
  for (int p = 0; p < P; ++p)
    R.row(p) = region_weights.row(paintable_[static_cast<size_t>(p)]);
  // (float product, double normalization: the sums over ~10^4 vertices keep about 6 digits, plenty for a threshold)
  Eigen::MatrixXd I = (R.transpose() * magnitude_).cast<double>();
  for (int i = 0; i < I.cols(); ++i)
    I.col(i) = total_[i] > 0.0 ? Eigen::VectorXd(I.col(i) / total_[i]) : Eigen::VectorXd::Zero(regions);
  return I;
}

solver::ShapeMask solvedShapes(const Eigen::MatrixXd& influence, double min_influence,
                               const std::vector<MaskSource>& masks, const std::vector<std::string>& shape_names) {
  const int regions = static_cast<int>(influence.rows()), shapes = static_cast<int>(influence.cols());
  solver::ShapeMask solved(shapes, regions);
  for (int k = 0; k < regions; ++k)
    for (int i = 0; i < shapes; ++i)
      solved(i, k) = min_influence <= 0.0 || influence(k, i) >= min_influence;
  const auto index = [&](const std::string& name) {
    return static_cast<int>(std::find(shape_names.begin(), shape_names.end(), name) - shape_names.begin());
  };
  for (int k = 0; k < regions && static_cast<size_t>(k) < masks.size(); ++k) {
    for (const auto& name : masks[static_cast<size_t>(k)].include_shapes)
      if (const int i = index(name); i < shapes) solved(i, k) = 1;
    for (const auto& name : masks[static_cast<size_t>(k)].exclude_shapes)
      if (const int i = index(name); i < shapes) solved(i, k) = 0;
  }
  return solved;
}

RegionInfluence regionInfluence(const Rig& rig, const VertexMaskSampling& sampling,
                                const Eigen::MatrixXf& region_weights, double min_influence,
                                const std::vector<MaskSource>& masks) {
  std::vector<std::string> shape_names;
  for (const auto& s : rig.shapes)
    shape_names.push_back(s.name);
  RegionInfluence out;
  out.influence = ShapeMotion(rig, sampling.paintable).influence(region_weights);
  out.solved = solvedShapes(out.influence, min_influence, masks, shape_names);
  return out;
}

Status checkRegionShapeLists(const std::vector<MaskSource>& masks, const std::vector<std::string>& shape_names,
                             const std::string& file) {
  const std::set<std::string> known(shape_names.begin(), shape_names.end());
  for (size_t k = 0; k < masks.size(); ++k) {
    const std::string where = std::string("masks[") + std::to_string(k) + "] (\"" + masks[k].region + "\")";
    for (const auto* list : {&masks[k].include_shapes, &masks[k].exclude_shapes})
      for (const auto& name : *list)
        if (!known.count(name))
          return Status::failure(file, where + (list == &masks[k].include_shapes ? ".include" : ".exclude") + ": \"" +
                                           name + "\" is not a shape of the rig");
    for (const auto& name : masks[k].include_shapes)
      if (std::find(masks[k].exclude_shapes.begin(), masks[k].exclude_shapes.end(), name) !=
          masks[k].exclude_shapes.end())
        return Status::failure(file, where + ": \"" + name + "\" is both included and excluded");
  }
  return Status::success();
}

std::string influenceTable(const Eigen::MatrixXd& influence, const solver::ShapeMask& solved,
                           const std::vector<std::string>& region_names, const std::vector<std::string>& shape_names) {
  size_t width = 5;
  for (const auto& name : shape_names)
    width = std::max(width, name.size());
  std::string text;
  char cell[64];
  std::snprintf(cell, sizeof cell, "%-*s", static_cast<int>(width), "shape");
  text += cell;
  for (const auto& region : region_names) {
    std::snprintf(cell, sizeof cell, " %12.12s", region.c_str());
    text += cell;
  }
  text += '\n';
  for (int i = 0; i < static_cast<int>(shape_names.size()); ++i) {
    std::snprintf(cell, sizeof cell, "%-*s", static_cast<int>(width), shape_names[static_cast<size_t>(i)].c_str());
    text += cell;
    for (int k = 0; k < static_cast<int>(region_names.size()); ++k) {
      // "-" marks a shape the region does not solve
      std::snprintf(cell, sizeof cell, " %11.3f%s", influence(k, i), solved(i, k) ? " " : "-");
      text += cell;
    }
    text += '\n';
  }
  return text;
}

} // namespace engine
