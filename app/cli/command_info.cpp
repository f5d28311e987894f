// mocapblend info PROJECT|TAKE: a readable summary and every validation problem found.
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "command_spec.h"
#include "engine/core/printable.h"
#include "engine/export/take_output.h"
#include "engine/io/take_io.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/region_influence.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/solve/retarget.h"
#include "engine/solve/retarget_warnings.h"

namespace cli {
namespace {

namespace fs = std::filesystem;

void printTake(const engine::Take& take, const std::string& indent) {
  std::printf("%smarkers: %d\n%sframes:  %d at %g fps (%.2f s), first frame number %d\n", indent.c_str(),
              take.markerCount(), indent.c_str(), take.frameCount(), take.rate,
              take.rate > 0 ? take.frameCount() / take.rate : 0.0, take.first_frame);
  int with_gaps = 0;
  for (int m = 0; m < take.markerCount(); ++m) {
    int missing = 0, gaps = 0;
    bool in_gap = false;
    for (int f = 0; f < take.frameCount(); ++f) {
      const bool absent = !take.present(f, m);
      missing += absent;
      gaps += absent && !in_gap;
      in_gap = absent;
    }
    if (missing == 0) continue;
    if (with_gaps++ == 0) std::printf("%sgaps per marker:\n", indent.c_str());
    std::printf("%s  %-24s %6d missing samples in %d gap%s\n", indent.c_str(),
                engine::printable(take.labels[m]).c_str(), missing, gaps, gaps == 1 ? "" : "s");
  }
  if (with_gaps == 0) std::printf("%sgaps: none\n", indent.c_str());
}

int takeInfo(const std::string& path) {
  engine::Take take;
  if (auto s = engine::readTake(path, take); !s) return fail(s);
  std::printf("take %s\n", engine::printable(path).c_str());
  printTake(take, "  ");
  return 0;
}

// Where the basis poses come from: captured frames, the rig, or still missing.
void printBasis(const engine::Project& project) {
  int captured = 0, from_rig = 0;
  for (const auto& [name, frames] : project.basis_shapes)
    (frames.from_rig ? from_rig : captured)++;
  const size_t missing = project.shapesWithoutPose().size();
  std::printf("  basis: %d captured pose%s, %d from the rig, %zu missing; neutral %s frame %d\n", captured,
              captured == 1 ? "" : "s", from_rig, missing, project.basis_neutral.take.filename().c_str(),
              project.basis_neutral.first);
}

// The region influence table: the share of each shape's deformation each region's mask covers, and which shapes
// each region solves.
void printInfluence(const engine::Project& project, const engine::Rig& rig, const engine::MaskSet& masks) {
  const engine::VertexMaskSampling sampling = engine::vertexMaskSampling(rig.neutral, rig.paintable_faces);
  const engine::RegionInfluence influence = engine::regionInfluence(
      rig, sampling, engine::vertexRegionWeights(sampling, masks.image), project.min_influence, project.masks);
  std::vector<std::string> shape_names;
  for (const auto& s : rig.shapes)
    shape_names.push_back(s.name);
  std::printf("  region influence (share of each shape's deformation in the region; \"-\": not solved there,\n"
              "  below min influence %g or excluded):\n",
              project.min_influence);
  std::stringstream table(
      engine::influenceTable(influence.influence, influence.solved, masks.region_names, shape_names));
  for (std::string line; std::getline(table, line);)
    std::printf("    %s\n", engine::printable(line).c_str());
}

// The basis diagnostics, the marker-layout report and each take's head-marker fit.
void diagnose(const engine::Project& project, const engine::RetargetSetup& setup, engine::TakeCache& cache,
              std::vector<std::string>& warnings) {
  const engine::BasisDiagnostics diagnostics = engine::setupDiagnostics(project, setup);
  for (auto& w : engine::basisWarnings(diagnostics, setup.shape_names, setup.region_names))
    warnings.push_back(w);
  const auto layout = engine::observationReport(diagnostics, setup.shape_names, setup.region_names);
  std::printf("  marker layout:%s\n", layout.empty() ? " every region observes every shape" : "");
  for (const auto& line : layout)
    std::printf("    %s\n", line.c_str());
  if (!setup.stabilizer.enabled()) return;
  for (const auto& take_path : project.takes) {
    engine::Status status;
    const engine::Take* take = cache.get(take_path, status);
    if (!take) continue; // reported above
    engine::RetargetSummary summary;
    if (!engine::takeHeadFit(setup, *take, take_path.string(), summary.head_rms)) continue;
    std::printf("  %s: %s\n", take_path.filename().c_str(),
                engine::headFitSummary(engine::headFitStats(summary.head_rms)).c_str());
    for (auto& w : engine::takeHeadWarnings(setup, *take, take_path.string(), summary))
      warnings.push_back(w);
  }
}

int projectInfo(const std::string& path) {
  std::vector<std::string> problems = engine::projectProblems(path);
  std::vector<std::string> warnings;
  engine::Project project;
  const engine::Status read = engine::readProject(path, project);
  if (!read) {
    std::printf("project %s\n", engine::printable(path).c_str());
  } else {
    std::printf("project %s\n", engine::printable(project.file.string()).c_str());
    std::printf("  shapes (%zu):", project.rig.shapes.size());
    for (const auto& s : project.rig.shapes)
      std::printf(" %s", engine::printable(s.name).c_str());
    std::printf("\n  face markers: %zu, head markers: %zu (%s)\n", project.face_markers.size(),
                project.head_markers.size(), project.head_markers.empty() ? "no stabilization" : "stabilized");
    std::printf("  regions (%zu):", project.masks.size());
    for (const auto& m : project.masks)
      std::printf(" %s", engine::printable(m.region).c_str());
    const bool relative = project.solver.regularization == solver::Regularization::relative;
    std::printf(
        "\n  solver: %s, %s, damping %g, smoothing %g (%s), min influence %g\n", engine::solveModeName(project.mode),
        solver::constraintName(project.solver.constraint), project.solver.damping, project.solver.smoothing,
        relative ? "relative to each region's data term"
                 : "absolute, mm^2: the file has no solver.regularization, so its numbers keep their old meaning",
        project.min_influence);

    // the files the project names: rig, masks, takes, basis
    engine::Rig rig;
    if (auto s = engine::loadRig(project.rig, rig); !s)
      problems.push_back(s.text());
    else
      std::printf("  rig: %d vertices, %d triangles, %d shapes\n", rig.vertexCount(), rig.neutral.faceCount(),
                  rig.shapeCount());
    engine::MaskSet masks;
    if (!project.masks.empty()) {
      if (auto s = engine::loadMaskSet(project.masks, masks); !s)
        problems.push_back(s.text());
      else
        std::printf("  masks: %d x %d\n", masks.width(), masks.height());
    }
    if (rig.shapeCount() > 0 && masks.regionCount() > 0 && project.mode == engine::SolveMode::localized)
      printInfluence(project, rig, masks);
    bool missing_uv = false;
    for (const auto& name : project.face_markers)
      if (!project.marker_uv.count(name)) {
        problems.push_back(path + ": markers.uv: face marker \"" + name + "\" has no UV (run place-markers)");
        missing_uv = true;
      }
    engine::TakeCache cache;
    for (const auto& take_path : project.takes) {
      engine::Status status;
      const engine::Take* take = cache.get(take_path, status);
      std::printf("  take %s\n", engine::printable(take_path.string()).c_str());
      if (!take) {
        problems.push_back(status.text());
        continue;
      }
      printTake(*take, "    ");
      engine::TakeBinding binding;
      if (auto s = engine::bindTake(*take, take_path.string(), project.face_markers, project.head_markers, binding); !s)
        problems.push_back(s.text());
    }
    printBasis(project);
    // the solve set-up needs a pose for every shape (the missing ones are listed as problems already); the missing
    // UVs are listed above, so the rest of the set-up is checked with the global solve, which needs none
    engine::RetargetOverrides overrides;
    if (missing_uv) overrides.mode = engine::SolveMode::global;
    engine::RetargetSetup setup;
    if (project.shapesWithoutPose().empty()) {
      if (auto s = engine::prepareRetarget(project, overrides, cache, setup); !s)
        problems.push_back(s.text());
      else
        diagnose(project, setup, cache, warnings);
    }
  }
  if (!warnings.empty()) {
    std::printf("  warnings (%zu):\n", warnings.size());
    for (const auto& w : warnings)
      std::printf("    - %s\n", w.c_str());
  }
  // report each problem once
  std::set<std::string> seen;
  std::vector<std::string> unique;
  for (auto& p : problems)
    if (seen.insert(p).second) unique.push_back(p);
  if (unique.empty()) {
    std::printf(warnings.empty() ? "  no problems found\n" : "  no problems found (but see the warnings)\n");
    return 0;
  }
  std::printf("  problems (%zu):\n", unique.size());
  for (const auto& p : unique)
    std::printf("    - %s\n", engine::printable(p).c_str());
  return fail(path + ": " + std::to_string(unique.size()) + " problem" + (unique.size() == 1 ? "" : "s") + " found");
}

int runInfo(const Arguments& args) {
  const std::string path = args.positionals()[0];
  return engine::lowerExtension(path) == ".json" ? projectInfo(path) : takeInfo(path);
}

} // namespace

const CommandSpec kInfo{
    .name = "info",
    .synopsis = "info PROJECT|TAKE",
    .summary = "a readable summary and every validation problem",
    .usage = "usage: mocapblend info PROJECT|TAKE",
    .help = R"(Prints a readable summary (shapes, markers, regions, frames, rate, gaps per marker) and every validation
problem found. Exits 1 when there are problems.
)",
    .positionals = {.label = "one PROJECT or TAKE"},
    .run = runInfo,
};

} // namespace cli
