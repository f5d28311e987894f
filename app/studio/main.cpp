// mocapblend-studio: paint region masks and play localized blendshape solves.
//   mocapblend-studio [PROJECT] [--take NAME] [--frame N] [--screenshot FILE.png] [--size WxH] [--suggest-regions K]
#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <imgui.h>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/project/take_lookup.h"
#include "render/gl_renderer.h"
#include "render/shader_directory.h"
#include "studio.h"
#include "studio_window.h"
#include "ui_wake.h"
#include "window_callbacks.h"

namespace {

constexpr const char* kUsage =
    "usage: mocapblend-studio [PROJECT] [--take NAME] [--frame N] [--side-by-side] [--screenshot FILE.png]\n"
    "                         [--size WxH] [--suggest-regions K]\n"
    "\n"
    "  PROJECT              a mocapblend project.json to open\n"
    "  --take NAME          the take to show: the file name or path of one of the project's takes (default: the\n"
    "                       first)\n"
    "  --frame N            show frame N (0-based) of the take; past its end is an error\n"
    "  --side-by-side       split the 3D view: the global solve (left) against the localized one (right)\n"
    "  --screenshot FILE    render the UI, write the window to FILE (PNG) and exit; exits 1 when the project does\n"
    "                       not open or its take cannot be solved\n"
    "  --size WxH           window size in screen coordinates (default 1600x960)\n"
    "  --suggest-regions K  open the \"Suggest regions\" window and compute K regions (1 to 32), previewed in the\n"
    "                       views (with --screenshot: wait for it before the picture)\n";

struct Arguments {
  std::optional<std::filesystem::path> project;
  std::optional<std::string> take;
  std::optional<int> frame;
  std::optional<std::filesystem::path> screenshot;
  bool side_by_side = false;
  std::optional<int> suggest_regions;
  int width = 1600, height = 960;
};

int fail(const std::string& text) {
  std::fprintf(stderr, "mocapblend-studio: error: %s\n", text.c_str());
  return 1;
}
int fail(const engine::Status& status) {
  return fail(status.text());
}

// @return ok, or the problem with the command line
engine::Status parse(int argc, char** argv, Arguments& out) {
  auto bad = [](const std::string& problem) { return engine::Status::failure("", problem); };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)name;
      return argv[++i];
    };
    if (arg == "--frame") {
      const char* v = value("--frame");
      char* end = nullptr;
      const long frame = v == nullptr ? -1 : std::strtol(v, &end, 10);
      if (v == nullptr || *v == '\0' || *end != '\0' || frame < 0 || frame > std::numeric_limits<int>::max())
        return bad("--frame needs a frame number >= 0");
      out.frame = static_cast<int>(frame);
    } else if (arg == "--take") {
      const char* v = value("--take");
      if (v == nullptr || *v == '\0') return bad("--take needs a take's file name or path");
      out.take = v;
    } else if (arg == "--screenshot") {
      const char* v = value("--screenshot");
      if (v == nullptr) return bad("--screenshot needs a file name");
      out.screenshot = v;
    } else if (arg == "--suggest-regions") {
      const char* v = value("--suggest-regions");
      char* end = nullptr;
      const long k = v == nullptr ? -1 : std::strtol(v, &end, 10);
      if (v == nullptr || *v == '\0' || *end != '\0' || k < 1 || k > engine::kMaxSuggestedRegions)
        return bad("--suggest-regions needs a region count from 1 to 32");
      out.suggest_regions = static_cast<int>(k);
    } else if (arg == "--side-by-side") {
      out.side_by_side = true;
    } else if (arg == "--size") {
      const char* v = value("--size");
      if (v == nullptr || std::sscanf(v, "%dx%d", &out.width, &out.height) != 2 || out.width < 320 || out.height < 240)
        return bad("--size needs WIDTHxHEIGHT, at least 320x240");
    } else if (arg.size() > 1 && arg[0] == '-') {
      return bad("unknown option \"" + arg + "\" (see --help)");
    } else if (!out.project) {
      out.project = arg;
    } else {
      return bad("more than one project given (\"" + out.project->string() + "\" and \"" + arg + "\")");
    }
  }
  if (out.suggest_regions && !out.project) return bad("--suggest-regions needs a PROJECT");
  if ((out.take || out.frame) && !out.project)
    return bad(std::string(out.take ? "--take" : "--frame") + " needs a PROJECT");
  return engine::Status::success();
}

// The index of the timeline's take (studio::timelineTakes: the project's takes, then its basis takes) that `name`
// names: its path, or the file name or stem of one take (engine::findTake, as the command line's --take).
// @param[out] index  the take's index (unchanged on failure)
// @return ok, or a Status naming the project file when no take, or more than one, fits
engine::Status findTake(const engine::Project& project, const std::string& name, int& index) {
  engine::TakeLookup found;
  const engine::Status status = engine::findTake(project, studio::timelineTakes(project), name,
                                                 engine::TakeScope::project_takes, "--take", found);
  if (status) index = found.index;
  return status;
}

