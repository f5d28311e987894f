#pragma once
// UndoCommand: one undoable edit on the MaskUndoStack. Paint strokes are MaskTileCommands; whole-image edits
// (adding, removing or reordering regions) are MaskSwapCommands; the app may add its own (region names, colours).
#include <cstddef>
#include <string>

#include "engine/core/texel_rect.h"

namespace engine {

class UndoCommand {
public:
  virtual ~UndoCommand() = default;

  // Reverts the edit. Precondition: the edit is applied (it was just pushed, or redo() ran last).
  virtual void undo() = 0;
  // Re-applies the edit. Precondition: undo() ran last. redo() after undo() must restore the state exactly.
  virtual void redo() = 0;
  // Heap memory this command holds, in bytes; the stack's memory cap counts it. May change after undo()/redo().
  virtual std::size_t bytes() const = 0;
  // Mask texels that undo()/redo() change, for partial texture uploads; empty if the command changes no texels.
  // A command that changes the number of regions reports the whole image and the app must reallocate its texture.
  virtual TexelRect changedRect() const { return {}; }
  // Short text for an "Undo <label>" menu item; may be empty.
  virtual std::string label() const { return {}; }
};

} // namespace engine
