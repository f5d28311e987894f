#include "engine/paint/region_edit_command.h"

#include <cassert>
#include <utility>

#include "engine/project/project_session.h"

namespace engine {

RegionEditCommand::RegionEditCommand(ProjectSession* session, std::optional<MaskImage> mask_before,
                                     std::vector<std::string> names_before, std::vector<KeptMaskFile> unreadable_before,
                                     std::string label)
    : session_(session), other_names_(std::move(names_before)), other_unreadable_(std::move(unreadable_before)),
      label_(std::move(label)) {
  assert(session != nullptr && "the session is required");
  if (mask_before) swap_.emplace(&session_->masks.image, std::move(*mask_before), label_);
}

void RegionEditCommand::swap() {
  if (swap_) swap_->redo(); // (a swap: undo and redo are the same)
  std::swap(session_->masks.region_names, other_names_);
  std::swap(session_->unreadable_masks, other_unreadable_);
  session_->notePending(parts());
}

unsigned RegionEditCommand::parts() const {
  return kPartRegions | (swap_ ? kPartMasks : 0u);
}

std::size_t RegionEditCommand::bytes() const {
  std::size_t total = sizeof(*this) + label_.capacity() + (swap_ ? swap_->bytes() : 0);
  for (const std::string& name : other_names_)
    total += name.capacity();
  for (const KeptMaskFile& kept : other_unreadable_)
    total += kept.region.capacity() + kept.file.native().capacity();
  return total;
}

TexelRect RegionEditCommand::changedRect() const {
  return swap_ ? swap_->changedRect() : TexelRect{};
}

} // namespace engine
