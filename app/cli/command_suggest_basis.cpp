// mocapblend suggest-basis PROJECT --take TAKE[,TAKE...]|all [--shapes a,b,...] [--min-score X] [--write]
//                          [--rest-from-rig]
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "command.h"
#include "command_spec.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/project/take_lookup.h"
#include "engine/solve/head_fit.h"
#include "engine/suggest/take_basis_suggestion.h"

namespace cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

std::string holdFrames(const engine::BasisHold& hold) {
  if (!hold.valid()) return "-";
  return hold.first == hold.last ? std::to_string(hold.first)
                                 : std::to_string(hold.first) + "-" + std::to_string(hold.last);
}

// The takes `text` names: "all" is every take of the project; else a comma-separated list, each a path or the file
// name or stem of one of the project's takes or basis takes (engine::findTake).
engine::Status resolveTakes(const std::string& text, const engine::Project& project, std::vector<fs::path>& takes) {
  takes.clear();
  if (text == "all") {
    takes = project.takes;
    return engine::Status::success();
  }
  const std::vector<fs::path> known = engine::projectTakes(project);
  for (const auto& item : splitList(text)) {
    engine::TakeLookup found;
    if (auto s = engine::findTake(project, known, item, engine::TakeScope::any_file, "--take", found); !s) return s;
    takes.push_back(found.path);
  }
  return engine::Status::success();
}

// "412-431", or "EyebrowsMoCap.trc 412-431" when several takes were searched.
std::string holdText(const engine::TakeBasisSuggestion& suggestion, const engine::BasisHold& hold) {
  if (suggestion.takes.size() < 2 || !hold.valid()) return holdFrames(hold);
  return suggestion.takes[hold.take].path.filename().string() + " " + holdFrames(hold);
}

void printTable(const engine::TakeBasisSuggestion& suggestion) {
  const int width = suggestion.takes.size() < 2 ? 11 : 30;
  std::printf("%-22s %-*s %6s %9s  %s\n", "shape", width, "frames", "score", "amplitude", "runner-up frames (score)");
  for (size_t s = 0; s < suggestion.shapes.size(); ++s) {
    const engine::ShapeSuggestion& shape = suggestion.shapes[s];
    std::string runners;
    for (const auto& r : shape.runner_ups) {
      char text[64];
      std::snprintf(text, sizeof(text), "%s%s (%.2f)", runners.empty() ? "" : ", ", holdText(suggestion, r).c_str(),
                    r.score);
      runners += text;
    }
    std::printf("%-22s %-*s %6.2f %9.2f  %s%s\n", suggestion.shape_names[s].c_str(), width,
                holdText(suggestion, shape.best).c_str(), shape.best.score, shape.best.amplitude,
                runners.empty() ? "-" : runners.c_str(), shape.confident ? "" : "   (not confident)");
  }
}

std::vector<std::string> suggestionWarnings(const engine::TakeBasisSuggestion& suggestion) {
  std::vector<std::string> warnings;
  const double min_score = suggestion.options.min_score;
  for (size_t s = 0; s < suggestion.shapes.size(); ++s) {
    const engine::ShapeSuggestion& shape = suggestion.shapes[s];
    const std::string name = "\"" + suggestion.shape_names[s] + "\"";
    char score[32];
    std::snprintf(score, sizeof(score), "%.2f", shape.best.score);
    if (!shape.best.valid())
      warnings.push_back(name + ": no frame of the take moves the markers this shape moves");
    else if (!shape.confident)
      warnings.push_back(
          name + ": no confident match (best score " + score + " at frames " + holdText(suggestion, shape.best) +
          ", below " + std::to_string(min_score).substr(0, 4) +
          "): the actor may never hold it in the searched takes; pick its frames by hand, or give it \"rig\"");
    for (int other : shape.overlaps)
      if (other > static_cast<int>(s))
        warnings.push_back(name + " and \"" + suggestion.shape_names[other] + "\" land on overlapping frames (" +
                           holdText(suggestion, shape.best) + " and " +
                           holdText(suggestion, suggestion.shapes[other].best) +
                           "): the take does not tell them apart there");
  }
  return warnings;
}

