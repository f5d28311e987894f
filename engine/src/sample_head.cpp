#include "engine/sample/sample_head.h"

#include "sample_head_build.h"

namespace engine {

int SampleHead::shapeIndex(const std::string& name) const {
  for (size_t k = 0; k < shape_names.size(); ++k)
    if (shape_names[k] == name) return static_cast<int>(k);
  return -1;
}

SampleHead makeSampleHead(const SampleHeadOptions& options) {
  const sample::SampleHeadBuild build = sample::buildSampleHeadMesh(options);
  const sample::SampleShapeDeltas shapes = sample::buildSampleHeadShapes(build, options);
  SampleHead head;
  head.neutral = build.mesh;
  head.mirror_vertex = build.mirror;
  head.skin_vertex_count = build.skin_vertex_count;
  const sample::GridLayout& layout = build.layout;
  head.nose_base_v = static_cast<float>(layout.ringT(layout.nose_base_ring));
  head.mouth_v = static_cast<float>(layout.ringT(layout.mouth_ring));
  head.eye_v = static_cast<float>(layout.ringT(layout.eye_ring));

  // Absolute shapes: neutral + delta, rounded once to float (a zero delta gives the neutral's float exactly).
  head.shape_names = shapes.names;
  head.symmetric_shape_count = shapes.symmetric_count;
  for (const sample::RowsX3d& delta : shapes.deltas)
    head.shapes.push_back((build.V + delta).cast<float>());

  // Halves: the symmetric delta times s(x) and 1 - s(x), s rising smoothly across the midline.
  const int nv = static_cast<int>(build.V.rows());
  Eigen::VectorXd s(nv);
  for (int v = 0; v < nv; ++v)
    s(v) = sample::smoothStep(-1.5, 1.5, build.V(v, 0));
  for (int k = 0; k < shapes.symmetric_count; ++k) {
    const sample::RowsX3d& delta = shapes.deltas[k];
    const sample::RowsX3d left = delta.array().colwise() * s.array();
    const sample::RowsX3d right = delta - left;
    head.half_shape_names.push_back(shapes.names[k] + "_L");
    head.half_shapes.push_back((build.V + left).cast<float>());
    head.half_shape_source.push_back(k);
    head.half_shape_names.push_back(shapes.names[k] + "_R");
    head.half_shapes.push_back((build.V + right).cast<float>());
    head.half_shape_source.push_back(k);
  }
  return head;
}

} // namespace engine
