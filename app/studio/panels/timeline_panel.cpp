// [SECTION] Transport and status
// [SECTION] Weight curves
// [SECTION] Head-fit strip
// [SECTION] Timeline
#include "panels/timeline_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui.h>
#include <limits>
#include <utility>

#include "engine/solve/fit_report.h"
#include "panels/timeline_layout.h"
#include "region_palette_colour.h"

namespace studio {
namespace {

bool solved(const TimelinePanelContext& context) {
  return context.solve.has_value() && context.solve->status.ok();
}

// The frame under the mouse in a strip of `frames` frames drawn `width` pixels wide from `origin_x`.
int frameAtMouse(float origin_x, float width, int frames) {
  const float t = (ImGui::GetIO().MousePos.x - origin_x) / std::max(width, 1.0f);
  return static_cast<int>(std::lround(t * (frames - 1)));
}

// [SECTION] Transport and status

void drawTransport(TimelinePanelContext& context) {
  const Document& doc = *context.document;
  PlaybackClock& clock = context.clock;
  const float s = context.ui_scale;
  ImGui::SetNextItemWidth(200.0f * s);
  // The project's takes and the basis takes (the training take: scrub it to pick a pose's frame).
  const std::vector<std::filesystem::path> takes = timelineTakes(doc.project);
  const std::string current = context.take.empty() ? "(no takes)" : context.take.filename().string();
  if (ImGui::BeginCombo("##take", current.c_str())) {
    for (int t = 0; t < static_cast<int>(takes.size()); ++t) {
      const bool basis_only = t >= static_cast<int>(doc.project.takes.size());
      const std::string label =
          takes[t].filename().string() + (basis_only ? "  (basis)" : "") + "##" + takes[t].string();
      if (ImGui::Selectable(label.c_str(), t == context.take_index)) context.actions.selectTake(t);
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("|<")) clock.seek(0);
  ImGui::SameLine();
  if (ImGui::Button("<")) clock.step(-1);
  ImGui::SameLine();
  if (ImGui::Button(clock.playing() ? "Pause" : "Play", ImVec2(60.0f * s, 0.0f))) clock.togglePlaying();
  ImGui::SameLine();
  if (ImGui::Button(">")) clock.step(1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) clock.seek(clock.frameCount() - 1);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &clock.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70.0f * s);
  static const float kSpeeds[] = {0.25f, 0.5f, 1.0f, 2.0f};
  static const char* kSpeedNames[] = {"0.25x", "0.5x", "1x", "2x"};
  int speed = 2;
  for (int i = 0; i < 4; ++i)
    if (std::abs(clock.speed - kSpeeds[i]) < 1e-6) speed = i;
  if (ImGui::Combo("##speed", &speed, kSpeedNames, 4)) clock.speed = kSpeeds[speed];
}

// The status parts go on the same line while they fit and wrap to the next one otherwise (never clipped).
void drawStatus(TimelinePanelContext& context) {
  const PlaybackClock& clock = context.clock;
  const std::optional<SolveResult>& solve = context.solve;
  char text[160];
  std::snprintf(text, sizeof text, "frame %d / %d  %.2f s @ %.0f fps", clock.frame(),
                std::max(clock.frameCount() - 1, 0), clock.time(), clock.rate());
  sameLineIfFits(ImGui::CalcTextSize(text).x);
  ImGui::TextUnformatted(text);
  const float bar = 160.0f * context.ui_scale;
  if (context.solve_job.running) {
    sameLineIfFits(bar);
    ImGui::ProgressBar(static_cast<float>(context.solve_job.progress), ImVec2(bar, 0.0f), "solving...");
  } else if (solved(context)) {
    std::snprintf(text, sizeof text, "solved %d frames in %.2f s, fit %.2f mm", solve->frame_count, solve->seconds,
                  solve->summary.mean_fit_rms);
    sameLineIfFits(ImGui::CalcTextSize(text).x);
    ImGui::TextDisabled("%s", text);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n(the weighted marker residual, mean over the frames of the regions that weight a marker)",
                        engine::fitReport(solve->summary, solve->setup ? solve->setup->region_names
                                                                       : context.document->masks.region_names)
                            .c_str());
  } else if (solve && !solve->shapes_without_pose.empty()) {
    std::snprintf(text, sizeof text, "not solved: %zu shape%s without a pose", solve->shapes_without_pose.size(),
                  solve->shapes_without_pose.size() == 1 ? "" : "s");
    sameLineIfFits(ImGui::CalcTextSize(text).x);
    ImGui::TextColored(kWarningColour, "%s", text);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", solve->status.text().c_str());
  } else if (solve) {
    sameLineIfFits(ImGui::CalcTextSize("solve failed").x);
    ImGui::TextColored(kErrorColour, "solve failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", solve->status.text().c_str());
  }
  if (context.export_job.running) {
    sameLineIfFits(bar);
    ImGui::ProgressBar(static_cast<float>(context.export_job.progress), ImVec2(bar, 0.0f), "exporting...");
  } else if (!context.export_message.empty()) {
    sameLineIfFits(ImGui::CalcTextSize(context.export_message.c_str()).x);
    ImGui::TextDisabled("%s", context.export_message.c_str());
  }
}

// [SECTION] Weight curves

// The brush region's four most expressive shapes, with a legend: ranked by the peak of a 1/4 s moving average, so
// sustained expressions win over frame-to-frame solver noise.
void drawCurves(const TimelinePanelContext& context, const ImVec2& origin, const glm::vec2& size, float legend_y) {
  const Document& doc = *context.document;
  const SolveResult& solve = *context.solve;
  const int frames = context.clock.frameCount();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  auto frameX = [&](double f) { return origin.x + static_cast<float>(f / (frames - 1)) * size.x; };
  const int shapes = solve.shape_count;
  const int region = std::min(context.brush_region, solve.region_count - 1);
  // At most one point per 3 pixels: keeps the draw list small (16-bit indices) and the curves readable.
  const int step = std::max(1, frames / std::max(1, static_cast<int>(size.x / 3.0f)));
  std::vector<std::pair<float, int>> busiest;
  const int window = std::max(1, static_cast<int>(context.clock.rate() / 4.0));
  for (int i = 0; i < shapes; ++i) {
    const auto row = solve.weights.row(static_cast<Eigen::Index>(region) * shapes + i);
    float sum = 0.0f, peak = 0.0f;
    for (int f = 0; f < frames; ++f) {
      sum += row(f) - (f >= window ? row(f - window) : 0.0f);
      peak = std::max(peak, sum / static_cast<float>(window));
    }
    if (peak > 0.05f) busiest.push_back({peak, i});
  }
  std::sort(busiest.rbegin(), busiest.rend());
  busiest.resize(std::min<size_t>(busiest.size(), 4));
  std::vector<ImVec2> points;
  float legend_x = origin.x + 6.0f;
  for (size_t n = 0; n < busiest.size(); ++n) {
    const int i = busiest[n].second;
    const auto row = solve.weights.row(static_cast<Eigen::Index>(region) * shapes + i);
    const ImU32 colour = toU32(regionPaletteColour(static_cast<int>(n) + 4), 0.9f);
    points.clear();
    for (int f = 0; f < frames; f += step)
      points.push_back(ImVec2(frameX(f), end.y - 4.0f - std::clamp(row(f), 0.0f, 1.0f) * (size.y - 8.0f)));
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, 1.5f);
    const std::string label =
        solve.region_count > 1 || doc.regionCount() == 1
            ? doc.masks.region_names[std::min(region, doc.regionCount() - 1)] + "/" + doc.rig.shapes[i].name
            : doc.rig.shapes[i].name;
    const float label_width = ImGui::CalcTextSize(label.c_str()).x;
    if (legend_x + label_width <= end.x) draw->AddText(ImVec2(legend_x, legend_y), colour, label.c_str());
    legend_x += label_width + 14.0f;
  }
}

