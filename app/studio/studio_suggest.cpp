// Studio suggested regions: "Suggest regions..." in the background (MaskSuggestionJob), the preview of its masks in
// the views, Accept (one undo step replacing the masks and region names) and Cancel. The window is
// panels/suggest_regions_panel.cpp; the preview reaches the renderer in Studio::syncRenderer.
#include <algorithm>
#include <imgui.h>
#include <memory>
#include <utility>

#include "studio.h"

namespace studio {

void Studio::showSuggestRegions() {
  if (document_) suggest_regions_.window = true;
}

bool Studio::suggestRegions(int regions, engine::SideSplit sides, double feather) {
  SuggestRegionsUi& ui = suggest_regions_;
  if (!document_) return false;
  if (ui.job.running()) {
    ui.error = "a suggestion is still being computed";
    return false;
  }
  const Document& doc = *document_;
  engine::MaskSuggestionOptions options;
  options.regions = regions;
  options.sides = sides;
  options.feather = feather;
  // The document's resolution, so Accept swaps the masks without resampling them.
  options.width = doc.masks.width() > 0 ? doc.masks.width() : 1024;
  options.height = doc.masks.height() > 0 ? doc.masks.height() : 1024;
  MaskReportInputs report;
  report.min_influence = doc.project.min_influence;
  if (doc.markers_complete) {
    report.marker_names = doc.project.face_markers;
    report.marker_uv = doc.marker_uv;
  }
  ui.error.clear();
  ui.window = true;
  ui.awaited = ui.job.start(doc.rig, doc.sampling, options, report);
  return ui.awaited != 0;
}

void Studio::pollRegionSuggestion() {
  SuggestRegionsUi& ui = suggest_regions_;
  MaskSuggestionResult result;
  if (!ui.job.takeResult(result)) return;
  if (result.generation != ui.awaited) return; // cancelled while it ran, or another document
  ui.awaited = 0;
  if (!result.status) {
    ui.error = "could not suggest regions: " + result.status.text();
    ui.result.reset();
    return;
  }
  if (!ui.window) return; // closed while it ran: nothing to preview
  ui.result = std::move(result);
}

const MaskSuggestionResult* Studio::regionSuggestion() const {
  const SuggestRegionsUi& ui = suggest_regions_;
  return document_ && ui.window && ui.result ? &*ui.result : nullptr;
}

bool Studio::acceptRegionSuggestion() {
  const MaskSuggestionResult* shown = regionSuggestion();
  if (shown == nullptr || paint_.stroking()) return false;
  engine::MaskSuggestion& suggestion = suggest_regions_.result->suggestion;
  const int regions = static_cast<int>(suggestion.regions.size());
  // One step for the masks and the names, so Undo gives back exactly what was painted.
  if (const engine::Status s = document_->acceptMaskSuggestion(suggestion, suggestRegionsLabel(regions)); !s) {
    suggest_regions_.error = s.message;
    return false;
  }
  // The regions keep the colours the preview showed them in.
  region_colours_.clear();
  for (int k = 0; k < regions; ++k)
    region_colours_.push_back(regionPaletteColour(k));
  region_visible_.assign(static_cast<size_t>(regions), true);
  solo_region_ = -1;
  brush_.region = 0;
  rename_region_ = -1;
  ++styles_revision_;
  suggest_regions_.result.reset();
  suggest_regions_.window = false;
  return true;
}

void Studio::cancelRegionSuggestion() {
  SuggestRegionsUi& ui = suggest_regions_;
  ui.result.reset();
  ui.awaited = 0; // a suggestion still running is dropped when it lands
  ui.window = false;
  ui.error.clear();
}

void Studio::stopRegionSuggestion() {
  // engine::suggestMasks has no cancel; its result belongs to the old document.
  SuggestRegionsUi& ui = suggest_regions_;
  ui.job.wait();
  MaskSuggestionResult dropped;
  ui.job.takeResult(dropped);
  cancelRegionSuggestion();
}

void Studio::drawSuggestRegions() {
  if (!document_) return;
  SuggestRegionsUi& ui = suggest_regions_;
  const float margin = 8.0f * options_.ui_scale;
  const ImVec2 anchor(viewport_rect_.min.x + margin, ImGui::GetIO().DisplaySize.y - margin);
  switch (drawSuggestRegionsWindow(ui, *document_, anchor, options_.ui_scale)) {
  case SuggestRegionsAction::kCompute:
    suggestRegions(ui.regions, ui.sides, ui.feather);
    break;
  case SuggestRegionsAction::kAccept:
    acceptRegionSuggestion();
    break;
  case SuggestRegionsAction::kCancel:
    cancelRegionSuggestion();
    break;
  case SuggestRegionsAction::kNone:
    break;
  }
}

} // namespace studio
