#include "engine/export/maya_anim_writer.h"

#include <cassert>
#include <cctype>
#include <cmath>

#include "engine/export/maya_time_unit.h"
#include "engine/io/atomic_file.h"
#include "number_text.h"

namespace engine {
namespace {

bool isMayaName(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '|')) return false;
  return true;
}

} // namespace

Status writeMayaAnim(const std::filesystem::path& path, const TakeWeights& weights,
                     const std::vector<RegionShapeTarget>& targets, const MayaAnimOptions& options, KeyCount* keys) {
  assert(!(options.tolerance && *options.tolerance < 0.0) && "tolerance must be >= 0");
  const std::string file = path.string();
  const int frames = weights.frameCount();
  if (frames == 0) return Status::failure(file, "the take has no frames to key");
  if (targets.empty()) return Status::failure(file, "there are no curves to write (every region-split shape is zero)");
  if (!(weights.rate > 0.0)) return Status::failure(file, "the take has no frame rate");
  if (!isMayaName(options.node))
    return Status::failure(file, "\"" + options.node + "\" is not a Maya node name (letters, digits, '_', ':', '|')");
  for (const auto& t : targets) {
    assert(t.region >= 0 && t.region < weights.regionCount() && t.shape >= 0 && t.shape < weights.shapeCount() &&
           "target out of range");
    const Eigen::Index row = static_cast<Eigen::Index>(t.region) * weights.shapeCount() + t.shape;
    for (int j = 0; j < frames; ++j)
      if (!std::isfinite(weights.W(row, j)))
        return Status::failure(file, "curve \"" + t.name + "\" has a non-finite weight at frame " + std::to_string(j));
  }

  std::string unit;
  const bool frame_unit = mayaTimeUnit(weights.rate, unit);
  if (!frame_unit) unit = "sec";
  // key time of frame j: the take's frame number, or seconds when Maya has no unit for the rate
  const auto keyTime = [&](int j, std::string& out) {
    if (frame_unit)
      out += std::to_string(weights.first_frame + j);
    else
      appendNumber(out, (weights.first_frame + j) / weights.rate, true);
  };

  KeyCount count;
  const Status status = writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    std::string text =
        "animVersion 1.1;\nmayaVersion 2018;\ntimeUnit " + unit + ";\nlinearUnit cm;\nangularUnit deg;\nstartTime ";
    keyTime(0, text);
    text += ";\nendTime ";
    keyTime(frames - 1, text);
    text += ";\n";
    stream << text;
    std::vector<double> curve(static_cast<size_t>(frames));
    std::vector<int> all(static_cast<size_t>(frames));
    for (int j = 0; j < frames; ++j)
      all[static_cast<size_t>(j)] = j;
    for (size_t index = 0; index < targets.size(); ++index) {
      const RegionShapeTarget& t = targets[index];
      const Eigen::Index row = static_cast<Eigen::Index>(t.region) * weights.shapeCount() + t.shape;
      for (int j = 0; j < frames; ++j)
        curve[static_cast<size_t>(j)] = weights.W(row, j);
      const std::vector<int> kept = options.tolerance ? reduceKeys(curve, *options.tolerance) : all;
      count.kept += static_cast<long>(kept.size());
      count.total += frames;
      text = "anim weight." + t.name + " " + t.name + " " + options.node + " 0 0 " + std::to_string(index) +
             ";\nanimData {\n  input time;\n  output unitless;\n  weighted 0;\n  preInfinity constant;\n"
             "  postInfinity constant;\n  keys {\n";
      for (int j : kept) {
        text += "    ";
        keyTime(j, text);
        text += ' ';
        appendNumber(text, curve[static_cast<size_t>(j)], true);
        text += " linear linear 1 1 0;\n";
      }
      text += "  }\n}\n";
      stream << text;
      if (!stream) return writeFailure();
    }
    return "";
  });
  if (!status) return status;
  if (keys) *keys = count;
  return Status::success();
}

} // namespace engine
