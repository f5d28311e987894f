#include "engine/paint/mask_undo_stack.h"

#include <cassert>
#include <utility>

namespace engine {

MaskUndoStack::MaskUndoStack(std::size_t memory_cap, int max_steps) : memory_cap_(memory_cap), max_steps_(max_steps) {
  assert(memory_cap > 0 && "the undo memory cap must be positive");
  assert(max_steps >= 1 && "the undo stack must keep at least one step");
}

// [SECTION] Push, undo, redo

void MaskUndoStack::pushCommand(std::unique_ptr<UndoCommand> command) {
  assert(command && "pushCommand needs a command");
  // A new edit makes the undone future unreachable.
  for (const Step& step : redo_)
    bytes_ -= step.bytes;
  redo_.clear();

  Step step;
  step.bytes = command->bytes();
  step.command = std::move(command);
  step.state = next_state_++;
  bytes_ += step.bytes;
  undo_.push_back(std::move(step));
  trim();
  ++revision_;
  if (on_change_) on_change_();
}

bool MaskUndoStack::undo() {
  if (undo_.empty()) return false;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  step.command->undo();
  dirty_.unite(step.command->changedRect());
  remeasure(step);
  redo_.push_back(std::move(step));
  trim();
  ++revision_;
  if (on_change_) on_change_();
  return true;
}

bool MaskUndoStack::redo() {
  if (redo_.empty()) return false;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  step.command->redo();
  dirty_.unite(step.command->changedRect());
  remeasure(step);
  undo_.push_back(std::move(step));
  trim();
  ++revision_;
  if (on_change_) on_change_();
  return true;
}

std::string MaskUndoStack::undoLabel() const {
  return undo_.empty() ? std::string() : undo_.back().command->label();
}

std::string MaskUndoStack::redoLabel() const {
  return redo_.empty() ? std::string() : redo_.back().command->label();
}

// [SECTION] Memory

void MaskUndoStack::setMemoryCap(std::size_t memory_cap) {
  assert(memory_cap > 0 && "the undo memory cap must be positive");
  memory_cap_ = memory_cap;
  trim();
}

void MaskUndoStack::remeasure(Step& step) {
  // A swap command's size changes when the edit changed the number of regions.
  bytes_ -= step.bytes;
  step.bytes = step.command->bytes();
  bytes_ += step.bytes;
}

void MaskUndoStack::trim() {
  // Oldest history goes first: the bottom of the undo steps, then the far end of the redo steps.
  while (!undo_.empty() && (bytes_ > memory_cap_ || static_cast<int>(undo_.size()) > max_steps_)) {
    bytes_ -= undo_.front().bytes;
    base_state_ = undo_.front().state; // undoing everything now only gets back to this state
    undo_.pop_front();
    ++dropped_;
  }
  while (!redo_.empty() && bytes_ > memory_cap_) {
    bytes_ -= redo_.front().bytes;
    redo_.erase(redo_.begin());
    ++dropped_;
  }
}

TexelRect MaskUndoStack::takeDirtyRect() {
  const TexelRect rect = dirty_;
  dirty_ = {};
  return rect;
}

void MaskUndoStack::clear() {
  base_state_ = currentState();
  dropped_ += static_cast<std::int64_t>(undo_.size() + redo_.size());
  undo_.clear();
  redo_.clear();
  bytes_ = 0;
}

} // namespace engine
