#include "ui_wake.h"

#include <atomic>

namespace studio {
namespace {

std::atomic<void (*)()> g_handler{nullptr};

} // namespace

void setUiWakeHandler(void (*handler)()) {
  g_handler.store(handler);
}

void wakeUi() {
  if (void (*handler)() = g_handler.load()) handler();
}

} // namespace studio
