#include "engine/solve/retarget.h"

#include <cmath>
#include <limits>

#include "engine/export/weights_csv_writer.h"
#include "engine/io/atomic_file.h"
#include "engine/io/obj_mesh_reader.h"
#include "engine/io/take_io.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/region_influence.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/paintable_faces.h"
#include "engine/suggest/rig_marker_poses.h"

namespace engine {
namespace {

constexpr int kChunkFrames = 512; // frames stabilized and solved together; bounds memory for hour-long takes

std::string poseName(int pose, const std::vector<std::string>& shapes) {
  return pose == 0 ? std::string("neutral") : "\"" + shapes[pose - 1] + "\"";
}

std::string framesText(const BasisFrames& frames) {
  return frames.first == frames.last ? "frame " + std::to_string(frames.first)
                                     : "frames " + std::to_string(frames.first) + "-" + std::to_string(frames.last);
}

} // namespace

const Take* TakeCache::get(const std::filesystem::path& path, Status& status) {
  auto it = takes_.find(path);
  if (it != takes_.end()) return it->second.get();
  auto take = std::make_unique<Take>();
  status = readTake(path, *take);
  if (!status) return nullptr;
  return takes_.emplace(path, std::move(take)).first->second.get();
}

namespace {

// The masks and the per-marker region weights m_k(q); `rig` is the whole rig, or just the neutral (with its
// paintable faces) when only the marker weights are needed.
Status markerWeightsOf(const Project& project, const Rig& rig, MaskSet& masks, Eigen::MatrixXd& weights) {
  const std::string file = project.file.string();
  std::vector<Eigen::Vector2d> uvs;
  std::string missing;
  if (!project.faceMarkerUvs(uvs, &missing))
    return Status::failure(file, "face marker \"" + missing + "\" has no UV (run `mocapblend place-markers` first)");
  if (project.masks.empty()) return Status::failure(file, "masks: the project has no masks");
  if (Status s = loadMaskSet(project.masks, masks); !s) return s;
  Mesh::RowsX2f marker_uv(static_cast<Eigen::Index>(uvs.size()), 2);
  for (size_t q = 0; q < uvs.size(); ++q)
    marker_uv.row(static_cast<Eigen::Index>(q)) = uvs[q].cast<float>().transpose();
  weights = markerRegionWeights(rig, masks.image, marker_uv).cast<double>();
  return Status::success();
}

// Only the neutral's UV layout matters for the cells; the shape meshes are not needed for the marker weights.
Status loadNeutralOnly(const Project& project, Rig& rig) {
  if (Status s = readObjMesh(project.rig.neutral, rig.neutral); !s) return s;
  return paintableFaces(rig.neutral, project.rig.mask_materials, project.rig.neutral.string(), rig.paintable_faces);
}

bool anyRegionShapeList(const Project& project) {
  for (const auto& m : project.masks)
    if (!m.include_shapes.empty() || !m.exclude_shapes.empty()) return true;
  return false;
}

} // namespace

Status projectMarkerWeights(const Project& project, Eigen::MatrixXd& weights) {
  Rig rig;
  if (Status s = loadNeutralOnly(project, rig); !s) return s;
  MaskSet masks;
  return markerWeightsOf(project, rig, masks, weights);
}

Status buildBasis(const Project& project, TakeCache& cache, bool neutral_only, Eigen::MatrixXd& S,
                  HeadStabilizer& stabilizer, const Rig* rig) {
  const std::string file = project.file.string();
  std::vector<std::string> shape_names;
  for (const auto& s : project.rig.shapes)
    shape_names.push_back(s.name);
  stabilizer = HeadStabilizer();
  // the poses in basis order: neutral first, then the rig's shapes
  std::vector<const BasisFrames*> poses{&project.basis_neutral};
  for (const auto& name : shape_names) {
    if (neutral_only) break;
    auto it = project.basis_shapes.find(name);
    if (it == project.basis_shapes.end())
      return Status::failure(file, "basis.shapes: rig shape \"" + name +
                                       "\" has no pose (find one with `mocapblend suggest-basis`, or give it \"rig\")");
    poses.push_back(&it->second);
  }

  const int markers = static_cast<int>(project.face_markers.size());
  S.resize(3 * markers, static_cast<Eigen::Index>(poses.size()));
  Eigen::VectorXd t(3 * markers);
  std::vector<std::uint8_t> present(markers);
  std::vector<int> rig_poses;
  for (size_t pose = 0; pose < poses.size(); ++pose) {
    const BasisFrames& frames = *poses[pose];
    if (frames.from_rig) {
      rig_poses.push_back(static_cast<int>(pose)); // filled in below, once the neutral column is known
      continue;
    }
    Status status;
    const Take* take = cache.get(frames.take, status);
    if (!take) return status;
    TakeBinding binding;
    if (Status s = bindTake(*take, frames.take.string(), project.face_markers, project.head_markers, binding); !s)
      return s;
    const std::string where = "basis pose " + poseName(static_cast<int>(pose), shape_names) + " (" +
                              frames.take.filename().string() + " " + framesText(frames) + ")";
    if (frames.last >= take->frameCount())
      return Status::failure(file, where + ": " + framesText(frames) + (frames.first == frames.last ? " is" : " are") +
                                       " out of range, the take has " + std::to_string(take->frameCount()) + " frames");
    if (pose == 0 && !project.head_markers.empty()) {
      // the stabilization reference: the head markers of the neutral's (first) frame
      Eigen::Matrix3Xd reference(3, static_cast<Eigen::Index>(binding.head.size()));
      for (size_t h = 0; h < binding.head.size(); ++h) {
        if (!take->present(frames.first, binding.head[h]))
          return Status::failure(file, where + ": head marker \"" + project.head_markers[h] + "\" is missing");
        reference.col(static_cast<Eigen::Index>(h)) = take->position(frames.first, binding.head[h]).cast<double>();
      }
      const auto check = solver::rigidAlign(reference, reference);
      if (!check.ok()) return Status::failure(file, where + ": head markers: " + check.error);
      stabilizer = HeadStabilizer(reference);
    }
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(3 * markers);
    for (int f = frames.first; f <= frames.last; ++f) {
      int visible = 0;
      const StabilizeResult result = stabilizer.stabilize(*take, binding, f, t, present.data(), &visible);
      if (result == StabilizeResult::too_few_head)
        return Status::failure(file, where + ": frame " + std::to_string(f) + " has only " + std::to_string(visible) +
                                         " visible head markers, stabilization needs 3");
      if (result == StabilizeResult::degenerate_head)
        return Status::failure(file,
                               where + ": frame " + std::to_string(f) + ": the visible head markers are collinear");
      for (int q = 0; q < markers; ++q)
        if (!present[q])
          return Status::failure(file, where + ": face marker \"" + project.face_markers[q] +
                                           "\" is missing in frame " + std::to_string(f));
      sum += t;
    }
    S.col(static_cast<Eigen::Index>(pose)) = sum / (frames.last - frames.first + 1);
  }
  if (rig_poses.empty()) return Status::success();

  // "rig" poses: the neutral's markers plus each shape's delta at the markers' surface points, mapped by the
  // similarity that aligns the rig's neutral surface to the neutral markers
  std::vector<Eigen::Vector2d> uvs;
  std::string missing;
  if (!project.faceMarkerUvs(uvs, &missing))
    return Status::failure(file, "basis.shapes: a \"rig\" pose needs every face marker's UV, and \"" + missing +
                                     "\" has none (run `mocapblend place-markers` first)");
  Rig loaded;
  if (!rig) {
    if (Status s = loadRig(project.rig, loaded); !s) return s;
    rig = &loaded;
  }
  RigMarkerPoses predicted;
  if (Status s = rigMarkerPoses(*rig, uvs, S.col(0), predicted); !s)
    return Status::failure(file, "basis.shapes: \"rig\" poses: " + s.message);
  for (int pose : rig_poses)
    S.col(pose) = S.col(0) + predicted.D.col(pose - 1);
  return Status::success();
}

Status prepareBasisSetup(const Project& project, const RetargetOverrides& overrides, TakeCache& cache,
                         RetargetSetup& out, const Rig* rig) {
  const std::string file = project.file.string();
  RetargetSetup setup;
  setup.mode = overrides.mode.value_or(project.mode);
  setup.settings = project.solver;
  if (overrides.constraint) setup.settings.constraint = *overrides.constraint;
  if (overrides.damping) setup.settings.damping = *overrides.damping;
  if (overrides.smoothing) setup.settings.smoothing = *overrides.smoothing;
  if (overrides.regularization) setup.settings.regularization = *overrides.regularization;
  if (const auto problems = solver::validateSettings(setup.settings); !problems.empty())
    return Status::failure(file, "solver: " + problems.front());
  setup.min_influence = overrides.min_influence.value_or(project.min_influence);
  if (!(setup.min_influence >= 0.0 && setup.min_influence <= 1.0))
    return Status::failure(file, "min_influence must be in [0, 1], got " + std::to_string(setup.min_influence));
  for (const auto& s : project.rig.shapes)
    setup.shape_names.push_back(s.name);
  setup.face_markers = project.face_markers;
  setup.head_markers = project.head_markers;
  if (Status s = buildBasis(project, cache, false, setup.S, setup.stabilizer, rig); !s) return s;
  out = std::move(setup);
  return Status::success();
}

Status setRegions(RetargetSetup& setup, Eigen::MatrixXd A, std::vector<std::string> region_names,
                  solver::ShapeMask solved, Eigen::MatrixXd influence, const std::string& file) {
  const bool fits = solved.size() == 0 || (solved.rows() == setup.shapeCount() &&
                                           solved.cols() == static_cast<Eigen::Index>(region_names.size()));
  if (A.rows() != setup.markerCount() || A.cols() != static_cast<Eigen::Index>(region_names.size()) || !fits)
    return Status::failure(file, "solver set-up: the region layout does not fit the markers, regions or shapes");
  // fail here, with the project named, rather than per take
  solver::BlendSolver check;
  if (const std::string problem = check.setup(setup.S, A, setup.settings, solved); !problem.empty())
    return Status::failure(file, "solver set-up: " + problem);
  setup.A = std::move(A);
  setup.region_names = std::move(region_names);
  setup.solved = std::move(solved);
  setup.influence = std::move(influence);
  return Status::success();
}

Status setGlobalRegion(RetargetSetup& setup, const std::string& file) {
  return setRegions(setup, Eigen::MatrixXd::Ones(setup.markerCount(), 1), {"global"}, {}, {}, file);
}

Status prepareRetarget(const Project& project, const RetargetOverrides& overrides, TakeCache& cache,
                       RetargetSetup& out) {
  const std::string file = project.file.string();
  // the whole rig when the regions' shapes are chosen by influence (and then for "rig" poses too)
  const bool localized = overrides.mode.value_or(project.mode) == SolveMode::localized;
  const double min_influence = overrides.min_influence.value_or(project.min_influence);
  const bool by_influence = localized && (min_influence > 0.0 || anyRegionShapeList(project));
  Rig rig;
  if (by_influence) {
    if (Status s = loadRig(project.rig, rig); !s) return s;
    std::vector<std::string> shape_names;
    for (const auto& s : rig.shapes)
      shape_names.push_back(s.name);
    if (Status s = checkRegionShapeLists(project.masks, shape_names, file); !s) return s;
  }
  RetargetSetup setup;
  if (Status s = prepareBasisSetup(project, overrides, cache, setup, by_influence ? &rig : nullptr); !s) return s;
  if (!localized) {
    if (Status s = setGlobalRegion(setup, file); !s) return s;
    out = std::move(setup);
    return Status::success();
  }
  if (!by_influence)
    if (Status s = loadNeutralOnly(project, rig); !s) return s;
  MaskSet masks;
  Eigen::MatrixXd A;
  if (Status s = markerWeightsOf(project, rig, masks, A); !s) return s;
  std::vector<std::string> region_names;
  for (const auto& m : project.masks)
    region_names.push_back(m.region);
  RegionInfluence influence;
  if (by_influence) {
    const VertexMaskSampling sampling = vertexMaskSampling(rig.neutral, rig.paintable_faces);
    influence =
        regionInfluence(rig, sampling, vertexRegionWeights(sampling, masks.image), setup.min_influence, project.masks);
  }
  if (Status s = setRegions(setup, std::move(A), std::move(region_names), std::move(influence.solved),
                            std::move(influence.influence), file);
      !s)
    return s;
  out = std::move(setup);
  return Status::success();
}

Status retargetTake(const RetargetSetup& setup, const Take& take, const std::string& file, const WeightSink& sink,
                    RetargetSummary* summary, const Progress& progress, int threads) {
  TakeBinding binding;
  if (Status s = bindTake(take, file, setup.face_markers, setup.head_markers, binding); !s) return s;
  if (!(take.rate > 0.0)) return Status::failure(file, "the take has no frame rate");
  solver::BlendSolver solver;
  if (const std::string problem = solver.setup(setup.S, setup.A, setup.settings, setup.solved); !problem.empty())
    return Status::failure(file, "solver set-up: " + problem);

  const int markers = setup.markerCount(), regions = setup.regionCount(), shapes = setup.shapeCount();
  const int frames = take.frameCount();
  const int chunk = std::min(kChunkFrames, std::max(frames, 1));
  Eigen::MatrixXd T(3 * markers, chunk), solved(shapes * regions, chunk), W(shapes * regions, chunk);
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> present(markers, chunk);
  std::vector<int> solvable;
  std::vector<solver::SolveInfo> info(static_cast<size_t>(chunk) * regions);
  Eigen::VectorXd last = Eigen::VectorXd::Zero(shapes * regions); // the neutral, for leading unsolved frames
  RetargetSummary totals;
  totals.frames = frames;
  if (setup.stabilizer.enabled()) totals.head_rms.reserve(static_cast<size_t>(frames));
  // the fit counts only the region-frames whose region weights a present marker (an empty region fits nothing)
  double fit_sum = 0.0;
  long fit_count = 0;
  std::vector<double> region_fit_sum(static_cast<size_t>(regions), 0.0);
  totals.region_fit_frames.assign(static_cast<size_t>(regions), 0);

  for (int begin = 0; begin < frames; begin += chunk) {
    const int count = std::min(chunk, frames - begin);
    // stabilize; frames that cannot be stabilized are left out of the solve
    solvable.clear();
    for (int j = 0; j < count; ++j) {
      const int n = static_cast<int>(solvable.size());
      double head_rms = 0.0;
      const StabilizeResult result =
          setup.stabilizer.stabilize(take, binding, begin + j, T.col(n), present.col(n).data(), nullptr, &head_rms);
      if (setup.stabilizer.enabled()) totals.head_rms.push_back(static_cast<float>(head_rms));
      if (result == StabilizeResult::ok) solvable.push_back(j);
      if (result == StabilizeResult::too_few_head) ++totals.too_few_head_frames;
      if (result == StabilizeResult::degenerate_head) ++totals.collinear_head_frames;
    }
    const int n = static_cast<int>(solvable.size());
    solver.solveFrames(T.leftCols(n), present.leftCols(n), solved.leftCols(n), info.data(), threads);
    // unsolved frames (unstabilizable, or a non-finite target) repeat the previous frame's weights
    int next = 0;
    for (int j = 0; j < count; ++j) {
      if (next < n && solvable[next] == j) {
        const solver::SolveInfo& first_info = info[static_cast<size_t>(next) * regions];
        if (first_info.error == solver::SolveError::none) {
          last = solved.col(next);
          for (int k = 0; k < regions; ++k) {
            const auto& i = info[static_cast<size_t>(next) * regions + k];
            if (i.status == solver::SolveStatus::iteration_limit) ++totals.iteration_limit_solves;
            if (i.marker_weight <= 0.0) continue;
            fit_sum += i.fit_rms;
            ++fit_count;
            region_fit_sum[static_cast<size_t>(k)] += i.fit_rms;
            ++totals.region_fit_frames[static_cast<size_t>(k)];
          }
        } else {
          ++totals.unsolved_frames;
          totals.unsolved_frame_indices.push_back(begin + j);
        }
        ++next;
      } else {
        ++totals.unsolved_frames;
        totals.unsolved_frame_indices.push_back(begin + j);
      }
      W.col(j) = last;
    }
    if (const std::string problem = sink(begin, W.leftCols(count)); !problem.empty())
      return Status::failure(file, problem);
    if (progress) progress(static_cast<double>(begin + count) / frames);
  }
  totals.mean_fit_rms = fit_count ? fit_sum / static_cast<double>(fit_count) : 0.0;
  totals.region_fit_rms.resize(static_cast<size_t>(regions));
  for (size_t k = 0; k < region_fit_sum.size(); ++k)
    totals.region_fit_rms[k] = totals.region_fit_frames[k] > 0 ? region_fit_sum[k] / totals.region_fit_frames[k]
                                                               : std::numeric_limits<double>::quiet_NaN();
  if (summary) *summary = totals;
  return Status::success();
}

Status retargetToCsv(const RetargetSetup& setup, const Take& take, const std::string& take_file,
                     const std::filesystem::path& out, RetargetSummary* summary, const Progress& progress) {
  Status solve_status;
  bool write_failed = false;
  Status write_status = writeFileAtomically(out, [&](std::ostream& stream) -> std::string {
    WeightsCsvStream csv(stream, setup.region_names, setup.shape_names, take.rate);
    solve_status = retargetTake(
        setup, take, take_file,
        [&](int first, const Eigen::MatrixXd& W) {
          if (csv.write(first, W)) return std::string();
          write_failed = true;
          return writeFailure();
        },
        summary, progress);
    return solve_status ? std::string() : solve_status.message;
  });
  // a failed write is the output's problem (full disk, file size limit), not the take's: name the output
  if (write_failed) return write_status;
  if (!solve_status) return solve_status;
  return write_status;
}

} // namespace engine
