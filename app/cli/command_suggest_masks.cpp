// mocapblend suggest-masks PROJECT --regions K [--sides auto|split|none] [--feather X] [--size N|WxH]
//                          [--out DIR] [--preview FILE.png] [--write]
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "command_spec.h"
#include "engine/core/printable.h"
#include "engine/io/mask_png_reader.h"
#include "engine/mask/mask_set_export.h"
#include "engine/mask/mask_set_import.h"
#include "engine/project/project.h"
#include "engine/suggest/mask_suggestion.h"
#include "engine/suggest/region_preview.h"
#include "engine/suggest/region_report.h"

namespace cli {
namespace {

namespace fs = std::filesystem;

bool parseSize(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X')) {
  } else if (std::sscanf(text.c_str(), "%d%c", &w, &rest) == 1) {
    h = w;
  } else {
    return false;
  }
  if (w < 1 || h < 1 || w > 16384 || h > 16384) return false;
  width = w;
  height = h;
  return true;
}

// The first of base, base-2, base-3, ... that does not exist yet.
fs::path freshFolder(const fs::path& base) {
  fs::path candidate = base;
  std::error_code ec;
  for (int n = 2; fs::exists(candidate, ec); ++n)
    candidate = base.string() + "-" + std::to_string(n);
  return candidate;
}

void printSuggestion(const engine::MaskSuggestion& suggestion, const engine::MaskSuggestionOptions& options) {
  const engine::MirrorPlane& m = suggestion.mirror;
  std::printf("mirror plane: normal (%.4f, %.4f, %.4f), offset %.4f (mesh units); reflected vertices land %.4f from\n"
              "  the mesh (RMS), %.0f%% within 1%% of its size\n",
              m.normal.x(), m.normal.y(), m.normal.z(), m.offset, m.rms_error, 100.0 * m.matched);
  std::printf("left side: %s\n", suggestion.left_evidence.c_str());
  std::printf("%zu regions (%s), feather %g, %dx%d:\n", suggestion.regions.size(),
              suggestion.split ? "left/right pairs" : "not split", options.feather, options.width, options.height);
  for (size_t k = 0; k < suggestion.regions.size(); ++k) {
    const engine::SuggestedRegion& r = suggestion.regions[k];
    std::printf("  %2zu %-16s %6d vertices, moves most: %s\n", k + 1, engine::printable(r.name).c_str(), r.vertices,
                engine::printable(r.top_shape).c_str());
  }
  for (const auto& note : suggestion.notes)
    std::printf("note: %s\n", note.c_str());
}

int runSuggestMasks(const Arguments& args) {
  engine::MaskSuggestionOptions options;
  std::optional<double> regions, feather;
  std::string error;
  if (!args.number("--regions", regions, error) || !args.number("--feather", feather, error))
    return fail("suggest-masks: " + error);
  if (!regions) return fail("suggest-masks: --regions K is required (how many regions to suggest, 1 to 32)");
  if (*regions != static_cast<int>(*regions) || *regions < 1 || *regions > engine::kMaxSuggestedRegions)
    return fail("suggest-masks: --regions must be a whole number from 1 to 32");
  options.regions = static_cast<int>(*regions);
  if (feather) {
    if (*feather < 0.0 || *feather > 1.0) return fail("suggest-masks: --feather must be in [0, 1]");
    options.feather = *feather;
  }
  if (auto sides = args.value("--sides"); sides && !engine::parseSideSplit(*sides, options.sides))
    return fail("suggest-masks: --sides must be auto, split or none, not \"" + engine::printable(*sides) + "\"");

  const std::string project_path = args.positionals()[0];
  engine::Project project;
  if (auto s = engine::readProject(project_path, project); !s) return fail(s);
  if (auto size = args.value("--size")) {
    if (!parseSize(*size, options.width, options.height))
      return fail("suggest-masks: --size must be N or WxH with sides from 1 to 16384, not \"" +
                  engine::printable(*size) + "\"");
  } else if (!project.masks.empty()) {
    int width = 0, height = 0;
    if (engine::readMaskPngSize(project.masks[0].path, width, height).ok()) {
      options.width = width;
      options.height = height;
    }
  }
  engine::Rig rig;
  if (auto s = engine::loadRig(project.rig, rig); !s) return fail(s);
  const engine::VertexMaskSampling sampling = engine::vertexMaskSampling(rig.neutral, rig.paintable_faces);
  engine::MaskSuggestion suggestion;
  if (auto s = engine::suggestMasks(rig, sampling, options, suggestion); !s) {
    s.file = project.file.string();
    return fail(s);
  }
  printSuggestion(suggestion, options);

  std::vector<engine::MaskSource> sources;
  std::vector<std::string> names;
  for (const auto& r : suggestion.regions) {
    sources.emplace_back(r.name, fs::path());
    names.push_back(r.name);
  }
  std::vector<std::string> marker_names;
  engine::Mesh::RowsX2f marker_uv;
  std::vector<Eigen::Vector2d> uvs;
  if (project.faceMarkerUvs(uvs)) {
    marker_names = project.face_markers;
    marker_uv.resize(static_cast<Eigen::Index>(uvs.size()), 2);
    for (size_t q = 0; q < uvs.size(); ++q)
      marker_uv.row(static_cast<Eigen::Index>(q)) = uvs[q].cast<float>().transpose();
  }
  const auto reports =
      engine::regionReports(rig, sampling, suggestion.masks, sources, project.min_influence, marker_names, marker_uv);
  std::printf("per region (shapes solved: influence >= %g; markers weighted: >= %.0f%% of the marker's cell):\n",
              project.min_influence, 100.0 * engine::kWeightedMarkerShare);
  for (const auto& line : engine::regionReportLines(reports))
    std::printf("  %s\n", engine::printable(line).c_str());
  for (const auto& r : reports)
    if (!r.warning.empty()) warn(r.warning);

  if (auto preview = args.value("--preview")) {
    const engine::UvCoverage coverage =
        engine::uvCoverage(rig.neutral, rig.paintable_faces, options.width, options.height);
    if (auto s = engine::writeRegionPreview(*preview, suggestion.masks, &coverage); !s) return fail(s);
    std::printf("wrote %s\n", engine::printable(*preview).c_str());
  }
  const fs::path project_dir = project.file.parent_path();
  std::optional<fs::path> out;
  if (auto o = args.value("--out")) out = fs::absolute(*o);
  if (args.flag("--write") && !out)
    out = freshFolder(project_dir / "masks" / ("suggested-" + std::to_string(options.regions)));
  if (out) {
    if (auto s = engine::exportMaskImage(suggestion.masks, names, *out); !s) return fail(s);
    std::printf("wrote the mask set %s (%zu PNGs + masks.json)\n", engine::printable(out->string()).c_str(),
                names.size());
  }
  if (args.flag("--write")) {
    if (!project.masks.empty()) {
      const fs::path backup = freshFolder(project_dir / "masks" / "before-suggest");
      if (auto s = engine::exportMaskSet(project.masks, backup); s)
        std::printf("kept the previous masks as the mask set %s\n", engine::printable(backup.string()).c_str());
      else
        warn("the previous masks could not be kept as a set (" + s.text() + "); their files stay in place, untouched");
    }
    engine::MaskSetImport info;
    if (auto s = engine::importMaskSet(project.file, *out, &info); !s) return fail(s);
    std::printf("the project now has these %zu masks (%dx%d): %s\n", names.size(), info.width, info.height,
                engine::printable(project.file.string()).c_str());
  }
  return 0;
}

} // namespace