// The scrub bar: the legend, the curves with second ticks, the tick numbers (timeline_layout.h), the playhead; a
// drag anywhere on it seeks.
void drawScrubBar(TimelinePanelContext& context, const glm::vec2& size) {
  PlaybackClock& clock = context.clock;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##scrub", ImVec2(size.x, size.y));
  const int frames = clock.frameCount();
  if (ImGui::IsItemActive() && frames > 0) clock.seek(frameAtMouse(origin.x, size.x, frames));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  draw->AddRectFilled(origin, end, IM_COL32(24, 25, 28, 255), 3.0f);
  if (frames <= 1) return;
  const ScrubBarLayout layout = scrubBarLayout(origin.y, size.y, ImGui::GetTextLineHeight());
  char label[16];
  std::snprintf(label, sizeof label, "%d", frames - 1);
  for (const Tick& tick : frameTicks(frames, clock.rate(), origin.x, size.x, ImGui::CalcTextSize(label).x)) {
    draw->AddLine(ImVec2(tick.x, layout.curves.top), ImVec2(tick.x, layout.curves.bottom), IM_COL32(48, 50, 56, 255));
    if (!tick.label || layout.labels.height() <= 0.0f) continue;
    std::snprintf(label, sizeof label, "%d", tick.frame);
    draw->AddText(ImVec2(tick.x + 3.0f, layout.labels.top + 1.0f), IM_COL32(110, 114, 122, 255), label);
  }
  const Document& doc = *context.document;
  if (solved(context) && context.solve->frame_count == frames && context.solve->shape_count == doc.rig.shapeCount())
    drawCurves(context, ImVec2(origin.x, layout.curves.top), glm::vec2(size.x, layout.curves.height()),
               layout.legend.height() > 0.0f ? layout.legend.top + 2.0f : layout.curves.top + 3.0f);
  // Playhead.
  const float x = origin.x + static_cast<float>(clock.frame()) / static_cast<float>(frames - 1) * size.x;
  draw->AddLine(ImVec2(x, origin.y), ImVec2(x, end.y), IM_COL32(255, 190, 60, 255), 2.0f);
}

