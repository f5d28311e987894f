// mocapblend retarget PROJECT [--take TAKE] [solver options] [--tolerance X] [--livelink] --out FILE
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "command_spec.h"
#include "engine/export/take_output.h"
#include "engine/project/project.h"
#include "engine/project/take_lookup.h"
#include "engine/solve/fit_report.h"
#include "engine/solve/retarget.h"
#include "engine/solve/retarget_warnings.h"
#include "engine/solve/take_weights.h"
#include "progress_bar.h"
#include "solver_options.h"

namespace cli {
namespace {

int runRetarget(const Arguments& args) {
  engine::RetargetOverrides overrides;
  std::string problem;
  if (!parseSolverOptions(args, overrides, problem)) return fail("retarget: " + problem);
  engine::TakeOutputOptions output;
  output.livelink = args.flag("--livelink");
  if (!args.number("--tolerance", output.tolerance, problem)) return fail("retarget: " + problem);
  if (output.tolerance && *output.tolerance < 0.0) return fail("retarget: --tolerance must be >= 0");
  const std::filesystem::path out_path(*args.value("--out")); // required by the spec
  if (const engine::Status s = engine::checkOutput(out_path, output); !s) return fail(s);

  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  std::filesystem::path take_path;
  if (const auto take = args.value("--take")) {
    engine::TakeLookup found;
    if (auto s = engine::findTake(project, engine::projectTakes(project), *take, engine::TakeScope::any_file, "--take",
                                  found);
        !s)
      return fail(s);
    take_path = found.path;
  } else if (!project.takes.empty()) {
    take_path = project.takes.front();
  } else {
    return fail(project.file.string() + ": takes: the project lists no takes; pass --take TAKE");
  }

  engine::TakeCache cache;
  engine::RetargetSetup setup;
  if (auto s = engine::prepareRetarget(project, overrides, cache, setup); !s) return fail(s);
  engine::Status status;
  const engine::Take* take = cache.get(take_path, status);
  if (!take) return fail(status);

  engine::RetargetSummary summary;
  ProgressBar bar("retarget");
  std::string report;
  std::vector<std::string> warnings, head_warnings;
  if (engine::lowerExtension(out_path) == ".csv" && !output.livelink) {
    // streamed: the weights of an hour-long take never sit in memory
    status = engine::writeTakeOutput(
        project, setup, *take, take_path.string(), out_path, output, summary, report, [&](double f) { bar.update(f); },
        &warnings);
    if (status) head_warnings = engine::takeHeadWarnings(setup, *take, take_path.string(), summary);
  } else {
    // the whole take's weights in memory, then the take freed before the writer builds its output (a glTF buffer,
    // the JSON curves), so the peak stays near the CSV path's (docs/RELIABILITY.md)
    engine::TakeWeights weights;
    status =
        engine::solveTakeWeights(setup, project, *take, take_path.string(), weights, [&](double f) { bar.update(f); });
    if (status) head_warnings = engine::takeHeadWarnings(setup, *take, take_path.string(), weights.summary);
    cache.release(take_path);
    take = nullptr;
    if (status) {
      summary = weights.summary;
      status = engine::writeWeightsOutput(project, weights, out_path, output, report, &warnings);
    }
  }
  if (!status) return fail(status);
  for (const auto& w : engine::setupWarnings(project, setup))
    warn(project.file.string() + ": " + w);
  for (const auto& w : warnings)
    warn(w);
  if (!report.empty()) std::printf("%s\n", report.c_str());
  std::printf("%s: %s\n", take_path.filename().c_str(), engine::fitReport(summary, setup.region_names).c_str());
  if (setup.stabilizer.enabled())
    std::printf("%s: %s\n", take_path.filename().c_str(),
                engine::headFitSummary(engine::headFitStats(summary.head_rms)).c_str());
  for (const auto& w : head_warnings)
    warn(w);
  const std::string of_frames = " of " + std::to_string(summary.frames) + " frames ";
  if (summary.too_few_head_frames > 0)
    warn(take_path.string() + ": " + std::to_string(summary.too_few_head_frames) + of_frames +
         "have fewer than 3 visible head markers and were not solved (they repeat the previous frame's weights)");
  if (summary.collinear_head_frames > 0)
    warn(take_path.string() + ": " + std::to_string(summary.collinear_head_frames) + of_frames +
         "have collinear visible head markers and were not solved (they repeat the previous frame's weights)");
  const int other = summary.unsolved_frames - summary.too_few_head_frames - summary.collinear_head_frames;
  if (other > 0)
    warn(take_path.string() + ": " + std::to_string(other) + of_frames +
         "have non-finite marker positions and were not solved (they repeat the previous frame's weights)");
  if (summary.iteration_limit_solves > 0)
    warn(take_path.string() + ": " + std::to_string(summary.iteration_limit_solves) +
         " region-frames stopped at the solver's iteration limit");
  return 0;
}

} // namespace

const CommandSpec kRetarget{
    .name = "retarget",
    .synopsis = "retarget PROJECT --out FILE",
    .summary = "solve a take's blendshape weights per region\n(.csv .anim .json .glb .gltf)",
    .usage = R"(usage: mocapblend retarget PROJECT [--take TAKE] [--mode localized|global] [--constraint simplex|box]
                           [--damping X] [--smoothing X] [--regularization relative|absolute]
                           [--min-influence X] [--tolerance X] [--livelink] --out FILE)",
    .help = withSolverOptionsHelp(
        R"(Solves the take's blendshape weights, per region (localized) or for the whole face (global).
  --take TAKE         the take to solve: a path, or the file name or stem of one of the project's takes
                      (default: the project's first take)
)",
        R"(  --out FILE          the format follows the extension:
      .csv            frame,time,<region>/<shape>,... one row per take frame
      .csv --livelink the Live Link Face layout: Timecode,BlendShapeCount,<52 ARKit names>,<9 rotations>;
                      rig shapes are matched to ARKit names without regard to case, Left/Right columns of a
                      side-less shape come from the regions whose names say left/right
      .anim           Maya animation (animImportExport), one curve per region/shape on blendShape1.weight,
                      named <shape>_<region> like the OBJ targets of `mocapblend export-rig`
      .json           the weights with their metadata (docs/EXPORT_FORMATS.md)
      .glb, .gltf     a glTF rig (the neutral with region-split morph targets) and the take's animation,
                      binary or JSON with an external .bin (docs/GLTF_EXPORT.md)
  --tolerance X       .anim and .json: drop keys that linear interpolation between the kept ones
                      reproduces to within X (weight units); prints the kept/total ratio
Options override the project's solver block.
)"),
    .positionals = {.label = "one PROJECT", .points_to_help = true},
    .with_value = withSolverOptions({"--take", "--tolerance"}),
    .flags = {"--livelink"},
    .required = {"--out FILE"},
    .run = runRetarget,
};

} // namespace cli
