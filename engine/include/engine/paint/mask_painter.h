#pragma once
// MaskPainter: applies strokes (StrokeSamples + a Brush) to a MaskImage, headless. It keeps every texel's region
// values summing to 1, touches only the texels under each dab, records which texels changed (dirty rects for the
// GL texture) and captures each 64x64 tile's before-state the first time a stroke touches it, so a stroke becomes
// one MaskTileCommand on the undo stack.
//
// A stroke is opened and closed only through a StrokeUndoScope (see stroke_undo_scope.h), so begin and end cannot
// be unbalanced:
//   engine::MaskPainter painter(&mask);
//   { engine::StrokeUndoScope stroke(painter, &undo, brush);   // beginStroke
//     stroke.addSamples(samples);                              // any number of times, e.g. once per frame
//     stroke.endStroke(); }                                    // one undo step; without it the scope rolls back
//
// Dabs: consecutive samples are joined by dabs every Brush::spacing * radius (at least half a texel) along the
// segment, with pressure and radius interpolated linearly, so a fast pointer leaves no gaps; the first and the last
// sample always get a dab (the last one at endStroke). A dab of radius r at uv covers the texels whose UV centre
// lies within r of uv (a circle in UV, an ellipse in texels on a non-square image); a texel at distance d gets
// weight a = strength * pressure * Brush::falloff(d / r). Only texels in the dab's bounding box are visited.
// Opacity: for kPaint, kErase and kFill a texel keeps the largest weight any dab of the stroke gave it and is blended
// from its before-stroke value with that weight, so overlapping dabs do not build up and the result does not depend
// on the spacing. kSmooth blends the current values dab after dab.
// Mirror: with mirroring on, every dab (and fill seed) is repeated at u' = 2 * mirror_u - u, same v. For
// mirror_u = 0.5 the mirrored dab is applied to texel column width - 1 - x exactly, so the result is exactly
// symmetric.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/core/texel_rect.h"
#include "engine/mask/mask_image.h"
#include "engine/paint/brush.h"
#include "engine/paint/mask_tile_command.h"
#include "engine/paint/stroke_sample.h"

namespace engine {

class StrokeUndoScope;

class MaskPainter {
public:
  // @param[in] mask  the image to paint; must outlive the painter. Its size and #regions may change between
  //                  strokes (e.g. a region is added) but not during one.
  explicit MaskPainter(MaskImage* mask);
  MaskPainter(const MaskPainter&) = delete;
  MaskPainter& operator=(const MaskPainter&) = delete;

  // Turns mirror painting on or off; takes effect at the next stroke.
  // @param[in] enabled   repeat every dab mirrored across u = mirror_u
  // @param[in] mirror_u  the symmetry axis in UV, [0, 1]; 0.5 for a layout symmetric about the middle
  // @return ok, or a failure naming the bad mirror_u (the setting is then left unchanged)
  Status setMirror(bool enabled, float mirror_u = 0.5f);
  bool mirrorEnabled() const { return mirror_enabled_; }
  float mirrorU() const { return mirror_u_; }

  // True between a StrokeUndoScope's begin and its end or cancel.
  bool inStroke() const { return in_stroke_; }
  // Tiles the open stroke has touched so far (0 outside a stroke).
  int strokeTileCount() const { return static_cast<int>(tiles_.size()); }
  const MaskImage& mask() const { return *mask_; }

  // Union of every texel rectangle painting, cancelling or rolling back changed since the last call, then resets
  // it. Every texel whose value changed lies inside; texels that did not change may too. Undo/redo report theirs
  // through MaskUndoStack::takeDirtyRect().
  TexelRect takeDirtyRect();
  // The same rectangle without resetting it.
  const TexelRect& dirtyRect() const { return dirty_; }
  // Increases whenever painting changed the mask (once per addSamples call that changed texels, once for the
  // closing dab at endStroke, once per cancel): the live re-solve watches it during a stroke.
  std::uint64_t revision() const { return revision_; }

private:
  friend class StrokeUndoScope;

  struct StrokeTile {
    TexelRect rect;            // the tile, clipped to the image
    std::vector<float> before; // #regions * h * w values as the stroke found them, planar [region][row][column]
    std::vector<float> alpha;  // h * w: the largest dab weight so far (kPaint, kErase, kFill)
  };

  // Opens a stroke with `brush`. @return failure (and no stroke) if the brush does not fit the mask.
  Status beginStroke(const Brush& brush);
  // Applies samples to the open stroke. @return failure naming the first bad sample (index and value), in which
  // case none of `samples` is applied.
  Status addSamples(std::span<const StrokeSample> samples);
  // Closes the stroke. @return the tiles whose values changed as an undo command, or null if nothing changed.
  std::unique_ptr<MaskTileCommand> endStroke();
  // Closes the stroke and restores every touched tile's before-state exactly.
  void cancelStroke();

  void resetStroke();
  void applySample(const StrokeSample& sample);
  void dab(float u, float v, float radius, float pressure);
  void dabOnce(float u, float v, float radius, float weight, bool reflect);
  void smoothDab(float u, float v, float radius, float weight, bool reflect);
  void fill(float u, float v);
  void fillFrom(int seed_x, int seed_y);
  void blendTexel(int x, int y, float weight);
  int touchTile(int x, int y);
  float beforeValue(int region, int x, int y) const;
  void markWritten(int x, int y);

  MaskImage* mask_;
  bool mirror_enabled_ = false;
  float mirror_u_ = 0.5f;
  TexelRect dirty_;
  std::uint64_t revision_ = 0;

  // [SECTION] Open stroke
  bool in_stroke_ = false;
  Brush brush_;
  bool mirror_ = false; // the stroke's copy of the mirror settings
  float axis_u_ = 0.5f;
  int width_ = 0, height_ = 0, regions_ = 0, tiles_x_ = 0;
  std::vector<int> tile_slot_; // per tile of the image: index into tiles_, or -1 if untouched
  std::vector<StrokeTile> tiles_;
  int cached_tile_ = -1; // the tile index touchTile() looked up last, and its slot
  int cached_slot_ = -1;
  bool has_last_ = false;
  StrokeSample last_;
  float next_dab_ = 0.0f;         // distance along the path from `last_` to the next dab, UV units
  bool last_dab_at_last_ = false; // the newest dab sits exactly on `last_` (else endStroke adds one there)
  TexelRect written_;             // texels written since the last addSamples

  // Scratch reused across dabs so the per-dab path does not allocate.
  std::vector<float> texel_;         // #regions
  std::vector<float> smooth_window_; // #regions * window texels
  std::vector<std::uint32_t> fill_stamp_;
  std::uint32_t fill_generation_ = 0;
  std::vector<int> fill_stack_;
  std::vector<float> fill_reference_; // #regions: the seed texel's before-stroke values
  int last_fill_seed_ = -1;
};

} // namespace engine
