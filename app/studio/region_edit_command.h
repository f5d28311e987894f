#pragma once
// RegionEditCommand: one undo step for a region edit (add, remove, rename): the mask planes (through an
// engine::MaskSwapCommand, when the image changed) and the region names change together.
#include <optional>
#include <string>
#include <vector>

#include "engine/paint/mask_swap_command.h"
#include "engine/paint/undo_command.h"

namespace studio {

class RegionEditCommand final : public engine::UndoCommand {
public:
  // Records an edit already applied to `*mask` and `*names`.
  // @param[in] mask          the edited masks, or null when only names changed (rename); must outlive the command
  // @param[in] mask_before   the masks before the edit (ignored when mask is null)
  // @param[in] names         the live region names; must outlive the command
  // @param[in] names_before  the names before the edit
  // @param[in] label         menu text, e.g. "Add region"
  RegionEditCommand(engine::MaskImage* mask, engine::MaskImage mask_before, std::vector<std::string>* names,
                    std::vector<std::string> names_before, std::string label);

  void undo() override;
  void redo() override;
  std::size_t bytes() const override;
  engine::TexelRect changedRect() const override;
  std::string label() const override { return label_; }

private:
  std::optional<engine::MaskSwapCommand> swap_;
  std::vector<std::string>* names_;
  std::vector<std::string> other_names_; // the names of the state not currently applied
  std::string label_;
};

} // namespace studio
