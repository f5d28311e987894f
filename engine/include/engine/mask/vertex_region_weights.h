#pragma once
// Per-vertex region weights r_k(v): the region masks sampled at each vertex of the rig, for the localized blend.
#include <Eigen/Core>
#include <vector>

#include "engine/mask/mask_image.h"
#include "engine/project/mesh.h"

namespace engine {

// Where each vertex reads the masks. Depends only on the rig, so it is computed once; the masks are then sampled
// again whenever they are painted (vertexRegionWeights()).
struct VertexMaskSampling {
  // #V: true for vertices of a paintable face.
  std::vector<bool> paintable;
  // #V: the paintable vertex whose UV this vertex samples: itself when paintable, else the nearest paintable vertex
  // of the neutral mesh in 3D (ties to the lower index); -1 for every vertex when no face is paintable.
  std::vector<int> source;
  // #V by 2: the UV sampled for each vertex (the UV of source's first paintable face corner, in face order).
  Mesh::RowsX2f uv;
};

// Builds the sampling for a rig's neutral mesh.
//
// A vertex is paintable if it belongs to a paintable face; it uses the UV of its first paintable face corner
// (faces in order, corners 0..2). Every other vertex (eyes, teeth, lashes) copies the sampling of the nearest
// paintable vertex in 3D, found with a uniform grid (exact: the same as testing every paintable vertex).
//
// @param[in] neutral          V #V by 3, UV, F and FUV #F by 3
// @param[in] paintable_faces  #F flags (Rig::paintable_faces); empty = every face
// @return the sampling, see VertexMaskSampling.
VertexMaskSampling vertexMaskSampling(const Mesh& neutral, const std::vector<bool>& paintable_faces);

// Samples the masks at every vertex.
//
// r_k(v) = bilinear sample of normalized mask k at sampling.uv(v) (maskBilinear(): texel-centre convention, clamped
// at the border). When no face is paintable (source == -1), r_k(v) = 1 / #regions.
//
// @param[in] sampling  vertexMaskSampling() of the rig
// @param[in] masks     normalized masks, regions >= 1
// @return #V by #regions matrix r, r(v, k) = r_k(v); each row sums to 1.
Eigen::MatrixXf vertexRegionWeights(const VertexMaskSampling& sampling, const MaskImage& masks);

} // namespace engine
