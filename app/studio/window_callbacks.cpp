#include "window_callbacks.h"

#include <GLFW/glfw3.h>

#include "studio.h"

namespace studio {

void installWindowCallbacks(GLFWwindow* window, Studio* studio) {
  glfwSetWindowUserPointer(window, studio);
  glfwSetDropCallback(window, studio != nullptr ? onFileDrop : nullptr);
  glfwSetWindowCloseCallback(window, studio != nullptr ? onWindowClose : nullptr);
}

void onFileDrop(GLFWwindow* window, int count, const char** paths) {
  auto* studio = static_cast<Studio*>(glfwGetWindowUserPointer(window));
  if (studio == nullptr || count < 1 || paths == nullptr || paths[0] == nullptr) return;
  studio->requestOpen(paths[0]);
}

void onWindowClose(GLFWwindow* window) {
  // The studio decides when to quit (unsaved changes guard); the main loop ends on quitRequested().
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  if (auto* studio = static_cast<Studio*>(glfwGetWindowUserPointer(window))) studio->requestQuit();
}

} // namespace studio
