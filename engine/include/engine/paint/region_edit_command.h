#pragma once
// RegionEditCommand: one undo step for a region edit (add, remove, rename, reorder, a replacement of the masks):
// the mask planes (through a MaskSwapCommand, when the image changed), the region names and the session's list of
// unreadable mask files change together. It tells its ProjectSession which parts changed (regions, and the masks
// when the image did), so the session bumps their revisions and refreshes the weights.
#include <optional>
#include <string>
#include <vector>

#include "engine/mask/mask_image.h"
#include "engine/mask/mask_set.h"
#include "engine/paint/mask_swap_command.h"
#include "engine/paint/undo_command.h"

namespace engine {

class ProjectSession;

class RegionEditCommand final : public UndoCommand {
public:
  // Records an edit already applied to session->masks (and session->unreadable_masks).
  // @param[in] session            must outlive the command (the undo stack lives in it)
  // @param[in] mask_before        the masks before the edit, or nullopt when only names changed (rename)
  // @param[in] names_before       the region names before the edit
  // @param[in] unreadable_before  session->unreadable_masks before the edit
  // @param[in] label              menu text, e.g. "Add region brow"
  RegionEditCommand(ProjectSession* session, std::optional<MaskImage> mask_before,
                    std::vector<std::string> names_before, std::vector<KeptMaskFile> unreadable_before,
                    std::string label);

  void undo() override { swap(); }
  void redo() override { swap(); }
  std::size_t bytes() const override;
  TexelRect changedRect() const override;
  std::string label() const override { return label_; }
  // The SessionPart flags the edit changes: kPartRegions, and kPartMasks when the image changed.
  unsigned parts() const;

private:
  void swap();

  ProjectSession* session_;
  std::optional<MaskSwapCommand> swap_;
  std::vector<std::string> other_names_;       // the names of the state not currently applied
  std::vector<KeptMaskFile> other_unreadable_; // its unreadable mask files
  std::string label_;
};

} // namespace engine
