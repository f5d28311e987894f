// mocapblend-studio: paint region masks and play localized blendshape solves.
//   mocapblend-studio [PROJECT] [--frame N] [--screenshot FILE.png] [--size WxH]
#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <imgui.h>
#include <optional>
#include <string>

#include "render/gl_renderer.h"
#include "render/shader_directory.h"
#include "studio.h"
#include "studio_window.h"
#include "window_callbacks.h"

namespace {

constexpr const char* kUsage = "usage: mocapblend-studio [PROJECT] [--frame N] [--screenshot FILE.png] [--size WxH]\n"
                               "\n"
                               "  PROJECT              a mocapblend project.json to open\n"
                               "  --frame N            show frame N of the first take\n"
                               "  --screenshot FILE    render the UI, write the window to FILE (PNG) and exit\n"
                               "  --size WxH           window size in screen coordinates (default 1600x960)\n";

struct Arguments {
  std::optional<std::filesystem::path> project;
  int frame = 0;
  std::optional<std::filesystem::path> screenshot;
  int width = 1600, height = 960;
};

int fail(const std::string& text) {
  std::fprintf(stderr, "mocapblend-studio: error: %s\n", text.c_str());
  return 1;
}

// @return an empty string, or the problem with the command line
std::string parse(int argc, char** argv, Arguments& out) {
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
      if (v == nullptr || (out.frame = static_cast<int>(std::strtol(v, &end, 10)), *end != '\0') || out.frame < 0)
        return "--frame needs a frame number >= 0";
    } else if (arg == "--screenshot") {
      const char* v = value("--screenshot");
      if (v == nullptr) return "--screenshot needs a file name";
      out.screenshot = v;
    } else if (arg == "--size") {
      const char* v = value("--size");
      if (v == nullptr || std::sscanf(v, "%dx%d", &out.width, &out.height) != 2 || out.width < 320 || out.height < 240)
        return "--size needs WIDTHxHEIGHT, at least 320x240";
    } else if (arg.size() > 1 && arg[0] == '-') {
      return "unknown option \"" + arg + "\" (see --help)";
    } else if (!out.project) {
      out.project = arg;
    } else {
      return "more than one project given (\"" + out.project->string() + "\" and \"" + arg + "\")";
    }
  }
  return {};
}

} // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  Arguments args;
  if (const std::string problem = parse(argc, argv, args); !problem.empty()) return fail(problem);

  studio::StudioWindow window;
  std::string error;
  if (!window.create(args.width, args.height, "mocapblend studio", !args.screenshot, &error)) return fail(error);
  render::GlRenderer renderer;
  if (!renderer.init(render::shaderDirectory(), &error)) return 1; // init printed the shader and the driver log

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

  if (args.screenshot) {
    // Wait for the take's solve so the screenshot shows the solved frame, then let the layout settle.
    app.waitForSolve(120.0);
    for (int i = 0; i < 6; ++i) {
      window.beginFrame();
      app.frameTick(1.0 / 60.0);
      if (i == 0) app.clock().seek(args.frame);
      window.renderUi();
      if (i < 5) window.swap();
    }
    if (!window.writeScreenshot(*args.screenshot, &error)) return fail(error);
    return 0;
  }

  auto last = std::chrono::steady_clock::now();
  while (!app.quitRequested()) {
    window.beginFrame();
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    app.frameTick(seconds);
    window.renderUi();
    window.swap();
  }
  studio::installWindowCallbacks(window.handle(), nullptr);
  return 0;
}
