#include "engine/paint/mask_painter.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

namespace engine {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// Inclusive texel range [x_lo, x_hi] x [y_lo, y_hi] whose centres may lie within `r` of (u, v), clipped to the
// image, widened by one texel so that rounding here never drops a texel the exact distance test would keep.
struct TexelRange {
  int x_lo, x_hi, y_lo, y_hi;
  bool empty() const { return x_lo > x_hi || y_lo > y_hi; }
};

TexelRange dabRange(const MaskImage& mask, float u, float v, float r) {
  const double w = mask.width, h = mask.height;
  // Clamp in double before converting, so far-off samples cannot overflow the int conversion.
  auto column = [](double value, double size) { return static_cast<int>(std::clamp(value, -2.0, size + 1.0)); };
  TexelRange range;
  range.x_lo = std::max(0, column(std::ceil((u - r) * w - 0.5) - 1.0, w));
  range.x_hi = std::min(mask.width - 1, column(std::floor((u + r) * w - 0.5) + 1.0, w));
  range.y_lo = std::max(0, column(std::ceil((1.0 - v - r) * h - 0.5) - 1.0, h));
  range.y_hi = std::min(mask.height - 1, column(std::floor((1.0 - v + r) * h - 0.5) + 1.0, h));
  return range;
}

// Calls fn(x, y, d2) for every texel whose UV centre lies strictly within `r` of (u, v), d2 = squared distance in
// UV (so callers that can skip a texel early need no square root).
template <class Fn>
void forEachDabTexel(const MaskImage& mask, float u, float v, float r, Fn&& fn) {
  const TexelRange range = dabRange(mask, u, v, r);
  if (range.empty()) return;
  const float r2 = r * r;
  for (int y = range.y_lo; y <= range.y_hi; ++y) {
    const float dv = mask.texelCenterV(y) - v;
    const float dv2 = dv * dv;
    if (dv2 >= r2) continue;
    for (int x = range.x_lo; x <= range.x_hi; ++x) {
      const float du = mask.texelCenterU(x) - u;
      const float d2 = du * du + dv2;
      if (d2 >= r2) continue;
      fn(x, y, d2);
    }
  }
}

} // namespace

MaskPainter::MaskPainter(MaskImage* mask) : mask_(mask) {
  assert(mask_ && "a painter needs an image");
}

Status MaskPainter::setMirror(bool enabled, float mirror_u) {
  if (!(mirror_u >= 0.0f && mirror_u <= 1.0f))
    return Status::failure("", "mirror axis u = " + number(mirror_u) + " is outside [0, 1]");
  mirror_enabled_ = enabled;
  mirror_u_ = mirror_u;
  return Status::success();
}

TexelRect MaskPainter::takeDirtyRect() {
  const TexelRect rect = dirty_;
  dirty_ = {};
  return rect;
}

// [SECTION] Stroke lifecycle

Status MaskPainter::beginStroke(const Brush& brush) {
  assert(!in_stroke_ && "a stroke is already open on this painter");
  const MaskImage& mask = *mask_;
  assert(mask.data.size() == mask.texelCount() * static_cast<std::size_t>(mask.regions) &&
         "mask data must hold width * height * regions values");
  if (mask.width <= 0 || mask.height <= 0 || mask.regions <= 0)
    return Status::failure("", "cannot paint a mask of " + std::to_string(mask.width) + " x " +
                                   std::to_string(mask.height) + " texels with " + std::to_string(mask.regions) +
                                   " regions");
  if (Status status = brush.validate(mask.regions); !status) return status;

  brush_ = brush;
  mirror_ = mirror_enabled_;
  axis_u_ = mirror_u_;
  width_ = mask.width;
  height_ = mask.height;
  regions_ = mask.regions;
  tiles_x_ = (width_ + kMaskTileSize - 1) >> kMaskTileBits;
  const int tiles_y = (height_ + kMaskTileSize - 1) >> kMaskTileBits;
  tile_slot_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y, -1);
  tiles_.clear();
  cached_tile_ = -1;
  texel_.resize(regions_);
  has_last_ = false;
  next_dab_ = 0.0f;
  written_ = {};
  last_fill_seed_ = -1;
  in_stroke_ = true;
  return Status::success();
}

