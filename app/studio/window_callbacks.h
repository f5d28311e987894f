#pragma once
// The GLFW callbacks that route window events to the Studio: a file dropped on the window opens it, closing the
// window goes through the unsaved-changes guard. They live in the studio library (not the executable) so that a
// test can call them directly: glfwPollEvents cannot fake a drop.
struct GLFWwindow;

namespace studio {

class Studio;

// Stores `studio` as the window's user pointer and installs onFileDrop and onWindowClose.
// @param[in] studio  must outlive the window, or be detached first with installWindowCallbacks(window, nullptr)
void installWindowCallbacks(GLFWwindow* window, Studio* studio);

// GLFW drop callback: asks the window's studio to open the first dropped path at the start of the next frame
// (Studio::requestOpen). Further paths are ignored. A window without a studio ignores drops.
void onFileDrop(GLFWwindow* window, int count, const char** paths);

// GLFW close callback: keeps the window open and asks the studio to quit (Studio::requestQuit), which asks first
// when there are unsaved changes.
void onWindowClose(GLFWwindow* window);

} // namespace studio
