#pragma once
// One hidden GLFW window with an OpenGL 3.3 core context for the whole test run. GL tests need an X display
// (xvfb-run in CI): without DISPLAY they skip, or fail when CI=true / MOCAPBLEND_REQUIRE_DATA demand them.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <cstdlib>
#include <epoxy/gl.h>
#include <string>

#include "shared_data.h"

namespace test_support {

inline bool glTestsRequired() {
  const char* ci = std::getenv("CI");
  return sharedDataRequired() || (ci != nullptr && std::string(ci) == "true");
}

// The shared context, made current; nullptr (with `why`) if there is no display or no 3.3 core context.
inline GLFWwindow* glTestWindow(std::string& why) {
  static GLFWwindow* window = nullptr;
  static std::string failure;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || display[0] == '\0') {
      failure = "DISPLAY is not set (run the GL tests under xvfb-run)";
    } else if (!glfwInit()) {
      failure = "glfwInit failed on DISPLAY=" + std::string(display);
    } else {
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
      glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
      glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
      glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
      window = glfwCreateWindow(960, 600, "test_gl", nullptr, nullptr);
      if (window == nullptr) failure = "cannot create an OpenGL 3.3 core context";
    }
  }
  if (window != nullptr) glfwMakeContextCurrent(window);
  why = failure;
  return window;
}

} // namespace test_support

// Use at the top of a GL TEST body.
#define MOCAPBLEND_REQUIRE_GL()                                                                                        \
  do {                                                                                                                 \
    std::string why_;                                                                                                  \
    if (test_support::glTestWindow(why_) == nullptr) {                                                                 \
      if (test_support::glTestsRequired()) FAIL() << "GL tests are required here but: " << why_;                       \
      GTEST_SKIP() << why_;                                                                                            \
    }                                                                                                                  \
  } while (0)
