#pragma once
// Real X input for the GL tests: the XTest extension (what xdotool uses) fakes key presses, pointer motion and
// button clicks at the X server, so they reach a GLFW window the way a user's do - through the server, GLFW's event
// processing and the window's callbacks. Debian has libXtst.so.6 (a dependency of the X stack) but its headers only
// come with libxtst-dev, so the three functions are looked up at run time.
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <string>

extern "C" Display* glfwGetX11Display(void); // GLFW/glfw3native.h, without its Xrandr include
extern "C" Window glfwGetX11Window(GLFWwindow* window);

namespace test_support {

class XTestInput {
public:
  XTestInput() = default;
  ~XTestInput() {
    if (library_ != nullptr) dlclose(library_);
  }
  XTestInput(const XTestInput&) = delete;
  XTestInput& operator=(const XTestInput&) = delete;

  // @return false (with `why`) without libXtst or the XTEST extension on GLFW's display
  bool open(std::string& why) {
    display_ = glfwGetX11Display();
    if (display_ == nullptr) return why = "GLFW has no X11 display", false;
    library_ = dlopen("libXtst.so.6", RTLD_NOW | RTLD_LOCAL);
    if (library_ == nullptr) return why = std::string("cannot load libXtst.so.6: ") + dlerror(), false;
    fake_key_ = reinterpret_cast<FakeKey>(dlsym(library_, "XTestFakeKeyEvent"));
    fake_button_ = reinterpret_cast<FakeButton>(dlsym(library_, "XTestFakeButtonEvent"));
    fake_motion_ = reinterpret_cast<FakeMotion>(dlsym(library_, "XTestFakeMotionEvent"));
    if (fake_key_ == nullptr || fake_button_ == nullptr || fake_motion_ == nullptr)
      return why = "libXtst.so.6 lacks the XTestFake* functions", false;
    int event = 0, error = 0, major = 0, minor = 0;
    if (!XQueryExtension(display_, "XTEST", &major, &event, &error))
      return why = "the X server has no XTEST extension", false;
    (void)minor;
    return true;
  }

  // @param[in] keysym    e.g. XK_x (X11/keysym.h)
  // @param[in] delay_ms  the server waits this long first (GLFW drops a second press of a key with the same
  //                      timestamp as a duplicate from the input method, which no hand can produce)
  void key(KeySym keysym, bool down, unsigned long delay_ms = 0) {
    fake_key_(display_, XKeysymToKeycode(display_, keysym), down ? True : False, delay_ms);
  }
  // Moves the pointer to a point of `window` (window coordinates).
  void moveTo(GLFWwindow* window, int x, int y) {
    int wx = 0, wy = 0;
    glfwGetWindowPos(window, &wx, &wy);
    fake_motion_(display_, DefaultScreen(display_), wx + x, wy + y, 0);
  }
  // @param[in] button  1 left, 2 middle, 3 right
  void button(unsigned button, bool down) { fake_button_(display_, button, down ? True : False, 0); }
  // Sends what was faked to the server and waits until it has processed it: the events are then waiting for the
  // next glfwPollEvents, all of them at once (the "between two frames" of a low frame rate).
  void flush() { XSync(display_, False); }

private:
  using FakeKey = int (*)(Display*, unsigned int, Bool, unsigned long);
  using FakeButton = int (*)(Display*, unsigned int, Bool, unsigned long);
  using FakeMotion = int (*)(Display*, int, int, int, unsigned long);
  Display* display_ = nullptr;
  void* library_ = nullptr;
  FakeKey fake_key_ = nullptr;
  FakeButton fake_button_ = nullptr;
  FakeMotion fake_motion_ = nullptr;
};

} // namespace test_support