Status MaskPainter::addSamples(std::span<const StrokeSample> samples) {
  assert(in_stroke_ && "addSamples needs an open stroke");
  assert(mask_->width == width_ && mask_->height == height_ && mask_->regions == regions_ &&
         "the mask changed size during a stroke");
  // Validate everything first so that a bad sample leaves the stroke as it was.
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const StrokeSample& s = samples[i];
    if (!std::isfinite(s.uv.x()) || !std::isfinite(s.uv.y()))
      return Status::failure("", "stroke sample " + std::to_string(i) + " has a non-finite uv (" + number(s.uv.x()) +
                                     ", " + number(s.uv.y()) + ")");
    if (!(s.pressure >= 0.0f && s.pressure <= 1.0f))
      return Status::failure("", "stroke sample " + std::to_string(i) + " has pressure " + number(s.pressure) +
                                     " outside [0, 1]");
    if (!(s.radius >= 0.0f && s.radius <= 1.0f))
      return Status::failure("", "stroke sample " + std::to_string(i) + " has radius " + number(s.radius) +
                                     " outside [0, 1] (UV units; 0 = the brush radius)");
  }
  written_ = {};
  for (const StrokeSample& s : samples)
    applySample(s);
  if (!written_.empty()) {
    dirty_.unite(written_);
    ++revision_;
  }
  return Status::success();
}

std::unique_ptr<MaskTileCommand> MaskPainter::endStroke() {
  assert(in_stroke_ && "endStroke needs an open stroke");
  // Finish at the last sample, so a stroke reaches its end point as it starts at its first one.
  if (has_last_ && !last_dab_at_last_ && brush_.mode != BrushMode::kFill) {
    written_ = {};
    const float radius = last_.radius > 0.0f ? last_.radius : brush_.radius;
    dab(last_.uv.x(), last_.uv.y(), radius, last_.pressure);
    if (!written_.empty()) {
      dirty_.unite(written_);
      ++revision_;
    }
  }
  std::vector<MaskTileCommand::Tile> changed;
  changed.reserve(tiles_.size());
  const std::size_t plane = mask_->texelCount();
  for (StrokeTile& tile : tiles_) {
    // Keep only tiles whose values really changed: painting a region over itself costs no undo memory.
    const int w = tile.rect.width(), h = tile.rect.height();
    bool same = true;
    for (int r = 0; r < regions_ && same; ++r)
      for (int y = 0; y < h && same; ++y) {
        const float* row =
            mask_->data.data() + r * plane + static_cast<std::size_t>(tile.rect.y0 + y) * width_ + tile.rect.x0;
        same = std::memcmp(row, tile.before.data() + (static_cast<std::size_t>(r) * h + y) * w, sizeof(float) * w) == 0;
      }
    if (!same) changed.push_back({tile.rect, std::move(tile.before)});
  }
  resetStroke();
  if (changed.empty()) return nullptr;

  std::string label;
  switch (brush_.mode) {
  case BrushMode::kPaint:
    label = "Paint region " + std::to_string(brush_.region);
    break;
  case BrushMode::kErase:
    label = "Erase region " + std::to_string(brush_.region);
    break;
  case BrushMode::kSmooth:
    label = "Smooth";
    break;
  case BrushMode::kFill:
    label = "Fill region " + std::to_string(brush_.region);
    break;
  }
  return std::make_unique<MaskTileCommand>(mask_, std::move(changed), std::move(label));
}

void MaskPainter::cancelStroke() {
  assert(in_stroke_ && "cancelStroke needs an open stroke");
  const std::size_t plane = mask_->texelCount();
  for (const StrokeTile& tile : tiles_) {
    const int w = tile.rect.width(), h = tile.rect.height();
    for (int r = 0; r < regions_; ++r)
      for (int y = 0; y < h; ++y)
        std::memcpy(mask_->data.data() + r * plane + static_cast<std::size_t>(tile.rect.y0 + y) * width_ + tile.rect.x0,
                    tile.before.data() + (static_cast<std::size_t>(r) * h + y) * w, sizeof(float) * w);
    dirty_.unite(tile.rect);
  }
  if (!tiles_.empty()) ++revision_;
  resetStroke();
}