// Once the take's solve is in: ok when it solved and the requested frame is in the take, else the problem.
engine::Status solvedTake(const studio::Studio& app, const std::optional<int>& frame) {
  const auto& solve = app.solve();
  if (!solve) return engine::Status::failure("", "the take was not solved");
  if (!solve->status) return solve->status;
  if (frame && *frame >= solve->frame_count)
    return engine::Status::failure(solve->take_file.string(), "--frame " + std::to_string(*frame) +
                                                                  " is past the end of the take, which has " +
                                                                  std::to_string(solve->frame_count) + " frames (0-" +
                                                                  std::to_string(solve->frame_count - 1) + ")");
  return engine::Status::success();
}

} // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  Arguments args;
  if (const engine::Status s = parse(argc, argv, args); !s) return fail(s);

  studio::StudioWindow window;
  if (const engine::Status s = window.create(args.width, args.height, "mocapblend studio", !args.screenshot); !s)
    return fail(s);
  render::GlRenderer renderer;
  if (!renderer.init(render::shaderDirectory())) return 1; // init printed the shader and the driver log

  studio::StudioOptions options;
  options.ui_scale = window.contentScale();
  options.popups = !args.screenshot;
  options.keep_user_state = !args.screenshot; // a scripted screenshot leaves no recent entry or recovery file
  studio::Studio app(renderer, options);
  // Drops open projects, closing asks about unsaved changes (both through the studio, at its next frame).
  studio::installWindowCallbacks(window.handle(), &app);

  if (args.project && !app.openProject(*args.project)) {
    // openProject printed "mocapblend-studio: error: <file>: <problem>"; the UI shows it too.
    if (args.screenshot) return 1;
  }
  if (args.take && app.document()) {
    int index = 0;
    if (const engine::Status s = findTake(app.document()->project, *args.take, index); !s) return fail(s);
    app.selectTake(index);
  }
  // the take and frame asked for on the command line wait for the take's solve (the clock learns its length then)
  bool start_pending = app.document() && !app.timelineTake().empty();
  if (args.frame && app.document() && !start_pending)
    return fail(app.document()->project.file.string() + ": --frame: the project lists no takes");

  app.display().side_by_side = args.side_by_side;
  if (args.suggest_regions && app.document())
    app.suggestRegions(*args.suggest_regions, engine::SideSplit::automatic, engine::MaskSuggestionOptions{}.feather);
  if (args.screenshot) {
    // Wait for the take's solve so the screenshot shows the solved frame, then let the layout settle.
    if (start_pending && !app.waitForSolve(120.0)) return fail("the take's solve did not finish within 120 s");
    if (args.side_by_side && start_pending) {
      // the global solve starts when the split view is first drawn; wait for it too
      for (int i = 0; i < 3; ++i) {
        window.beginFrame();
        app.frameTick(1.0 / 60.0);
        window.renderUi();
        window.swap();
      }
      if (!app.waitForCompareSolve(120.0)) return fail("the global solve did not finish within 120 s");
    }
    // the suggestion is picked up by the first of the frames below, which then preview it
    if (args.suggest_regions && !app.waitForRegionSuggestion(120.0))
      return fail("the region suggestion did not finish within 120 s");
    for (int i = 0; i < 6; ++i) {
      window.beginFrame();
      app.frameTick(1.0 / 60.0);
      if (i == 0 && start_pending) {
        // a solve that failed has printed its error already; a frame past the end has not
        const engine::Status solved = solvedTake(app, args.frame);
        // (shapes without a pose are shown in the UI, not printed: say it here)
        const bool printed = app.solve() && !app.solve()->status && app.solve()->shapes_without_pose.empty();
        if (!solved) return printed ? 1 : fail(solved);
        app.clock().seek(args.frame.value_or(0));
      }
      window.renderUi();
      if (i < 5) window.swap();
    }
    if (args.suggest_regions && !app.regionSuggestion()) return fail(app.regionSuggestionError());
    if (const engine::Status s = window.writeScreenshot(*args.screenshot); !s) return fail(s);
    return 0;
  }

  // Event-driven frames: the loop sleeps while nothing plays, paints or runs; a finished job wakes it.
  studio::setUiWakeHandler([] { glfwPostEmptyEvent(); });
  auto last = std::chrono::steady_clock::now();
  while (!app.quitRequested()) {
    window.beginFrame(app.idleSeconds());
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    app.frameTick(seconds);
    if (start_pending && app.solve()) {
      start_pending = false;
      if (const engine::Status solved = solvedTake(app, args.frame); !solved) {
        if (app.solve()->status) fail(solved); // a failed solve has shown its own error
      } else if (args.frame) {
        app.clock().seek(*args.frame);
      }
    }
    window.renderUi();
    window.swap();
  }
  studio::setUiWakeHandler(nullptr);
  studio::installWindowCallbacks(window.handle(), nullptr);
  return 0;
}
