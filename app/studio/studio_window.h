#pragma once
// StudioWindow: the GLFW window with an OpenGL 3.3 core context and the Dear ImGui GLFW + OpenGL3 backends.
#include <filesystem>
#include <string>

#include "engine/core/status.h"

struct GLFWwindow;

namespace studio {

class StudioWindow {
public:
  StudioWindow() = default;
  ~StudioWindow();
  StudioWindow(const StudioWindow&) = delete;
  StudioWindow& operator=(const StudioWindow&) = delete;

  // Opens the window, makes its context current, creates the ImGui context (dark theme, fonts at the monitor's
  // content scale) and initializes the backends.
  // @param[in] width, height  window size in screen coordinates
  // @return ok, or what failed (GLFW init, no 3.3 core context)
  engine::Status create(int width, int height, const std::string& title, bool vsync);
  GLFWwindow* handle() const { return window_; }
  // The monitor's content scale (1 on a standard display, 2 on HiDPI).
  float contentScale() const { return scale_; }

  // Takes the window's events and starts the backends' frame (call before Studio::frameTick).
  // @param[in] wait_seconds  0: poll; > 0: sleep until an event arrives (input, a resize, glfwPostEmptyEvent from
  //                          a finished job) or this long passed (Studio::idleSeconds)
  void beginFrame(double wait_seconds = 0.0);
  // Draws ImGui's draw data into the default framebuffer (call after Studio::frameTick), without swapping.
  void renderUi();
  void swap();
  // Writes the default framebuffer's back buffer (what renderUi drew) as a PNG, rows flipped to top-down.
  // @return ok, or a Status naming `path`
  engine::Status writeScreenshot(const std::filesystem::path& path);

private:
  GLFWwindow* window_ = nullptr;
  float scale_ = 1.0f;
  bool imgui_ = false;
};

} // namespace studio
