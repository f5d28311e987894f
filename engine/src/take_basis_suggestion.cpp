#include "engine/suggest/take_basis_suggestion.h"

#include <algorithm>
#include <limits>

namespace engine {
namespace {

// Every frame's stabilized displacement from the neutral; unstabilized frames are NaN and never chosen.
Status takeDisplacement(const Project& project, const HeadStabilizer& stabilizer, const Eigen::VectorXd& neutral,
                        const Take& take, const std::filesystem::path& path, Eigen::MatrixXd& displacement,
                        SearchedTake& searched) {
  TakeBinding binding;
  if (Status s = bindTake(take, path.string(), project.face_markers, project.head_markers, binding); !s) return s;
  if (!(take.rate > 0.0)) return Status::failure(path.string(), "the take has no frame rate");
  searched = {path, take.frameCount(), take.rate, 0};
  displacement.resize(neutral.size(), take.frameCount());
  std::vector<std::uint8_t> present(project.face_markers.size());
  for (int f = 0; f < take.frameCount(); ++f) {
    auto column = displacement.col(f);
    if (stabilizer.stabilize(take, binding, f, column, present.data()) != StabilizeResult::ok) {
      column.setConstant(std::numeric_limits<double>::quiet_NaN());
      ++searched.unstabilized_frames;
      continue;
    }
    column -= neutral;
  }
  return Status::success();
}

} // namespace

Status suggestBasisFromTakes(const Project& project, const Rig& rig, const std::vector<std::filesystem::path>& takes,
                             const std::vector<std::string>& shapes, TakeCache& cache, TakeBasisSuggestion& out,
                             BasisSuggestionOptions options) {
  const std::string file = project.file.string();
  if (takes.empty()) return Status::failure(file, "no take to search");
  TakeBasisSuggestion result;
  std::vector<int> indices;
  for (const auto& name : shapes) {
    const int index = rig.shapeIndex(name);
    if (index < 0) return Status::failure(file, "\"" + name + "\" is not a rig shape");
    indices.push_back(index);
  }
  if (shapes.empty())
    for (int i = 0; i < rig.shapeCount(); ++i)
      indices.push_back(i);
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  for (int i : indices)
    result.shape_names.push_back(rig.shapes[i].name);

  std::vector<Eigen::Vector2d> uvs;
  std::string missing;
  if (!project.faceMarkerUvs(uvs, &missing))
    return Status::failure(file, "face marker \"" + missing + "\" has no UV (run `mocapblend place-markers` first)");
  Eigen::MatrixXd S0;
  HeadStabilizer stabilizer;
  if (Status s = buildBasis(project, cache, true, S0, stabilizer); !s) return s;
  if (Status s = rigMarkerPoses(rig, uvs, S0.col(0), result.rig_poses); !s) return Status::failure(file, s.message);

  for (size_t t = 0; t < takes.size(); ++t) {
    Status status;
    const Take* take = cache.get(takes[t], status);
    if (!take) return status;
    Eigen::MatrixXd displacement;
    SearchedTake searched;
    if (Status s = takeDisplacement(project, stabilizer, S0.col(0), *take, takes[t], displacement, searched); !s)
      return s;
    result.takes.push_back(searched);
    BasisSuggestionOptions take_options = options;
    take_options.rate = take->rate;
    if (t == 0) result.options = take_options;
    std::vector<ShapeSuggestion> found =
        suggestBasis(displacement, result.rig_poses.D, indices, take_options, static_cast<int>(t));
    if (t == 0) {
      result.shapes = std::move(found);
      continue;
    }
    // keep, per shape, the best hold of any take; the others become runner-ups
    for (size_t s = 0; s < found.size(); ++s) {
      ShapeSuggestion& kept = result.shapes[s];
      std::vector<BasisHold> holds = kept.runner_ups;
      holds.push_back(kept.best);
      holds.push_back(found[s].best);
      for (const auto& r : found[s].runner_ups)
        holds.push_back(r);
      holds.erase(std::remove_if(holds.begin(), holds.end(), [](const BasisHold& h) { return !h.valid(); }),
                  holds.end());
      std::stable_sort(holds.begin(), holds.end(),
                       [](const BasisHold& a, const BasisHold& b) { return a.score > b.score; });
      // the better take's own choice wins (it weighed hold length too); ties keep the earlier take
      kept.best = found[s].best.score > kept.best.score ? found[s].best : kept.best;
      kept.runner_ups.clear();
      for (const auto& h : holds)
        if (kept.runner_ups.size() < 2 && !(h.take == kept.best.take && h.first == kept.best.first))
          kept.runner_ups.push_back(h);
    }
  }
  for (auto& s : result.shapes)
    s.confident = s.best.valid() && s.best.score >= options.min_score;
  markOverlaps(result.shapes);
  out = std::move(result);
  return Status::success();
}

BasisFrames suggestedPose(const TakeBasisSuggestion& suggestion, const BasisHold& hold) {
  return {suggestion.takes[hold.take].path, hold.first, hold.last, false};
}

std::vector<std::string> applyBasisSuggestion(const TakeBasisSuggestion& suggestion, Project& project) {
  std::vector<std::string> written;
  for (size_t s = 0; s < suggestion.shapes.size(); ++s) {
    const ShapeSuggestion& shape = suggestion.shapes[s];
    if (!shape.confident) continue;
    project.basis_shapes[suggestion.shape_names[s]] = suggestedPose(suggestion, shape.best);
    written.push_back(suggestion.shape_names[s]);
  }
  return written;
}

} // namespace engine