const CommandSpec kSuggestMasks{
    .name = "suggest-masks",
    .synopsis = "suggest-masks PROJECT --regions K",
    .summary = "suggest region masks from the rig's deformation",
    .usage =
        R"(usage: mocapblend suggest-masks PROJECT --regions K [--sides auto|split|none] [--feather X] [--size N|WxH]
                                [--out DIR] [--preview FILE.png] [--write])",
    .help =
        R"(Suggests a first set of K region masks from the rig's own deformation, to paint over: the paintable surface
is segmented by how the shapes move it (each vertex's motion under every shape), into regions connected on
the surface, split into left/right pairs along the face's mirror plane (found from the neutral mesh), and
rasterized into UV as soft 16-bit masks that sum to 1 per texel. Regions are named after what moves most in
them and their side (brow_left, mouth_right, ...). Prints the mirror plane, the regions, and per region the
shapes it solves (region influence >= the project's min influence), the markers it weights and a warning
where it weights fewer markers than it solves shapes. See docs/SUGGESTED_MASKS.md.
  --regions K      how many regions, 1 to 32
  --sides S        auto (default): left/right pairs when K is even; split: always (an odd K keeps one
                   region across the middle); none: cluster the whole face
  --feather X      blend width across region boundaries, a share of the UV layout's size (default 0.08)
  --size N|WxH     mask resolution (default: the project's masks', else 1024)
  --out DIR        write the masks as a mask set (16-bit PNGs + masks.json, as export-masks writes)
  --preview FILE   write a colour picture of the regions in UV (8-bit PNG)
  --write          make them the project's masks: the set is written to masks/suggested-K beside the
                   project (or to --out), the previous masks are kept as a mask set in
                   masks/before-suggest-N (restore with `mocapblend import-masks PROJECT DIR`), and the
                   project's "masks" list is replaced atomically
Without --out, --preview or --write nothing is written.
)",
    .positionals = {.label = "one PROJECT"},
    .with_value = {"--regions", "--sides", "--feather", "--size", "--out", "--preview"},
    .flags = {"--write"},
    .run = runSuggestMasks,
};

} // namespace cli
