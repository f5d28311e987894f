#pragma once
// The shortcuts overlay (F1, View > Shortcuts): every mouse gesture and key of the studio.

namespace studio {

struct HelpPanelContext {
  bool& open; // the window's close button clears it
};

void drawHelpPanel(HelpPanelContext& context);

} // namespace studio
