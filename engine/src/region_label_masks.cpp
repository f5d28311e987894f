#include "engine/suggest/region_label_masks.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "parallel_for.h"
#include "uv_raster.h"

namespace engine {
namespace {

// Each texel inside a selected triangle gets the triangle's barycentric blend of its corners' labels.
void rasterize(const Mesh& mesh, const std::vector<bool>& faces, const std::vector<int>& vertex_label, MaskImage& masks,
               std::vector<uint8_t>& covered) {
  detail::forEachUvTexel(mesh, faces, masks.width, masks.height, [&](int t, int x, int y, double u, double v) {
    const Eigen::Vector2d a = mesh.UV.row(mesh.FUV(t, 0)).cast<double>().transpose();
    const Eigen::Vector2d b = mesh.UV.row(mesh.FUV(t, 1)).cast<double>().transpose();
    const Eigen::Vector2d c = mesh.UV.row(mesh.FUV(t, 2)).cast<double>().transpose();
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    const double wb = ((u - a.x()) * (c.y() - a.y()) - (v - a.y()) * (c.x() - a.x())) / area;
    const double wc = ((b.x() - a.x()) * (v - a.y()) - (b.y() - a.y()) * (u - a.x())) / area;
    const double weights[3] = {1.0 - wb - wc, wb, wc};
    for (int k = 0; k < masks.regions; ++k)
      masks.at(k, x, y) = 0.0f;
    for (int corner = 0; corner < 3; ++corner)
      masks.at(vertex_label[static_cast<size_t>(mesh.F(t, corner))], x, y) +=
          static_cast<float>(std::clamp(weights[corner], 0.0, 1.0));
    covered[static_cast<size_t>(y) * masks.width + x] = 1;
  });
}

// Every uncovered texel copies the values of the nearest covered texel in 4-neighbour steps (breadth first).
void extendOutward(MaskImage& masks, const std::vector<uint8_t>& covered) {
  const int width = masks.width, height = masks.height;
  const size_t n = masks.texelCount();
  std::vector<int> source(n, -1), queue;
  queue.reserve(n);
  for (size_t t = 0; t < n; ++t)
    if (covered[t]) {
      source[t] = static_cast<int>(t);
      queue.push_back(static_cast<int>(t));
    }
  if (queue.empty()) return;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int t = queue[head], x = t % width, y = t / width;
    const int neighbours[4] = {x > 0 ? t - 1 : -1, x + 1 < width ? t + 1 : -1, y > 0 ? t - width : -1,
                               y + 1 < height ? t + width : -1};
    for (const int next : neighbours)
      if (next >= 0 && source[static_cast<size_t>(next)] < 0) {
        source[static_cast<size_t>(next)] = source[static_cast<size_t>(t)];
        queue.push_back(next);
      }
  }
  for (int k = 0; k < masks.regions; ++k) {
    float* plane = masks.plane(k);
    for (size_t t = 0; t < n; ++t)
      if (!covered[t]) plane[t] = plane[static_cast<size_t>(source[t])];
  }
}

// One box pass of radius r along a line of `count` values `stride` apart, the ends clamped (so a constant line, and
// the per-texel sum over the planes, stay unchanged).
void boxLine(float* line, int count, int stride, int r, std::vector<float>& scratch) {
  scratch.resize(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i)
    scratch[static_cast<size_t>(i)] = line[static_cast<size_t>(i) * stride];
  const auto at = [&](int i) { return scratch[static_cast<size_t>(std::clamp(i, 0, count - 1))]; };
  double sum = 0.0;
  for (int i = -r; i <= r; ++i)
    sum += at(i);
  const double inv = 1.0 / (2 * r + 1);
  for (int i = 0; i < count; ++i) {
    line[static_cast<size_t>(i) * stride] = static_cast<float>(sum * inv);
    sum += at(i + r + 1) - at(i - r);
  }
}

// Three box passes of radius r approximate a Gaussian with variance r (r + 1); its 10%-90% edge is 2.563 sigma.
int boxRadius(double edge_texels) {
  const double sigma = edge_texels / 2.563;
  return std::max(0, static_cast<int>(std::lround((std::sqrt(1.0 + 4.0 * sigma * sigma) - 1.0) / 2.0)));
}

// One vertical box pass of radius r over columns [x0, x1) of a plane: a running sum per column, row by row, so the
// plane is read in memory order (a column at a time would stride through it). `copy` holds the input.
void boxColumns(float* plane, const std::vector<float>& copy, int width, int height, int r, int x0, int x1) {
  std::vector<double> sum(static_cast<size_t>(x1 - x0), 0.0);
  const auto row = [&](int y) { return copy.data() + static_cast<size_t>(std::clamp(y, 0, height - 1)) * width; };
  for (int y = -r; y <= r; ++y)
    for (int x = x0; x < x1; ++x)
      sum[static_cast<size_t>(x - x0)] += row(y)[x];
  const double inv = 1.0 / (2 * r + 1);
  for (int y = 0; y < height; ++y) {
    float* out = plane + static_cast<size_t>(y) * width;
    const float *add = row(y + r + 1), *drop = row(y - r);
    for (int x = x0; x < x1; ++x) {
      double& s = sum[static_cast<size_t>(x - x0)];
      out[x] = static_cast<float>(s * inv);
      s += add[x] - drop[x];
    }
  }
}

void blur(MaskImage& masks, double feather_texels) {
  const int rx = boxRadius(feather_texels);
  const int ry = boxRadius(feather_texels * masks.height / std::max(1, masks.width));
  const int width = masks.width, height = masks.height;
  std::vector<float> copy;
  for (int k = 0; k < masks.regions; ++k) {
    float* plane = masks.plane(k);
    if (rx > 0)
      detail::parallelFor(height, [&](int begin, int end, int) {
        std::vector<float> scratch;
        for (int y = begin; y < end; ++y)
          for (int pass = 0; pass < 3; ++pass)
            boxLine(plane + static_cast<size_t>(y) * width, width, 1, rx, scratch);
      });
    for (int pass = 0; ry > 0 && pass < 3; ++pass) {
      copy.assign(plane, plane + masks.texelCount());
      detail::parallelFor(width,
                          [&](int begin, int end, int) { boxColumns(plane, copy, width, height, ry, begin, end); });
    }
  }
}

// Bilinear resampling of `work` to width x height, texel centres mapped through UV (clamped at the border).
MaskImage upsample(const MaskImage& work, int width, int height) {
  MaskImage out(width, height, work.regions, 0.0f);
  detail::parallelFor(height, [&](int begin, int end, int) {
    for (int y = begin; y < end; ++y) {
      const double wy = std::clamp((1.0 - texelCenterV(y, height)) * work.height - 0.5, 0.0, work.height - 1.0);
      const int y0 = static_cast<int>(wy), y1 = std::min(y0 + 1, work.height - 1);
      const float ty = static_cast<float>(wy - y0);
      for (int x = 0; x < width; ++x) {
        const double wx = std::clamp(texelCenterU(x, width) * work.width - 0.5, 0.0, work.width - 1.0);
        const int x0 = static_cast<int>(wx), x1 = std::min(x0 + 1, work.width - 1);
        const float tx = static_cast<float>(wx - x0);
        for (int k = 0; k < work.regions; ++k) {
          const float top = work.at(k, x0, y0) * (1 - tx) + work.at(k, x1, y0) * tx;
          const float bottom = work.at(k, x0, y1) * (1 - tx) + work.at(k, x1, y1) * tx;
          out.at(k, x, y) = top * (1 - ty) + bottom * ty;
        }
      }
    }
  });
  return out;
}

} // namespace

MaskImage regionLabelMasks(const Mesh& mesh, const std::vector<bool>& faces, const std::vector<int>& vertex_label,
                           int regions, int width, int height, double feather_texels) {
  assert(regions >= 1 && width >= 1 && height >= 1 && "a non-empty mask image");
  // A wide feather leaves nothing finer than its own scale, so the labels are rasterized and blurred at a resolution
  // where the blur's sigma is about 8 texels, then resampled bilinearly (2048^2 with the default feather: 64x fewer
  // texels to blur). Without a feather the work is done at full resolution.
  const int step = std::max(1, static_cast<int>(feather_texels / 2.563 / 8.0));
  const int work_width = (width + step - 1) / step, work_height = (height + step - 1) / step;
  MaskImage masks(work_width, work_height, regions, 0.0f);
  std::vector<uint8_t> covered(masks.texelCount(), 0);
  rasterize(mesh, faces, vertex_label, masks, covered);
  extendOutward(masks, covered);
  if (feather_texels > 0.0) blur(masks, feather_texels * work_width / width);
  if (step > 1) masks = upsample(masks, width, height);
  masks.normalize();
  return masks;
}

} // namespace engine