// [SECTION] Head-fit strip

void drawHeadFitStrip(TimelinePanelContext& context, const glm::vec2& size) {
  const std::vector<float>& rms = context.head_fit.rms;
  const engine::HeadFitStats& stats = context.head_fit.stats;
  const int frames = static_cast<int>(rms.size());
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##headfit", ImVec2(size.x, size.y));
  const bool hovered = ImGui::IsItemHovered();
  if (ImGui::IsItemActive() && frames > 1) context.clock.seek(frameAtMouse(origin.x, size.x, frames));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  draw->AddRectFilled(origin, end, IM_COL32(20, 21, 24, 255), 2.0f);
  if (frames <= 1) return;
  // The scale keeps the threshold in view: the curve fills the strip only when frames go well past it.
  const double top = std::max(1.5 * stats.threshold_mm, 1.1 * stats.max_mm);
  auto frameX = [&](double f) { return origin.x + static_cast<float>(f / (frames - 1)) * size.x; };
  auto valueY = [&](double mm) {
    return end.y - 2.0f - static_cast<float>(std::clamp(mm / top, 0.0, 1.0)) * (size.y - 4.0f);
  };
  for (const auto& [first, last] : stats.over_runs)
    draw->AddRectFilled(ImVec2(frameX(first) - 0.5f, origin.y), ImVec2(frameX(last) + 0.5f, end.y),
                        IM_COL32(200, 70, 60, 70));
  draw->AddLine(ImVec2(origin.x, valueY(stats.threshold_mm)), ImVec2(end.x, valueY(stats.threshold_mm)),
                IM_COL32(230, 90, 70, 200), 1.0f);
  // One point per 2 pixels, each the largest value of its frames (spikes stay visible); NaN frames break the line.
  const int buckets = std::max(2, static_cast<int>(size.x / 2.0f));
  const int step = std::max(1, (frames + buckets - 1) / buckets);
  std::vector<ImVec2> points;
  auto flush = [&] {
    if (points.size() > 1)
      draw->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(120, 200, 230, 230), ImDrawFlags_None,
                        1.0f);
    points.clear();
  };
  for (int f = 0; f < frames; f += step) {
    float peak = std::numeric_limits<float>::quiet_NaN();
    for (int g = f; g < std::min(frames, f + step); ++g)
      if (std::isfinite(rms[g]) && !(rms[g] <= peak)) peak = rms[g];
    if (!std::isfinite(peak)) {
      flush();
      continue;
    }
    points.push_back(ImVec2(frameX(f + 0.5 * (step - 1)), valueY(peak)));
  }
  flush();
  const float x = frameX(context.clock.frame());
  draw->AddLine(ImVec2(x, origin.y), ImVec2(x, end.y), IM_COL32(255, 190, 60, 200), 1.0f);
  if (hovered) {
    const int f = std::clamp(frameAtMouse(origin.x, size.x, frames), 0, frames - 1);
    char value[64];
    if (std::isfinite(rms[f]))
      std::snprintf(value, sizeof value, "frame %d: %.2f mm", f, rms[f]);
    else
      std::snprintf(value, sizeof value, "frame %d: not aligned", f);
    ImGui::SetTooltip("%s\n%s\nthreshold %.1f mm: %d frame%s over%s", context.head_fit.summary.c_str(), value,
                      stats.threshold_mm, stats.over_frames, stats.over_frames == 1 ? "" : "s",
                      stats.over_runs.empty() ? "" : (" (" + engine::frameRunsText(stats.over_runs) + ")").c_str());
  }
}

} // namespace

// [SECTION] Timeline

void drawTimelinePanel(TimelinePanelContext& context) {
  placeWindow(context.rect);
  ImGui::Begin("Timeline", nullptr, kPanelFlags | ImGuiWindowFlags_NoScrollbar);
  if (context.document == nullptr) {
    ImGui::TextDisabled("no project");
    ImGui::End();
    return;
  }
  const float s = context.ui_scale;
  drawTransport(context);
  drawStatus(context);
  // Scrub bar with the weight curves behind it, and the head-marker fit in a strip under it.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const bool head_fit =
      !context.head_fit.rms.empty() && static_cast<int>(context.head_fit.rms.size()) == context.clock.frameCount();
  const float strip = head_fit ? 18.0f * s : 0.0f;
  const float spacing = head_fit ? ImGui::GetStyle().ItemSpacing.y : 0.0f;
  drawScrubBar(context, glm::vec2(avail.x, std::max(avail.y - strip - spacing, 30.0f * s)));
  if (head_fit) drawHeadFitStrip(context, glm::vec2(avail.x, strip));
  ImGui::End();
}

} // namespace studio