void MaskPainter::resetStroke() {
  for (const StrokeTile& tile : tiles_)
    tile_slot_[static_cast<std::size_t>(tile.rect.y0 >> kMaskTileBits) * tiles_x_ + (tile.rect.x0 >> kMaskTileBits)] =
        -1;
  tiles_.clear();
  cached_tile_ = -1;
  has_last_ = false;
  in_stroke_ = false;
}

// [SECTION] Dab placement

void MaskPainter::applySample(const StrokeSample& s) {
  if (brush_.mode == BrushMode::kFill) {
    // A paint bucket acts where the pointer is; there is nothing to interpolate between samples.
    fill(s.uv.x(), s.uv.y());
    last_ = s;
    has_last_ = true;
    return;
  }
  const float radius = s.radius > 0.0f ? s.radius : brush_.radius;
  // Never step less than half a texel: smaller steps cannot change the result but could cost millions of dabs.
  const double min_step = 0.5 / static_cast<double>(std::max(width_, height_));
  if (!has_last_) {
    dab(s.uv.x(), s.uv.y(), radius, s.pressure);
    next_dab_ = static_cast<float>(std::max(static_cast<double>(brush_.spacing) * radius, min_step));
    last_ = s;
    last_dab_at_last_ = true;
    has_last_ = true;
    return;
  }
  const float last_radius = last_.radius > 0.0f ? last_.radius : brush_.radius;
  const Eigen::Vector2d a = last_.uv.cast<double>();
  const Eigen::Vector2d delta = s.uv.cast<double>() - a;
  const double length = delta.norm();

  // Only the part of the segment within the largest radius of the image can paint: clip it to that box
  // (Liang-Barsky), so a sample far off the image cannot cost billions of dabs.
  const double reach = std::max(radius, last_radius);
  double t_in = 0.0, t_out = length;
  if (length > 0.0) {
    const Eigen::Vector2d dir = delta / length;
    for (int axis = 0; axis < 2 && t_in <= t_out; ++axis) {
      const double lo = -reach - a[axis], hi = 1.0 + reach - a[axis];
      if (dir[axis] == 0.0) {
        if (lo > 0.0 || hi < 0.0) t_in = length + 1.0; // parallel and outside
        continue;
      }
      const double t0 = lo / dir[axis], t1 = hi / dir[axis];
      t_in = std::max(t_in, std::min(t0, t1));
      t_out = std::min(t_out, std::max(t0, t1));
    }
  }

  // Walk the segment from the previous sample, dropping a dab every spacing * radius; the leftover distance
  // carries into the next segment so the spacing stays even across samples.
  double t = next_dab_;
  if (t < t_in) t = t_in; // skip the off-image part (the spacing phase there does not matter)
  bool dabbed = false;
  double last_dab_t = -1.0;
  while (t <= t_out) {
    const double f = length > 0.0 ? t / length : 1.0;
    const float r = static_cast<float>(last_radius + f * (radius - last_radius));
    const float p = static_cast<float>(last_.pressure + f * (s.pressure - last_.pressure));
    const Eigen::Vector2d uv = a + f * delta;
    dab(static_cast<float>(uv.x()), static_cast<float>(uv.y()), r, p);
    dabbed = true;
    last_dab_t = t;
    t += std::max(static_cast<double>(brush_.spacing) * r, min_step);
  }
  next_dab_ = static_cast<float>(std::max(t - length, 0.0));
  if (dabbed || length > 0.0) last_dab_at_last_ = dabbed && last_dab_t == length;
  last_ = s;
}

