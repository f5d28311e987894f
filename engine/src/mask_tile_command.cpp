#include "engine/paint/mask_tile_command.h"

#include <cassert>
#include <utility>

namespace engine {

MaskTileCommand::MaskTileCommand(MaskImage* mask, std::vector<Tile> tiles, std::string label)
    : mask_(mask), regions_(mask ? mask->regions : 0), tiles_(std::move(tiles)), label_(std::move(label)) {
  assert(mask_ && "a tile command needs the image it edits");
  for (const Tile& tile : tiles_) {
    assert(tile.rect.x0 >= 0 && tile.rect.y0 >= 0 && tile.rect.x1 <= mask_->width && tile.rect.y1 <= mask_->height &&
           "tile must lie inside the image");
    assert(tile.values.size() == static_cast<std::size_t>(regions_) * tile.rect.width() * tile.rect.height() &&
           "tile must hold every region of its rectangle");
    rect_.unite(tile.rect);
  }
}

std::size_t MaskTileCommand::bytes() const {
  std::size_t total = sizeof(*this) + label_.capacity() + tiles_.capacity() * sizeof(Tile);
  for (const Tile& tile : tiles_)
    total += tile.values.capacity() * sizeof(float);
  return total;
}

void MaskTileCommand::swapTiles() {
  // The stack replays commands in order, so the image must have the shape it had when the stroke was recorded.
  assert(mask_->regions == regions_ && "mask regions changed under a tile command");
  const std::size_t plane = mask_->texelCount();
  for (Tile& tile : tiles_) {
    const int w = tile.rect.width();
    const int h = tile.rect.height();
    float* stored = tile.values.data();
    for (int r = 0; r < regions_; ++r) {
      for (int y = 0; y < h; ++y) {
        float* row =
            mask_->data.data() + r * plane + static_cast<std::size_t>(tile.rect.y0 + y) * mask_->width + tile.rect.x0;
        // Swapping (not copying) turns the stored before-state into the after-state, so redo is exact.
        for (int x = 0; x < w; ++x)
          std::swap(row[x], stored[x]);
        stored += w;
      }
    }
  }
}

} // namespace engine
