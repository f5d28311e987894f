#pragma once
// wakeUi: lets a background job wake the studio's main loop, which sleeps in glfwWaitEventsTimeout while nothing
// plays, paints or changes (Studio::idleSeconds). The window installs glfwPostEmptyEvent as the handler; without a
// handler (tests, --screenshot) waking does nothing. Safe to call from any thread.

namespace studio {

// @param[in] handler  called by wakeUi() from the job's thread; nullptr removes it
void setUiWakeHandler(void (*handler)());
// Calls the handler, if one is installed. Jobs call it when their result is ready.
void wakeUi();

} // namespace studio
