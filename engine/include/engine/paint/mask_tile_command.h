#pragma once
// MaskTileCommand: the undo step of one paint stroke. It holds, for each 64x64 tile the stroke touched, a copy of
// that tile's values in every region; undo() and redo() swap the copies with the image, so after undo() the command
// holds the after-state and redo() restores it bit for bit (Blender's image_undo.cc stores modified tiles only).
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/texel_rect.h"
#include "engine/mask/mask_image.h"
#include "engine/paint/undo_command.h"

namespace engine {

// Tiles are 2^kMaskTileBits texels on a side (Blender: ED_IMAGE_UNDO_TILE_BITS 6).
constexpr int kMaskTileBits = 6;
constexpr int kMaskTileSize = 1 << kMaskTileBits;

class MaskTileCommand final : public UndoCommand {
public:
  struct Tile {
    TexelRect rect;            // the tile's texels, clipped to the image (edge tiles may be smaller than 64x64)
    std::vector<float> values; // #regions * rect.height() * rect.width(), planar [region][row][column]
  };

  // Records tiles of an edit that has already been applied to `mask`.
  // @param[in] mask    the edited image; must outlive the command and keep its size and #regions whenever this
  //                    command's undo()/redo() runs (the undo stack's linear order guarantees that)
  // @param[in] tiles   the before-state of every changed tile, inside the image, not overlapping
  // @param[in] label   text for the menu, e.g. "Paint region 2"
  MaskTileCommand(MaskImage* mask, std::vector<Tile> tiles, std::string label);

  void undo() override { swapTiles(); }
  void redo() override { swapTiles(); }
  // Sum of the tiles' values plus their bookkeeping, in bytes.
  std::size_t bytes() const override;
  // Union of the tiles' rectangles.
  TexelRect changedRect() const override { return rect_; }
  std::string label() const override { return label_; }

  int tileCount() const { return static_cast<int>(tiles_.size()); }
  const std::vector<Tile>& tiles() const { return tiles_; }

private:
  void swapTiles();

  MaskImage* mask_;
  int regions_;
  std::vector<Tile> tiles_;
  TexelRect rect_;
  std::string label_;
};

} // namespace engine
