#include "engine/paint/mask_swap_command.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace engine {

MaskSwapCommand::MaskSwapCommand(MaskImage* mask, MaskImage before, std::string label)
    : mask_(mask), other_(std::move(before)), label_(std::move(label)) {
  assert(mask_ && "a swap command needs the image it edits");
}

std::size_t MaskSwapCommand::bytes() const {
  return sizeof(*this) + label_.capacity() + other_.data.capacity() * sizeof(float);
}

TexelRect MaskSwapCommand::changedRect() const {
  return {0, 0, std::max(mask_->width, other_.width), std::max(mask_->height, other_.height)};
}

void MaskSwapCommand::swapImages() {
  std::swap(*mask_, other_);
}

} // namespace engine
