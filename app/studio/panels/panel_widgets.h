#pragma once
// What the studio's panels share: the colours of errors, warnings and good news, the fixed windows' flags and
// placement, and small layout helpers.
#include <glm/glm.hpp>
#include <imgui.h>
#include <string>

#include "screen_rect.h"

namespace studio {

inline const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
inline const ImVec4 kWarningColour(1.0f, 0.75f, 0.3f, 1.0f);
inline const ImVec4 kGoodColour(0.5f, 0.85f, 0.5f, 1.0f);

// A background job as a panel shows it: a progress bar while it runs.
struct JobProgress {
  bool running = false;
  double progress = 0.0; // [0, 1]
};

// The sidebar and the timeline: windows the layout places, which the user cannot move, resize or fold.
inline constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                                ImGuiWindowFlags_NoBringToFrontOnFocus;

// Puts the next window at `rect` (call before ImGui::Begin).
void placeWindow(const ScreenRect& rect);

// @param[in] colour  RGB in [0, 1]; alpha in [0, 1]
ImU32 toU32(const glm::vec3& colour, float alpha = 1.0f);

// Puts the next item, `width` pixels wide, on the current line when it fits there, else on a new line.
void sameLineIfFits(float width);

// `text` in `colour`, wrapped at the window's edge (errors and notices that can be long).
void wrappedText(const ImVec4& colour, const std::string& text);

} // namespace studio
