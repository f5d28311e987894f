#pragma once
// MaskSwapCommand: a whole-image undo step for edits that are not strokes (adding, removing or reordering regions,
// loading or clearing a mask). It holds one other version of the image and swaps it with the live one, so it stores
// a single copy: the before-state while the edit is applied, the after-state while it is undone.
#include <cstddef>
#include <string>

#include "engine/mask/mask_image.h"
#include "engine/paint/undo_command.h"

namespace engine {

class MaskSwapCommand final : public UndoCommand {
public:
  // Records an edit that has already been applied to `*mask`:
  //   MaskImage before = mask; removeMaskRegion(mask, 2); stack.pushCommand(make_unique<MaskSwapCommand>(&mask,
  //   std::move(before), "Remove region 2"));
  // @param[in] mask    the edited image; must outlive the command
  // @param[in] before  the image as it was before the edit (any size or #regions)
  // @param[in] label   text for the menu
  MaskSwapCommand(MaskImage* mask, MaskImage before, std::string label);

  void undo() override { swapImages(); }
  void redo() override { swapImages(); }
  // The stored image's values plus bookkeeping, in bytes (changes if the edit changed #regions).
  std::size_t bytes() const override;
  // The whole image (the larger of the two sizes).
  TexelRect changedRect() const override;
  std::string label() const override { return label_; }

private:
  void swapImages();

  MaskImage* mask_;
  MaskImage other_;
  std::string label_;
};

} // namespace engine
