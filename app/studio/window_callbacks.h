#pragma once
// The GLFW callbacks that route window events to the Studio: a file dropped on the window opens it, closing the
// window goes through the unsaved-changes guard, and keys, text and mouse events go into the studio's InputQueue
// (input_queue.h) instead of straight into Dear ImGui, so that no tap is lost at a low frame rate. They live in the
// studio library (not the executable) so that a test can install them on its own window: glfwPollEvents cannot fake
// a drop, and real X input (XTest) reaches them through GLFW.
struct GLFWwindow;

namespace studio {

class Studio;

// Stores `studio` as the window's user pointer and installs onFileDrop, onWindowClose and the input callbacks (key,
// char, mouse button, cursor position, scroll; focus and cursor-enter are forwarded to the ImGui GLFW backend when
// it is initialized). The backend must be initialized with install_callbacks = false.
// @param[in] studio  must outlive the window, or be detached first with installWindowCallbacks(window, nullptr),
//                    which removes every callback
void installWindowCallbacks(GLFWwindow* window, Studio* studio);

// GLFW drop callback: asks the window's studio to open the first dropped path at the start of the next frame
// (Studio::requestOpen); the other paths are ignored. Without a studio ignores drops.
void onFileDrop(GLFWwindow* window, int count, const char** paths);

// GLFW close callback: keeps the window open and asks the studio to quit (Studio::requestQuit), which asks first
// when there are unsaved changes.
void onWindowClose(GLFWwindow* window);

} // namespace studio
