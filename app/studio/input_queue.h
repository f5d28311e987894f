#pragma once
// InputQueue: the window's key, text and mouse events in the order they arrived, fed to Dear ImGui at most one state
// change per key or mouse button per frame.
//
// Debian's Dear ImGui 1.86 reads io.KeysDown / io.MouseDown once per frame and has no input queue (1.87 added one,
// io.AddKeyEvent, with the same "trickle" rule). At the few frames per second of software GL a tap whose press and
// release both arrive between two frames would never be seen, a click would be seen where the cursor is a frame
// later, and ImGui's time-based key repeat would fire during a short hold. The window's GLFW callbacks push here
// (window_callbacks.cpp); Studio::frameTick feeds one frame's worth before ImGui::NewFrame.
//
// Rules for one feed() (a rule that does not hold leaves the event and everything after it for the next frame):
//   - a key or mouse button changes state at most once;
//   - a key press waits after text was typed this frame, and text waits after a key change while a text field has
//     the keyboard (so "a", Backspace, "b" stay in order);
//   - a button release waits after the cursor moved this frame, so the last position of a drag is seen while the
//     button is still down;
//   - cursor moves and wheel steps wait after a button change, so a press is seen where it happened.
#include <bitset>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include <imgui.h>

namespace studio {

class InputQueue {
public:
  // [SECTION] Events, in arrival order (GLFW callbacks, or tests)
  // @param[in] key     GLFW key code (what the ImGui GLFW backend indexes io.KeysDown with), 0 <= key < 512
  // @param[in] action  kPress, kRelease or kRepeat (the OS auto-repeat of a held key: GLFW_REPEAT)
  enum class KeyAction { kPress, kRelease, kRepeat };
  void key(int key, KeyAction action);
  void character(unsigned int codepoint);
  // @param[in] button  0 left, 1 right, 2 middle, ... < 5
  void mouseButton(int button, bool down);
  // The cursor position in window coordinates (what GLFW's cursor-position callback reports).
  void cursor(float x, float y);
  void scroll(float dx, float dy);

  // Applies one frame's worth of events to `io` (see the rules above). Keys are written only when an event changes
  // them; once a mouse event was queued, io.MouseDown follows the queue's button state every frame (overriding the
  // platform backend, which reads the buttons as they are now), and io.MousePos the queued position while events
  // are pending. Without any event `io` is left as it is (headless tests set it directly).
  void feed(ImGuiIO& io);
  bool empty() const { return events_.empty(); }
  // Whether the last feed() applied at least one event.
  bool fedEvents() const { return fed_; }
  // The OS repeats of `key` that the last feed() applied (a held key auto-repeating; 0 for a tap or a short hold).
  int repeats(int key) const;
  // A cursor position was ever queued (the window's first click may come before any motion).
  bool cursorKnown() const { return cursor_.has_value(); }

private:
  enum class Type { kKey, kChar, kButton, kCursor, kScroll };
  struct Event {
    Type type;
    int code = 0; // key, button or codepoint
    KeyAction action = KeyAction::kPress;
    bool down = false;
    float x = 0.0f, y = 0.0f;
  };
  static constexpr int kKeyCount = 512;
  static constexpr int kButtonCount = 5;

  std::deque<Event> events_;
  bool mouse_known_ = false; // a button event was queued: io.MouseDown follows buttons_
  bool buttons_[kButtonCount] = {};
  std::optional<ImVec2> cursor_;             // the last fed cursor position
  std::vector<std::pair<int, int>> repeats_; // (key, count) of the last feed
  bool fed_ = false;
};

} // namespace studio
