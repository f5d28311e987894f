#pragma once
// The "Suggest regions" window (the Regions panel's "Suggest regions..." button): K, sides, feather and Compute;
// once a suggestion lands, its regions and per-region report with Accept / Cancel while the views preview it.
// A free function over the state it needs; the studio applies the action it returns (studio_suggest.cpp).
#include <cstdint>
#include <imgui.h>
#include <optional>
#include <string>

#include "document.h"
#include "engine/suggest/mask_suggestion.h"
#include "mask_suggestion_job.h"

namespace studio {

struct SuggestRegionsUi {
  bool window = false; // the window is open
  int regions = 4;     // K, 1 to engine::kMaxSuggestedRegions
  engine::SideSplit sides = engine::SideSplit::automatic;
  double feather = engine::MaskSuggestionOptions{}.feather;
  MaskSuggestionJob job;
  std::uint64_t awaited = 0;                  // the job generation whose result is wanted (0: drop what lands)
  std::optional<MaskSuggestionResult> result; // the suggestion the views preview (while the window is open)
  std::string error;                          // the last suggestion's failure, shown in the window
};

enum class SuggestRegionsAction { kNone, kCompute, kAccept, kCancel };

// Draws the window when ui.window is set. Closing it (its title-bar button) returns kCancel.
// @param[in,out] ui        the window's fields and the suggestion shown
// @param[in]     document  the open project (its mask resolution and region count are shown)
// @param[in]     anchor    where the window first opens: its bottom-left corner, in ImGui pixels (over the timeline
//                          and the 3D view's lower left, so the head and the UV view stay visible)
// @param[in]     ui_scale  HiDPI content scale
// @return what the user asked for this frame
SuggestRegionsAction drawSuggestRegionsWindow(SuggestRegionsUi& ui, const Document& document, ImVec2 anchor,
                                              float ui_scale);

// "Suggest 4 regions" (the undo step's name).
std::string suggestRegionsLabel(int regions);

} // namespace studio
