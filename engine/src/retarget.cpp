#include "engine/retarget.h"

#include <charconv>
#include <cmath>

#include "engine/atomic_file.h"
#include "engine/marker_region_weights.h"
#include "engine/mask_set.h"
#include "engine/obj_mesh_reader.h"
#include "engine/paintable_faces.h"
#include "engine/rig_marker_poses.h"
#include "engine/take_io.h"

namespace engine {
namespace {

constexpr int kChunkFrames = 512;  // frames stabilized and solved together; bounds memory for hour-long takes

std::string poseName(int pose, const std::vector<std::string>& shapes) {
  return pose == 0 ? std::string("neutral") : "\"" + shapes[pose - 1] + "\"";
}

std::string framesText(const BasisFrames& frames) {
  return frames.first == frames.last ? "frame " + std::to_string(frames.first)
                                     : "frames " + std::to_string(frames.first) + "-" + std::to_string(frames.last);
}

}  // namespace

const Take* TakeCache::get(const std::filesystem::path& path, Status& status) {
  auto it = takes_.find(path);
  if (it != takes_.end()) return it->second.get();
  auto take = std::make_unique<Take>();
  status = readTake(path, *take);
  if (!status) return nullptr;
  return takes_.emplace(path, std::move(take)).first->second.get();
}

Status projectMarkerWeights(const Project& project, Eigen::MatrixXd& weights) {
  const std::string file = project.file.string();
  std::vector<Eigen::Vector2d> uvs;
  std::string missing;
  if (!project.faceMarkerUvs(uvs, &missing))
    return Status::failure(file, "face marker \"" + missing + "\" has no UV (run `mocapblend place-markers` first)");
  if (project.masks.empty()) return Status::failure(file, "masks: the project has no masks");
  // Only the neutral's UV layout matters for the cells; the shape meshes are not needed to solve.
  Rig rig;
  if (Status s = readObjMesh(project.rig.neutral, rig.neutral); !s) return s;
  if (Status s = paintableFaces(rig.neutral, project.rig.mask_materials, project.rig.neutral.string(),
                                rig.paintable_faces);
      !s)
    return s;
  MaskSet masks;
  if (Status s = loadMaskSet(project.masks, masks); !s) return s;
  Mesh::RowsX2f marker_uv(static_cast<Eigen::Index>(uvs.size()), 2);
  for (size_t q = 0; q < uvs.size(); ++q) marker_uv.row(static_cast<Eigen::Index>(q)) = uvs[q].cast<float>().transpose();
  weights = markerRegionWeights(rig, masks.image, marker_uv).cast<double>();
  return Status::success();
}

Status buildBasis(const Project& project, TakeCache& cache, bool neutral_only, Eigen::MatrixXd& S,
                  HeadStabilizer& stabilizer, const Rig* rig) {
  const std::string file = project.file.string();
  std::vector<std::string> shape_names;
  for (const auto& s : project.rig.shapes) shape_names.push_back(s.name);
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
        return Status::failure(file, where + ": frame " + std::to_string(f) + ": the visible head markers are collinear");
      for (int q = 0; q < markers; ++q)
        if (!present[q])
          return Status::failure(file, where + ": face marker \"" + project.face_markers[q] + "\" is missing in frame " +
                                           std::to_string(f));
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

Status prepareRetarget(const Project& project, const RetargetOverrides& overrides, TakeCache& cache,
                       RetargetSetup& out) {
  const std::string file = project.file.string();
  RetargetSetup setup;
  setup.mode = overrides.mode.value_or(project.mode);
  setup.settings = project.solver;
  if (overrides.constraint) setup.settings.constraint = *overrides.constraint;
  if (overrides.damping) setup.settings.damping = *overrides.damping;
  if (overrides.smoothing) setup.settings.smoothing = *overrides.smoothing;
  if (const auto problems = solver::validateSettings(setup.settings); !problems.empty())
    return Status::failure(file, "solver: " + problems.front());
  for (const auto& s : project.rig.shapes) setup.shape_names.push_back(s.name);
  setup.face_markers = project.face_markers;
  setup.head_markers = project.head_markers;

  if (Status s = buildBasis(project, cache, false, setup.S, setup.stabilizer); !s) return s;

  if (setup.mode == SolveMode::localized) {
    if (Status s = projectMarkerWeights(project, setup.A); !s) return s;
    for (const auto& m : project.masks) setup.region_names.push_back(m.region);
  } else {
    setup.A = Eigen::MatrixXd::Ones(setup.markerCount(), 1);
    setup.region_names = {"global"};
  }
  // fail here, with the project named, rather than per take
  solver::BlendSolver check;
  if (const std::string problem = check.setup(setup.S, setup.A, setup.settings); !problem.empty())
    return Status::failure(file, "solver set-up: " + problem);
  out = std::move(setup);
  return Status::success();
}

Status retargetTake(const RetargetSetup& setup, const Take& take, const std::string& file, const WeightSink& sink,
                    RetargetSummary* summary, const Progress& progress, int threads) {
  TakeBinding binding;
  if (Status s = bindTake(take, file, setup.face_markers, setup.head_markers, binding); !s) return s;
  if (!(take.rate > 0.0)) return Status::failure(file, "the take has no frame rate");
  solver::BlendSolver solver;
  if (const std::string problem = solver.setup(setup.S, setup.A, setup.settings); !problem.empty())
    return Status::failure(file, "solver set-up: " + problem);

  const int markers = setup.markerCount(), regions = setup.regionCount(), shapes = setup.shapeCount();
  const int frames = take.frameCount();
  const int chunk = std::min(kChunkFrames, std::max(frames, 1));
  Eigen::MatrixXd T(3 * markers, chunk), solved(shapes * regions, chunk), W(shapes * regions, chunk);
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> present(markers, chunk);
  std::vector<int> solvable;
  std::vector<solver::SolveInfo> info(static_cast<size_t>(chunk) * regions);
  Eigen::VectorXd last = Eigen::VectorXd::Zero(shapes * regions);  // the neutral, for leading unsolved frames
  RetargetSummary totals;
  totals.frames = frames;
  if (setup.stabilizer.enabled()) totals.head_rms.reserve(static_cast<size_t>(frames));
  double fit_sum = 0.0;
  long fit_count = 0;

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
            fit_sum += i.fit_rms;
            ++fit_count;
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
  if (summary) *summary = totals;
  return Status::success();
}

Status retargetToCsv(const RetargetSetup& setup, const Take& take, const std::string& take_file,
                     const std::filesystem::path& out, RetargetSummary* summary, const Progress& progress) {
  Status solve_status;
  bool write_failed = false;
  Status write_status = writeFileAtomically(out, [&](std::ostream& stream) -> std::string {
    std::string line = "frame,time";
    for (const auto& region : setup.region_names)
      for (const auto& shape : setup.shape_names) line += "," + region + "/" + shape;
    stream << line << '\n';
    char buffer[64];
    auto append = [&](double value) {
      const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
      line.push_back(',');
      line.append(buffer, result.ptr);
    };
    solve_status = retargetTake(
        setup, take, take_file,
        [&](int first, const Eigen::MatrixXd& W) {
          for (Eigen::Index j = 0; j < W.cols(); ++j) {
            const int frame = first + static_cast<int>(j);
            line = std::to_string(frame);
            append(frame / take.rate);
            for (Eigen::Index r = 0; r < W.rows(); ++r) append(W(r, j));
            line.push_back('\n');
            stream << line;
          }
          if (!stream) write_failed = true;
          return stream ? std::string() : writeFailure();
        },
        summary, progress);
    return solve_status ? std::string() : solve_status.message;
  });
  // a failed write is the output's problem (full disk, file size limit), not the take's: name the output
  if (write_failed) return write_status;
  if (!solve_status) return solve_status;
  return write_status;
}

}  // namespace engine