void MaskPainter::dab(float u, float v, float radius, float pressure) {
  const float weight = brush_.strength * pressure;
  if (!(weight > 0.0f)) return;
  auto one = [&](float du, bool reflect) {
    if (brush_.mode == BrushMode::kSmooth)
      smoothDab(du, v, radius, weight, reflect);
    else
      dabOnce(du, v, radius, weight, reflect);
  };
  one(u, false);
  if (!mirror_) return;
  // For the central axis the texel grid is symmetric, so reflecting texel columns is exact; for any other axis
  // the mirrored dab is placed geometrically.
  if (axis_u_ == 0.5f)
    one(u, true);
  else
    one(2.0f * axis_u_ - u, false);
}

// [SECTION] Paint, erase, fill

void MaskPainter::dabOnce(float u, float v, float radius, float weight, bool reflect) {
  const float inv_r = 1.0f / radius;
  forEachDabTexel(*mask_, u, v, radius, [&](int sx, int y, float d2) {
    const int x = reflect ? width_ - 1 - sx : sx;
    // Most texels under a dab already got the full weight from the dabs before it: skip them before the falloff.
    StrokeTile& tile = tiles_[touchTile(x, y)];
    if (tile.alpha[static_cast<std::size_t>(y - tile.rect.y0) * tile.rect.width() + (x - tile.rect.x0)] >= weight)
      return;
    const float a = weight * brush_.falloff(std::sqrt(d2) * inv_r);
    if (a > 0.0f) blendTexel(x, y, a);
  });
}

void MaskPainter::blendTexel(int x, int y, float weight) {
  StrokeTile& tile = tiles_[touchTile(x, y)];
  const int w = tile.rect.width(), h = tile.rect.height();
  const std::size_t local = static_cast<std::size_t>(y - tile.rect.y0) * w + (x - tile.rect.x0);
  // Opacity, not build-up: a texel only moves further if a dab gives it a larger weight than any before.
  if (weight <= tile.alpha[local]) return;
  tile.alpha[local] = weight;

  const std::size_t tile_plane = static_cast<std::size_t>(w) * h;
  const float* before = tile.before.data() + local;
  const int k = brush_.region;
  float* c = texel_.data();
  if (brush_.mode == BrushMode::kErase) {
    if (regions_ == 1) return; // one region always holds everything
    float others = 0.0f;
    for (int j = 0; j < regions_; ++j)
      if (j != k) others += before[j * tile_plane];
    // Target: region k emptied, its share spread over the others in proportion to them (equally if all are 0).
    for (int j = 0; j < regions_; ++j) {
      const float b = before[j * tile_plane];
      const float target = j == k ? 0.0f : (others > 0.0f ? b / others : 1.0f / static_cast<float>(regions_ - 1));
      c[j] = b + weight * (target - b);
    }
  } else {
    // kPaint and kFill: blend toward the one-hot vector of region k.
    for (int j = 0; j < regions_; ++j) {
      const float b = before[j * tile_plane];
      c[j] = b + weight * ((j == k ? 1.0f : 0.0f) - b);
    }
  }
  // The blend is convex so the sum is 1 up to rounding; dividing keeps it within float precision of 1.
  float sum = 0.0f;
  for (int j = 0; j < regions_; ++j)
    sum += c[j];
  const float inv = sum > 0.0f ? 1.0f / sum : 1.0f;
  const std::size_t plane = mask_->texelCount();
  float* out = mask_->data.data() + static_cast<std::size_t>(y) * width_ + x;
  for (int j = 0; j < regions_; ++j)
    out[j * plane] = c[j] * inv;
  markWritten(x, y);
}

