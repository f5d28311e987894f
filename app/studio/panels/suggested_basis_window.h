#pragma once
// The "Suggested basis" window: the result of "Suggest from take", one row per rig shape with its best hold, score,
// runner-ups and warnings; a click on a hold jumps the timeline there; Accept / Reject per row, Accept all confident.
#include <optional>

#include "engine/suggest/take_basis_suggestion.h"
#include "panels/studio_actions.h"

namespace studio {

struct SuggestedBasisWindowContext {
  const engine::TakeBasisSuggestion& suggestion;
  bool& open; // the window's close button clears it
  float ui_scale = 1.0f;
  StudioActions& actions;
};

void drawSuggestedBasisWindow(SuggestedBasisWindowContext& context);

} // namespace studio
