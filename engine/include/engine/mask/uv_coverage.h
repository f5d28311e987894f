#pragma once
// UvCoverage: which texels of a mask image lie on the paintable UV layout of a mesh. It depends only on the rig and
// the mask resolution, not on the mask values, so it is computed once and reused while masks are painted.
#include <Eigen/Core>
#include <cassert>
#include <cstdint>
#include <vector>

#include "engine/project/mesh.h"

namespace engine {

// UV centre of texel column x in an image `width` texels wide: (x + 0.5) / width, in double. Same convention as
// MaskImage::texelCenterU(); the Voronoi code uses these double versions everywhere so results are reproducible.
inline double texelCenterU(int x, int width) {
  return (x + 0.5) / width;
}
// UV centre of texel row y (counted from the top row) in an image `height` rows high: 1 - (y + 0.5) / height.
inline double texelCenterV(int y, int height) {
  return 1.0 - (y + 0.5) / height;
}

// True when the point (u, v) lies inside or on the border of the UV triangle (a, b, c), either winding.
//
// Each edge function is evaluated in double with the edge's endpoints in a fixed (lexicographic) order, so two
// triangles that share an edge give bit-identical values of opposite sign there: a point on a shared edge is in both
// (never in a crack). A triangle of zero area contains nothing.
bool uvTriangleContains(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c, double u,
                        double v);

struct UvCoverage {
  int width = 0;
  int height = 0;
  // width * height, row-major from the top row: 1 where the texel's UV centre is inside some selected triangle.
  std::vector<std::uint8_t> covered;

  bool at(int x, int y) const {
    assert(x >= 0 && x < width && y >= 0 && y < height && "texel out of range");
    return covered[static_cast<size_t>(y) * width + x] != 0;
  }
};

// Rasterizes the UV triangles of the selected faces: a texel is covered when its UV centre
// (texelCenterU(x), texelCenterV(y)) satisfies uvTriangleContains() for at least one selected face.
//
// @param[in] mesh    UV (#UV by 2) and FUV (#F by 3); UVs outside [0,1] simply cover no texel
// @param[in] faces   #F flags: which faces to rasterize (Rig::paintable_faces); empty = every face
// @param[in] width   texels per row, >= 1
// @param[in] height  rows, >= 1
// @return the coverage bitmap. Runs on all cores.
UvCoverage uvCoverage(const Mesh& mesh, const std::vector<bool>& faces, int width, int height);

} // namespace engine
