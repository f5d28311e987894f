#pragma once
// MaskUndoStack: linear undo/redo history of mask edits under an explicit memory cap (imstb_textedit.h caps its
// undo buffer the same way). Each step is an UndoCommand: one paint stroke (MaskTileCommand), one whole-image edit
// (MaskSwapCommand) or an app command. It also tracks a revision counter and a saved marker so the app knows when
// to re-solve and whether the document has unsaved changes.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/texel_rect.h"
#include "engine/paint/undo_command.h"

namespace engine {

class MaskUndoStack {
public:
  static constexpr std::size_t kDefaultMemoryCap = std::size_t{256} << 20; // 256 MiB
  static constexpr int kDefaultMaxSteps = 1000;

  // @param[in] memory_cap  most bytes the undo and redo steps may hold together (> 0); the oldest steps are dropped
  //                        to stay under it
  // @param[in] max_steps   most undo steps kept (>= 1); the oldest are dropped beyond it
  explicit MaskUndoStack(std::size_t memory_cap = kDefaultMemoryCap, int max_steps = kDefaultMaxSteps);

  // Records an edit that the caller has ALREADY applied (pushCommand does not call redo()). Clears the redo steps,
  // bumps the revision, then drops the oldest steps until bytes() <= memoryCap() and undoCount() <= maxSteps(). A
  // single command larger than the cap is dropped too (the edit stays applied, it just cannot be undone).
  // @param[in] command  non-null
  void pushCommand(std::unique_ptr<UndoCommand> command);

  // Undoes the newest step and moves it to the redo steps. @return false if there is nothing to undo.
  bool undo();
  // Redoes the most recently undone step. @return false if there is nothing to redo.
  bool redo();

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  int undoCount() const { return static_cast<int>(undo_.size()); }
  int redoCount() const { return static_cast<int>(redo_.size()); }
  // Label of the step undo() / redo() would apply ("" if none).
  std::string undoLabel() const;
  std::string redoLabel() const;

  // Memory held by all undo and redo steps, in bytes; always <= memoryCap().
  std::size_t bytes() const { return bytes_; }
  std::size_t memoryCap() const { return memory_cap_; }
  // Changes the cap (> 0) and drops the oldest steps if needed.
  void setMemoryCap(std::size_t memory_cap);
  int maxSteps() const { return max_steps_; }
  // Steps dropped so far because of the cap or the step limit.
  std::int64_t droppedCount() const { return dropped_; }

  // Increases by one on every push, undo and redo: the masks changed, re-solve.
  std::uint64_t revision() const { return revision_; }
  // Called after every push, undo and redo (after the revision bump). Pass {} to remove it.
  void setChangeCallback(std::function<void()> callback) { on_change_ = std::move(callback); }
  // Remembers the current state as the saved document.
  void markSaved() { saved_state_ = currentState(); }
  // True when the current state differs from the one marked saved (undoing back to it makes this false again).
  bool isModified() const { return currentState() != saved_state_; }

  // Union of changedRect() of every step undone or redone since the last call, then resets it. Paint strokes
  // report their own rects through MaskPainter::takeDirtyRect().
  TexelRect takeDirtyRect();

  // Drops every step; the current state stays as it is (and stays saved or modified as it was).
  void clear();

private:
  struct Step {
    std::unique_ptr<UndoCommand> command;
    std::uint64_t state = 0; // id of the document state right after this step is applied
    std::size_t bytes = 0;   // command->bytes() when last measured
  };

  std::uint64_t currentState() const { return undo_.empty() ? base_state_ : undo_.back().state; }
  void trim();
  void remeasure(Step& step);

  std::size_t memory_cap_;
  int max_steps_;
  std::deque<Step> undo_;  // oldest first
  std::vector<Step> redo_; // back() is the next to redo
  std::size_t bytes_ = 0;
  std::int64_t dropped_ = 0;
  std::uint64_t revision_ = 0;
  std::uint64_t next_state_ = 1;
  std::uint64_t base_state_ = 0; // state with every undo step undone
  std::uint64_t saved_state_ = 0;
  TexelRect dirty_;
  std::function<void()> on_change_;
};

} // namespace engine
