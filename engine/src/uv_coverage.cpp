#include "engine/mask/uv_coverage.h"

#include <algorithm>
#include <cmath>

#include "uv_raster.h"

namespace engine {

bool uvTriangleContains(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c, double u,
                        double v) {
  return detail::TriangleTest(a, b, c)(u, v);
}

UvCoverage uvCoverage(const Mesh& mesh, const std::vector<bool>& faces, int width, int height) {
  assert(width >= 1 && height >= 1 && "coverage needs a non-empty image");
  assert((faces.empty() || faces.size() == static_cast<size_t>(mesh.faceCount())) && "one flag per face");
  UvCoverage coverage;
  coverage.width = width;
  coverage.height = height;
  coverage.covered.assign(static_cast<size_t>(width) * height, 0);

  detail::forEachUvTexel(mesh, faces, width, height, [&](int, int x, int y, double, double) {
    coverage.covered[static_cast<size_t>(y) * width + x] = 1;
  });
  return coverage;
}

} // namespace engine
