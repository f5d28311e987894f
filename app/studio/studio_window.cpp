#include "studio_window.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb_image_write.h>
#include <vector>

#include "ui_theme.h"

namespace studio {
namespace {

void glfwError(int code, const char* text) {
  std::fprintf(stderr, "mocapblend-studio: GLFW error %d: %s\n", code, text);
}

} // namespace

StudioWindow::~StudioWindow() {
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

engine::Status StudioWindow::create(int width, int height, const std::string& title, bool vsync) {
  glfwSetErrorCallback(glfwError);
  if (!glfwInit())
    return engine::Status::failure(
        "", "cannot initialize GLFW (is DISPLAY set? run under xvfb-run on a machine without a display)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) return engine::Status::failure("", "cannot create a window with an OpenGL 3.3 core context");
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync ? 1 : 0);
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(window_, &sx, &sy);
  scale_ = std::clamp(std::max(sx, sy), 1.0f, 4.0f);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr; // the layout is fixed: nothing to remember
  loadFonts(scale_);
  applyTheme(scale_);
  // Our callbacks (window_callbacks.cpp) queue the input; the backend's would write io.KeysDown directly and lose
  // taps shorter than a frame.
  ImGui_ImplGlfw_InitForOpenGL(window_, false);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
  return engine::Status::success();
}

void StudioWindow::beginFrame(double wait_seconds) {
  if (wait_seconds > 0.0)
    glfwWaitEventsTimeout(wait_seconds);
  else
    glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
}

void StudioWindow::renderUi() {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void StudioWindow::swap() {
  glfwSwapBuffers(window_);
}

engine::Status StudioWindow::writeScreenshot(const std::filesystem::path& path) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL's first row is the bottom one.
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<unsigned char> flipped(pixels.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(flipped.data() + y * row, pixels.data() + (height - 1 - y) * row, row);
  if (stbi_write_png(path.string().c_str(), width, height, 3, flipped.data(), static_cast<int>(row)) == 0)
    return engine::Status::failure(path.string(), "cannot write the PNG");
  return engine::Status::success();
}

} // namespace studio
