#include "input_queue.h"

#include <GLFW/glfw3.h> // key codes only: the modifier keys

namespace studio {

void InputQueue::key(int key, KeyAction action) {
  if (key < 0 || key >= kKeyCount) return; // GLFW_KEY_UNKNOWN (-1): nothing ImGui could look up
  Event e{Type::kKey};
  e.code = key;
  e.action = action;
  events_.push_back(e);
}

void InputQueue::character(unsigned int codepoint) {
  Event e{Type::kChar};
  e.code = static_cast<int>(codepoint);
  events_.push_back(e);
}

void InputQueue::mouseButton(int button, bool down) {
  if (button < 0 || button >= kButtonCount) return;
  Event e{Type::kButton};
  e.code = button;
  e.down = down;
  events_.push_back(e);
  mouse_known_ = true;
}

void InputQueue::cursor(float x, float y) {
  Event e{Type::kCursor};
  e.x = x, e.y = y;
  events_.push_back(e);
  if (!cursor_) cursor_ = ImVec2(x, y); // the first click may be fed before this move: it happened here
}

void InputQueue::scroll(float dx, float dy) {
  Event e{Type::kScroll};
  e.x = dx, e.y = dy;
  events_.push_back(e);
}

int InputQueue::repeats(int key) const {
  for (const auto& [k, n] : repeats_)
    if (k == key) return n;
  return 0;
}

void InputQueue::feed(ImGuiIO& io) {
  repeats_.clear();
  fed_ = false;
  std::bitset<kKeyCount> key_changed;
  unsigned button_changed = 0;
  bool moved = false, text = false, wheeled = false, keys_written = false;
  // ImGui sets WantTextInput for the frame after a text field took the keyboard: what matters for the next chars.
  const bool text_field = io.WantTextInput;
  while (!events_.empty()) {
    const Event& e = events_.front();
    if (e.type == Type::kKey) {
      if (e.action == KeyAction::kRepeat) {
        if (key_changed[e.code]) break; // the press is seen first
        bool counted = false;
        for (auto& [k, n] : repeats_)
          if (k == e.code) ++n, counted = true;
        if (!counted) repeats_.push_back({e.code, 1});
      } else {
        const bool down = e.action == KeyAction::kPress;
        if (io.KeysDown[e.code] != down) {
          if (key_changed[e.code] || button_changed != 0 || (down && text)) break;
          io.KeysDown[e.code] = down;
          key_changed[e.code] = true;
          keys_written = true;
        }
      }
    } else if (e.type == Type::kChar) {
      if ((text_field && key_changed.any()) || button_changed != 0 || moved || wheeled) break;
      io.AddInputCharacter(static_cast<unsigned int>(e.code));
      text = true;
    } else if (e.type == Type::kButton) {
      if (buttons_[e.code] != e.down) {
        if ((button_changed & (1u << e.code)) != 0 || (moved && !e.down) || wheeled) break;
        buttons_[e.code] = e.down;
        button_changed |= 1u << e.code;
      }
    } else if (e.type == Type::kCursor) {
      if (button_changed != 0) break;
      cursor_ = ImVec2(e.x, e.y);
      moved = true;
    } else {
      if (button_changed != 0) break;
      io.MouseWheelH += e.x;
      io.MouseWheel += e.y;
      wheeled = true;
    }
    events_.pop_front();
    fed_ = true;
  }
  if (keys_written) {
    // The GLFW backend derives the modifiers from KeysDown the same way (its key callback is not installed).
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
  }
  if (mouse_known_)
    for (int b = 0; b < kButtonCount; ++b)
      io.MouseDown[b] = buttons_[b];
  // While events wait, the backend's cursor (where it is now) would run ahead of the buttons: use the queued one.
  if (cursor_ && (fed_ || !events_.empty())) io.MousePos = *cursor_;
}

} // namespace studio