int runSuggestBasis(const Arguments& args) {
  const auto take_text = args.value("--take");
  if (!take_text) return fail("suggest-basis: --take TAKE is required (the range-of-motion take to search)");
  std::optional<double> min_score;
  std::string error;
  if (!args.number("--min-score", min_score, error)) return fail("suggest-basis: " + error);
  engine::BasisSuggestionOptions options;
  if (min_score) {
    if (*min_score < 0.0 || *min_score > 1.0) return fail("suggest-basis: --min-score must be in [0, 1]");
    options.min_score = *min_score;
  }

  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  engine::Rig rig;
  if (auto s = engine::loadRig(project.rig, rig); !s) return fail(s);
  std::vector<fs::path> takes;
  if (auto s = resolveTakes(*take_text, project, takes); !s) return fail(s);
  if (takes.empty()) return fail(project.file.string() + ": takes: the project lists no take to search (--take all)");
  engine::TakeCache cache;
  engine::TakeBasisSuggestion suggestion;
  const auto shapes = args.value("--shapes") ? splitList(*args.value("--shapes")) : std::vector<std::string>{};
  if (auto s = engine::suggestBasisFromTakes(project, rig, takes, shapes, cache, suggestion, options); !s)
    return fail(s);

  for (const auto& take : suggestion.takes) {
    std::printf("suggest-basis: %s, %d frames at %g fps (frames are 0-based)\n", take.path.filename().c_str(),
                take.frames, take.rate);
    if (take.unstabilized_frames > 0)
      std::printf("  %d frames could not be stabilized and were skipped\n", take.unstabilized_frames);
  }
  std::printf("rig to take: scale %.4g, neutral fit RMS %.2f mm (max %.2f mm)\n", suggestion.rig_poses.transform.scale,
              suggestion.rig_poses.fit_rms, suggestion.rig_poses.fit_max);
  printTable(suggestion);
  for (const auto& w : suggestionWarnings(suggestion))
    warn(w);

  if (args.flag("--rest-from-rig") && !args.flag("--write"))
    return fail("suggest-basis: --rest-from-rig needs --write");
  if (args.flag("--write")) {
    const std::vector<std::string> written = engine::applyBasisSuggestion(suggestion, project);
    int from_rig = 0;
    if (args.flag("--rest-from-rig"))
      for (const auto& name : project.shapesWithoutPose()) {
        project.basis_shapes[name] = engine::BasisFrames::rig();
        ++from_rig;
      }
    if (written.empty() && from_rig == 0)
      return fail(project.file.string() + ": no confident match to write; the project is unchanged");
    if (auto s = engine::writeProject(project.file, project); !s) return fail(s);
    std::printf("wrote %zu of %zu poses into %s basis.shapes", written.size(), suggestion.shapes.size(),
                project.file.filename().c_str());
    if (from_rig > 0) std::printf(", and %d more as \"rig\"", from_rig);
    std::printf("\n");
    const auto missing = project.shapesWithoutPose();
    if (!missing.empty()) {
      std::string names;
      for (const auto& m : missing)
        names += (names.empty() ? "" : ", ") + m;
      warn(project.file.string() + ": still without a pose: " + names);
    }
  }
  return 0;
}

} // namespace

const CommandSpec kSuggestBasis{
    .name = "suggest-basis",
    .synopsis = "suggest-basis PROJECT --take TAKE",
    .summary = "find each rig shape's pose in a range-of-motion take",
    .usage = R"(usage: mocapblend suggest-basis PROJECT --take TAKE[,TAKE...]|all [--shapes a,b,...] [--min-score X]
                                [--write [--rest-from-rig]])",
    .help = R"(Finds where the actor holds each rig shape in a range-of-motion take. Each shape's marker displacement is
predicted from the rig (its delta at each face marker's surface point, mapped by the similarity that
aligns the rig's neutral to the basis neutral frame) and matched against every stabilized frame's
displacement from the neutral, whatever the actor's amplitude; held frames win over ramps.
Prints per shape the frames (a hold), a score in [0, 1] (the mean cosine between the frames' motion
and the shape's), the actor's amplitude relative to the rig, and the runner-up frames; warns when a
shape has no confident match or two shapes land on overlapping frames. Frames are 0-based.
  --take TAKES     the takes to search, comma-separated: paths, or file names or stems of the project's
                   takes (or of its basis takes);
                   "all" searches every take of the project. Each shape takes its best hold.
  --shapes LIST    only these rig shapes (comma-separated); default every shape
  --min-score X    a match scoring below X is not confident (default 0.7)
  --write          store the confident matches in basis.shapes (a "frames" range for a hold),
                   atomically, keeping every other key of the project
  --rest-from-rig  with --write: shapes still without a pose get "rig" (their pose from the rig)
Needs basis.neutral and every face marker's UV (place-markers); basis.shapes may be missing.
)",
    .positionals = {.label = "one PROJECT"},
    .with_value = {"--take", "--shapes", "--min-score"},
    .flags = {"--write", "--rest-from-rig"},
    .run = runSuggestBasis,
};

} // namespace cli