void MaskPainter::fill(float u, float v) {
  // Clicking beside the image fills nothing (texelX/texelY would clamp to the border).
  if (!(u >= 0.0f && u <= 1.0f && v >= 0.0f && v <= 1.0f)) return;
  const int x = mask_->texelX(u), y = mask_->texelY(v);
  const int seed = y * width_ + x;
  if (seed == last_fill_seed_) return; // same bucket click: the result would be identical
  last_fill_seed_ = seed;
  if (fill_stamp_.size() != mask_->texelCount()) {
    fill_stamp_.assign(mask_->texelCount(), 0);
    fill_generation_ = 0;
  }
  if (++fill_generation_ == 0) { // wrapped: clear the stamps once every 2^32 fills
    std::fill(fill_stamp_.begin(), fill_stamp_.end(), 0);
    fill_generation_ = 1;
  }
  fillFrom(x, y);
  if (!mirror_) return;
  if (axis_u_ == 0.5f) {
    fillFrom(width_ - 1 - x, y); // exact column reflection, as for dabs
    return;
  }
  const float mirrored_u = 2.0f * axis_u_ - u;
  if (mirrored_u >= 0.0f && mirrored_u <= 1.0f) fillFrom(mask_->texelX(mirrored_u), y);
}

void MaskPainter::fillFrom(int seed_x, int seed_y) {
  const std::size_t seed = static_cast<std::size_t>(seed_y) * width_ + seed_x;
  if (fill_stamp_[seed] == fill_generation_) return; // the mirrored seed lies in the area just filled
  // Similarity is judged on the values the stroke began with, so filling again in one stroke is idempotent.
  std::vector<float>& reference = fill_reference_;
  reference.resize(regions_);
  for (int j = 0; j < regions_; ++j)
    reference[j] = beforeValue(j, seed_x, seed_y);
  const float tolerance = brush_.fill_tolerance;
  auto similar = [&](int x, int y) {
    for (int j = 0; j < regions_; ++j)
      if (std::fabs(beforeValue(j, x, y) - reference[j]) > tolerance) return false;
    return true;
  };
  // Iterative 4-connected flood fill; a one-texel diagonal line (8-connected) stops it.
  fill_stack_.clear();
  fill_stack_.push_back(static_cast<int>(seed));
  fill_stamp_[seed] = fill_generation_;
  while (!fill_stack_.empty()) {
    const int t = fill_stack_.back();
    fill_stack_.pop_back();
    const int x = t % width_, y = t / width_;
    blendTexel(x, y, brush_.strength);
    const int nx[4] = {x - 1, x + 1, x, x};
    const int ny[4] = {y, y, y - 1, y + 1};
    for (int i = 0; i < 4; ++i) {
      if (nx[i] < 0 || nx[i] >= width_ || ny[i] < 0 || ny[i] >= height_) continue;
      const std::size_t n = static_cast<std::size_t>(ny[i]) * width_ + nx[i];
      if (fill_stamp_[n] == fill_generation_ || !similar(nx[i], ny[i])) continue;
      fill_stamp_[n] = fill_generation_;
      fill_stack_.push_back(static_cast<int>(n));
    }
  }
}

// [SECTION] Smooth

