#include "window_callbacks.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "studio.h"

namespace studio {
namespace {

Studio* studioOf(GLFWwindow* window) {
  return static_cast<Studio*>(glfwGetWindowUserPointer(window));
}

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (Studio* studio = studioOf(window))
    studio->input().key(key, action == GLFW_PRESS    ? InputQueue::KeyAction::kPress
                             : action == GLFW_REPEAT ? InputQueue::KeyAction::kRepeat
                                                     : InputQueue::KeyAction::kRelease);
}

void onChar(GLFWwindow* window, unsigned int codepoint) {
  if (Studio* studio = studioOf(window)) studio->input().character(codepoint);
}

void onMouseButton(GLFWwindow* window, int button, int action, int /*mods*/) {
  Studio* studio = studioOf(window);
  if (studio == nullptr) return;
  InputQueue& input = studio->input();
  if (!input.cursorKnown()) {
    // A click before any motion (the window opened under the cursor): it happened where the cursor is.
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    input.cursor(static_cast<float>(x), static_cast<float>(y));
  }
  input.mouseButton(button, action == GLFW_PRESS);
}

void onCursor(GLFWwindow* window, double x, double y) {
  if (Studio* studio = studioOf(window)) studio->input().cursor(static_cast<float>(x), static_cast<float>(y));
}

void onScroll(GLFWwindow* window, double dx, double dy) {
  if (Studio* studio = studioOf(window)) studio->input().scroll(static_cast<float>(dx), static_cast<float>(dy));
}

// The backend needs focus and cursor-enter to place io.MousePos (it reads the cursor itself); without its data
// (a test's headless ImGui context) there is nothing to forward to.
bool backendReady() {
  return ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().BackendPlatformUserData != nullptr;
}

void onFocus(GLFWwindow* window, int focused) {
  if (backendReady()) ImGui_ImplGlfw_WindowFocusCallback(window, focused);
}

void onCursorEnter(GLFWwindow* window, int entered) {
  if (backendReady()) ImGui_ImplGlfw_CursorEnterCallback(window, entered);
}

} // namespace

void installWindowCallbacks(GLFWwindow* window, Studio* studio) {
  glfwSetWindowUserPointer(window, studio);
  const bool on = studio != nullptr;
  glfwSetDropCallback(window, on ? onFileDrop : nullptr);
  glfwSetWindowCloseCallback(window, on ? onWindowClose : nullptr);
  glfwSetKeyCallback(window, on ? onKey : nullptr);
  glfwSetCharCallback(window, on ? onChar : nullptr);
  glfwSetMouseButtonCallback(window, on ? onMouseButton : nullptr);
  glfwSetCursorPosCallback(window, on ? onCursor : nullptr);
  glfwSetScrollCallback(window, on ? onScroll : nullptr);
  glfwSetWindowFocusCallback(window, on ? onFocus : nullptr);
  glfwSetCursorEnterCallback(window, on ? onCursorEnter : nullptr);
}

void onFileDrop(GLFWwindow* window, int count, const char** paths) {
  auto* studio = studioOf(window);
  if (studio == nullptr || count < 1 || paths == nullptr || paths[0] == nullptr) return;
  studio->requestOpen(paths[0]);
}

void onWindowClose(GLFWwindow* window) {
  // The studio decides when to quit (unsaved changes guard); the main loop ends on quitRequested().
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  if (auto* studio = studioOf(window)) studio->requestQuit();
}

} // namespace studio
