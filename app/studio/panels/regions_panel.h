#pragma once
// The sidebar's Regions section: one row per region (colour, show/hide, solo, name: a click selects the region the
// brush paints), Add / Remove / Suggest regions..., the rename field, and the shapes the selected region solves with
// their region influence.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "document.h"
#include "panels/studio_actions.h"

namespace studio {

// What the panel edits besides the project: the regions' look (presentation only; the project stores the masks),
// the selection and its rename field. The studio owns the fields; the panel gets them for the frame.
struct RegionsPanelUi {
  std::vector<glm::vec3>& colours; // #K
  std::vector<bool>& visible;      // #K
  int& solo;                       // the only region shown, -1 = none
  std::uint64_t& looks_revision;   // bumped whenever colours, visible or solo change (the renderer's styles follow)
  int& selected;                   // the brush's region, in [0, #K)
  int& rename_region;              // the region rename_buffer holds the name of (-1: refill it)
  char* rename_buffer;             // rename_capacity bytes, the field's text
  int rename_capacity;
  bool& rename_typing; // the field had the keyboard in the last frame
};

struct RegionsPanelContext {
  const Document& document;
  RegionsPanelUi ui;
  StudioActions& actions;
};

void drawRegionsPanel(RegionsPanelContext& context);

} // namespace studio