void MaskPainter::smoothDab(float u, float v, float radius, float weight, bool reflect) {
  const TexelRange range = dabRange(*mask_, u, v, radius);
  if (range.empty()) return;
  // Texel columns actually written (reflected for the mirrored dab), plus a one-texel border for the 3x3 mean.
  const int wx_lo = reflect ? width_ - 1 - range.x_hi : range.x_lo;
  const int wx_hi = reflect ? width_ - 1 - range.x_lo : range.x_hi;
  const int x0 = std::max(0, wx_lo - 1), x1 = std::min(width_ - 1, wx_hi + 1);
  const int y0 = std::max(0, range.y_lo - 1), y1 = std::min(height_ - 1, range.y_hi + 1);
  const int ww = x1 - x0 + 1, wh = y1 - y0 + 1;
  const std::size_t window_plane = static_cast<std::size_t>(ww) * wh;
  // Snapshot the window first so that every texel of the dab averages the same pre-dab values (order-independent).
  smooth_window_.resize(window_plane * regions_);
  const std::size_t plane = mask_->texelCount();
  for (int j = 0; j < regions_; ++j)
    for (int y = y0; y <= y1; ++y)
      std::memcpy(smooth_window_.data() + j * window_plane + static_cast<std::size_t>(y - y0) * ww,
                  mask_->data.data() + j * plane + static_cast<std::size_t>(y) * width_ + x0, sizeof(float) * ww);

  float* c = texel_.data();
  const float inv_r = 1.0f / radius;
  forEachDabTexel(*mask_, u, v, radius, [&](int sx, int y, float d2) {
    const float a = weight * brush_.falloff(std::sqrt(d2) * inv_r);
    if (!(a > 0.0f)) return;
    const int x = reflect ? width_ - 1 - sx : sx;
    touchTile(x, y); // capture the tile before its first write
    const int lx = x - x0, ly = y - y0;
    const int nx0 = std::max(lx - 1, 0), nx1 = std::min(lx + 1, ww - 1);
    const int ny0 = std::max(ly - 1, 0), ny1 = std::min(ly + 1, wh - 1);
    const float inv_count = 1.0f / static_cast<float>((nx1 - nx0 + 1) * (ny1 - ny0 + 1));
    float sum = 0.0f;
    for (int j = 0; j < regions_; ++j) {
      const float* p = smooth_window_.data() + j * window_plane;
      float mean = 0.0f;
      for (int ny = ny0; ny <= ny1; ++ny)
        for (int nx = nx0; nx <= nx1; ++nx)
          mean += p[ny * ww + nx];
      mean *= inv_count;
      const float current = p[ly * ww + lx];
      c[j] = current + a * (mean - current);
      sum += c[j];
    }
    // The mean of normalized texels is normalized; dividing removes rounding drift.
    const float inv = sum > 0.0f ? 1.0f / sum : 1.0f;
    float* out = mask_->data.data() + static_cast<std::size_t>(y) * width_ + x;
    for (int j = 0; j < regions_; ++j)
      out[j * plane] = c[j] * inv;
    markWritten(x, y);
  });
}

// [SECTION] Tiles

int MaskPainter::touchTile(int x, int y) {
  const int index = (y >> kMaskTileBits) * tiles_x_ + (x >> kMaskTileBits);
  // Consecutive texels of a dab row almost always share a tile.
  if (index == cached_tile_) return cached_slot_;
  int& slot = tile_slot_[index];
  if (slot < 0) {
    // First touch in this stroke: copy the tile's before-state in every region.
    StrokeTile tile;
    tile.rect.x0 = (x >> kMaskTileBits) << kMaskTileBits;
    tile.rect.y0 = (y >> kMaskTileBits) << kMaskTileBits;
    tile.rect.x1 = std::min(tile.rect.x0 + kMaskTileSize, width_);
    tile.rect.y1 = std::min(tile.rect.y0 + kMaskTileSize, height_);
    const int w = tile.rect.width(), h = tile.rect.height();
    tile.before.reserve(static_cast<std::size_t>(regions_) * w * h);
    const std::size_t plane = mask_->texelCount();
    for (int r = 0; r < regions_; ++r)
      for (int ty = 0; ty < h; ++ty) {
        const float* row =
            mask_->data.data() + r * plane + static_cast<std::size_t>(tile.rect.y0 + ty) * width_ + tile.rect.x0;
        tile.before.insert(tile.before.end(), row, row + w);
      }
    tile.alpha.assign(static_cast<std::size_t>(w) * h, 0.0f);
    slot = static_cast<int>(tiles_.size());
    tiles_.push_back(std::move(tile));
  }
  cached_tile_ = index;
  cached_slot_ = slot;
  return slot;
}

float MaskPainter::beforeValue(int region, int x, int y) const {
  const int slot = tile_slot_[static_cast<std::size_t>(y >> kMaskTileBits) * tiles_x_ + (x >> kMaskTileBits)];
  if (slot < 0) return mask_->at(region, x, y); // untouched tiles still hold their before-state
  const StrokeTile& tile = tiles_[slot];
  const int w = tile.rect.width(), h = tile.rect.height();
  return tile.before[(static_cast<std::size_t>(region) * h + (y - tile.rect.y0)) * w + (x - tile.rect.x0)];
}

void MaskPainter::markWritten(int x, int y) {
  written_.unite({x, y, x + 1, y + 1});
}

} // namespace engine
