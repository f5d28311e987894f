#pragma once
// Helpers shared by the studio's UI tests (tests/ui) and GL tests (tests/gl).
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <cmath>
#include <filesystem>
#include <imgui.h>

#include "document.h"
#include "engine/sample/sample_project.h"
#include "studio.h"
#include "temp_dir.h"
#include "ui_theme.h"

namespace test_support {

// How long a test waits for a background job (solve, placement, suggestion, export, autosave) before it fails. A
// guard against a job that never ends, not a speed requirement: under ASan on a loaded 2-core machine a placement
// took over 120 s (the bound was 60-120 s then). The ctest timeout (900 s, 1800 s under ASan) is the outer guard.
inline constexpr double kJobWaitSeconds = 600.0;

// A Dear ImGui context without platform or renderer backend (Debian's imgui 1.86 has no null backend): display
// size set, font atlas built, no .ini file. The test drives io.MousePos / MouseDown / KeysDown itself.
class HeadlessImGui {
public:
  explicit HeadlessImGui(float width = 960.0f, float height = 600.0f) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(width, height);
    studio::loadFonts(1.0f);
    studio::applyTheme(1.0f);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(1)));
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;

  // Presses (down = true) or releases a key, by its GLFW code (what the GLFW backend writes into KeysDown).
  static void key(int glfw_key, bool down) { ImGui::GetIO().KeysDown[glfw_key] = down; }
  static void mouse(float x, float y, bool left_down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = left_down;
  }
};

// Writes the bundled sample project (engine::writeSampleProject) into `dir`/sample once per test and returns the
// project file.
inline std::filesystem::path writeSample(const TempDir& dir) {
  engine::SampleProjectSummary summary;
  const engine::Status status = engine::writeSampleProject(dir / "sample", &summary);
  EXPECT_TRUE(status.ok()) << status.text();
  return summary.project;
}

// Studio options for tests: popups off (the test answers through the API), no autosave timer.
inline studio::StudioOptions quietStudioOptions() {
  studio::StudioOptions options;
  options.popups = false;
  options.autosave_seconds = 0.0;
  return options;
}

// A face marker of the sample on the paintable layout, inside it (near uv (0.4, 0.55)), for drags. -1 if none.
inline int interiorMarker(const studio::Document& doc) {
  for (int q = 0; q < static_cast<int>(doc.marker_points.size()); ++q)
    if (doc.marker_points[q].face >= 0 && std::abs(doc.marker_uv(q, 0) - 0.4f) < 0.08f &&
        std::abs(doc.marker_uv(q, 1) - 0.55f) < 0.15f)
      return q;
  return -1;
}

} // namespace test_support
