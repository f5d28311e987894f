#pragma once
// Soft UV masks from per-vertex region labels (for suggested masks): rasterize, then feather.
#include <vector>

#include "engine/mask/mask_image.h"
#include "engine/project/mesh.h"

namespace engine {

// Rasterizes the labels into the UV layout and feathers the boundaries.
//
// A texel whose centre lies in a selected triangle gets, for each region, the barycentric interpolation of the
// corners' one-hot labels; every other texel copies the nearest such texel (4-neighbour steps), so the blur does
// not pull zeros in from outside the layout. Each plane is then blurred by three box passes per axis (close to a
// Gaussian whose 10%-90% edge is `feather_texels` wide) and the texels are normalized to sum to 1.
// @param[in] mesh          UV and FUV, F for the labels
// @param[in] faces         #F flags: the triangles to rasterize (empty = all)
// @param[in] vertex_label  #V labels in [0, regions) (vertices of unselected triangles are not read)
// @param[in] regions       >= 1
// @param[in] width,height  >= 1
// @param[in] feather_texels  edge width in texels along x (scaled by height / width along y); 0 = no blur
MaskImage regionLabelMasks(const Mesh& mesh, const std::vector<bool>& faces, const std::vector<int>& vertex_label,
                           int regions, int width, int height, double feather_texels);

} // namespace engine
