#include "region_edit_command.h"

#include <cassert>
#include <utility>

namespace studio {

RegionEditCommand::RegionEditCommand(engine::MaskImage* mask, engine::MaskImage mask_before,
                                     std::vector<std::string>* names, std::vector<std::string> names_before,
                                     std::string label)
    : names_(names), other_names_(std::move(names_before)), label_(std::move(label)) {
  assert(names != nullptr && "the live names are required");
  if (mask != nullptr) swap_.emplace(mask, std::move(mask_before), label_);
}

void RegionEditCommand::undo() {
  if (swap_) swap_->undo();
  std::swap(*names_, other_names_);
}

void RegionEditCommand::redo() {
  if (swap_) swap_->redo();
  std::swap(*names_, other_names_);
}

std::size_t RegionEditCommand::bytes() const {
  std::size_t total = sizeof(*this) + (swap_ ? swap_->bytes() : 0);
  for (const std::string& name : other_names_)
    total += name.capacity();
  return total;
}

engine::TexelRect RegionEditCommand::changedRect() const {
  return swap_ ? swap_->changedRect() : engine::TexelRect{};
}

} // namespace studio
