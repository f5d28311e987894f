#include "engine/export/take_output.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <vector>

#include "engine/export/gltf_writer.h"
#include "engine/export/livelink_csv_writer.h"
#include "engine/export/livelink_mapping.h"
#include "engine/export/maya_anim_writer.h"
#include "engine/export/region_shape_targets.h"
#include "engine/export/weights_csv_writer.h"
#include "engine/export/weights_json_writer.h"
#include "engine/solve/region_rig_cache.h"

namespace engine {
namespace {

// Every format `--out` can name. Add a format here and in writeWeightsOutput().
const std::vector<std::string>& outputExtensions() {
  static const std::vector<std::string> kExtensions = {".csv", ".anim", ".json", ".glb", ".gltf"};
  return kExtensions;
}

std::string keyReductionReport(const KeyCount& keys, double tolerance) {
  char text[160];
  std::snprintf(text, sizeof(text), "key reduction: kept %ld of %ld keys (ratio %.4f) at tolerance %g", keys.kept,
                keys.total, keys.ratio(), tolerance);
  return text;
}

} // namespace

std::string supportedOutputExtensions() {
  std::string text;
  for (const auto& ext : outputExtensions())
    text += (text.empty() ? "" : ", ") + ext;
  return text;
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string checkOutput(const std::filesystem::path& out, const TakeOutputOptions& options) {
  const std::string ext = lowerExtension(out);
  const auto& known = outputExtensions();
  if (std::find(known.begin(), known.end(), ext) == known.end())
    return "unsupported output format \"" + ext + "\" (expected " + supportedOutputExtensions() + ")";
  if (options.livelink && ext != ".csv") return "--livelink needs a .csv output";
  if (options.tolerance && ext != ".anim" && ext != ".json") return "--tolerance needs a .anim or .json output";
  return "";
}

Status writeTakeOutput(const Project& project, const RetargetSetup& setup, const Take& take,
                       const std::string& take_file, const std::filesystem::path& out, const TakeOutputOptions& options,
                       RetargetSummary& summary, std::string& report, const Progress& progress,
                       std::vector<std::string>* warnings) {
  report.clear();
  if (const std::string problem = checkOutput(out, options); !problem.empty())
    return Status::failure(out.string(), problem);
  const std::string ext = lowerExtension(out);
  if (ext == ".csv" && !options.livelink) // streamed: an hour-long take never sits in memory
    return retargetToCsv(setup, take, take_file, out, &summary, progress);

  // Every other format starts from the whole take in memory.
  TakeWeights weights;
  if (Status s = solveTakeWeights(setup, project, take, take_file, weights, progress); !s) return s;
  summary = weights.summary;
  return writeWeightsOutput(project, weights, out, options, report, warnings);
}

Status writeWeightsOutput(const Project& project, const TakeWeights& weights, const std::filesystem::path& out,
                          const TakeOutputOptions& options, std::string& report, std::vector<std::string>* warnings) {
  report.clear();
  if (const std::string problem = checkOutput(out, options); !problem.empty())
    return Status::failure(out.string(), problem);
  const std::string ext = lowerExtension(out);
  const bool global = weights.mode == SolveMode::global;
  // the region rig, loaded only by the formats that need it (shared when the caller passes a cache)
  RegionRigCache local_rigs;
  RegionRigCache& rigs = options.rigs ? *options.rigs : local_rigs;
  Status rig_status;
  const auto addWarning = [&](const std::string& text) {
    if (warnings) warnings->push_back(out.string() + ": " + text);
  };

  if (ext == ".csv" && !options.livelink) return writeWeightsCsv(out, weights);
  if (ext == ".csv") {
    // a global solve has one region, nothing to share out, so it needs no rig
    const RegionRig* rig = global ? nullptr : rigs.get(project, weights.mode, rig_status);
    if (!global && !rig) return rig_status;
    const LiveLinkMapping mapping = liveLinkMapping(weights, rig);
    if (!mapping.unmatched_shapes.empty()) {
      std::string names;
      for (const auto& n : mapping.unmatched_shapes)
        names += (names.empty() ? "" : ", ") + n;
      addWarning(std::to_string(mapping.unmatched_shapes.size()) +
                 " rig shape(s) have no ARKit name and are not written: " + names);
    }
    for (const auto& note : mapping.notes)
      addWarning(note);
    return writeLiveLinkCsv(out, weights, mapping);
  }
  if (ext == ".anim") {
    // only the region-split shapes export-rig writes, in its order, so the curves line up with its OBJ targets
    const RegionRig* rig = rigs.get(project, weights.mode, rig_status);
    if (!rig) return rig_status;
    MayaAnimOptions anim;
    anim.tolerance = options.tolerance;
    KeyCount keys;
    std::vector<RegionShapeTarget> targets = nonZeroRegionShapeTargets(*rig, global);
    std::erase_if(targets, [&](const RegionShapeTarget& t) { return !weights.solves(t.region, t.shape); });
    if (Status s = writeMayaAnim(out, weights, targets, anim, &keys); !s) return s;
    if (options.tolerance) report = keyReductionReport(keys, *options.tolerance);
    return Status::success();
  }
  if (ext == ".json") {
    KeyCount keys;
    if (Status s = writeWeightsJson(out, weights, options.tolerance, &keys); !s) return s;
    if (options.tolerance) report = keyReductionReport(keys, *options.tolerance);
    return Status::success();
  }
  if (ext == ".glb" || ext == ".gltf") {
    // the mesh and its region-split morph targets, with the weights as one animation
    const RegionRig* rig = rigs.get(project, weights.mode, rig_status);
    if (!rig) return rig_status;
    GltfExportInfo info;
    if (Status s = writeGltf(out, *rig, weights, {}, &info); !s) return s;
    char text[200];
    std::snprintf(
        text, sizeof(text),
        "glTF: %d vertices, %d morph targets (%d sparse, %d dense; skipped: %d zero, %d not solved), %ju bytes",
        info.vertices, info.targets, info.sparse_targets, info.dense_targets, info.zero_targets, info.unsolved_targets,
        info.bytes);
    report = text;
    return Status::success();
  }
  return Status::failure(out.string(), "no writer for \"" + ext + "\"");
}

} // namespace engine
