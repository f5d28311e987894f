// Studio live feedback and comparison: the current frame's solve while a stroke is open (a single-frame re-solve
// with the m_k(q) the session keeps up to date over the painted texels), the residual heat of the current
// frame, the global solve for the side-by-side view, and the renderer caches these views need (cells, cell values,
// compare weights).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/solve/marker_residuals.h"
#include "studio.h"

namespace studio {

void Studio::resetViewState() {
  views_.ray_cast = engine::MeshRayCast{};
  views_.ray_cast_built = false;
  views_.ray_surface_key.clear();
  views_.cpu_blend.reset();
  camera_tool_.reset();
  views_.frame_resolve = engine::FrameResolve{};
  views_.frame_resolve_setup.reset();
  views_.live_frame = -1;
  views_.residuals.resize(0);
  views_.residuals_dirty = true;
  marker_tool_.reset();
  views_.cell_hover = CellHover{};
  views_.compare_job.cancel();
  views_.compare.reset();
  views_.compare_started = false;
  views_.compare_weights.resize(0, 0);
  ++views_.compare_revision;
}

// [SECTION] Global solve (side by side)

void Studio::pollCompareSolve() {
  if (!document_) return;
  Document& doc = *document_;
  SolveResult result;
  if (views_.compare_job.takeResult(result)) {
    // (shapes without a pose: the Basis panel says so already)
    if (!result.status && result.shapes_without_pose.empty()) setError("global solve: " + result.status.text());
    views_.compare = std::move(result);
    ++views_.compare_revision;
  }
  // The comparison follows the take and the basis (not the masks: the global solve does not use them).
  const bool stale = views_.compare_started &&
                     (views_.compare_take != take_index_ || views_.compare_project_revision != doc.project_revision);
  if (stale) {
    views_.compare_job.cancel();
    views_.compare.reset();
    views_.compare_started = false;
    ++views_.compare_revision;
  }
  if (!display_.side_by_side || views_.compare_started || timeline_take_.empty()) return;
  engine::RetargetOverrides global;
  global.mode = engine::SolveMode::global;
  views_.compare_job.setOverrides(global);
  views_.compare_job.start(projectForSolve(doc), take_index_, doc.marker_weights, doc.masks.region_names,
                           doc.solved_shapes, 0, false);
  views_.compare_started = true;
  views_.compare_take = take_index_;
  views_.compare_project_revision = doc.project_revision;
}

// [SECTION] Live feedback while painting

void Studio::liveResolve() {
  Document& doc = *document_;
  if (!hasSolve() || !solve_->setup || !solve_->targets) return;
  const engine::RetargetSetup& setup = *solve_->setup;
  const engine::FrameTargets& targets = *solve_->targets;
  // The global mode ignores the masks: nothing to re-solve.
  if (setup.mode != engine::SolveMode::localized || doc.marker_weights.rows() != setup.markerCount()) return;
  const int frame = clock_.frame();
  if (frame < 0 || frame >= targets.frameCount()) return;
  const auto started = std::chrono::steady_clock::now();
  const Eigen::MatrixXd A = doc.marker_weights.cast<double>();
  engine::Status status;
  if (views_.frame_resolve_setup != solve_->setup) {
    status = views_.frame_resolve.setup(setup.S, A, setup.settings, doc.solved_shapes);
    views_.frame_resolve_setup = status ? solve_->setup : nullptr;
  } else {
    status = views_.frame_resolve.setMarkerWeights(A, doc.solved_shapes);
  }
  if (!status) return; // e.g. a region painted away entirely; the background solve reports it
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  if (!targets.frame(frame, t, present)) return;
  const int shapes = setup.shapeCount(), regions = doc.regionCount();
  // Warm start and smoothing anchor: the previous frame of the take solve, when it has the same regions.
  Eigen::VectorXd previous;
  const bool has_previous = frame > 0 && solve_->region_count == regions && solve_->shape_count == shapes;
  if (has_previous) previous = solve_->weights.col(frame - 1).cast<double>();
  Eigen::MatrixXd W;
  if (views_.frame_resolve.solve(t, present.data(), has_previous ? &previous : nullptr, W) != solver::SolveError::none)
    return;
  views_.live_weights_frame = W.transpose().cast<float>(); // #K by #S
  views_.live_frame = frame;
  views_.live_mask_revision = doc.mask_weights_revision;
  ++views_.live_solves;
  views_.live_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
}

// [SECTION] Residual heat

glm::vec3 Studio::heatColour(float residual_mm) const {
  if (std::isnan(residual_mm)) return glm::vec3(0.45f); // not seen this frame
  // Blue (fits) - cyan - green - yellow - red (at heat_scale and beyond).
  static const glm::vec3 kRamp[] = {{0.15f, 0.35f, 0.95f},
                                    {0.10f, 0.80f, 0.90f},
                                    {0.25f, 0.85f, 0.30f},
                                    {0.98f, 0.85f, 0.15f},
                                    {0.95f, 0.20f, 0.12f}};
  const float t = std::clamp(residual_mm / std::max(views_.heat_scale, 1e-6f), 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(t), 3);
  return glm::mix(kRamp[i], kRamp[i + 1], t - static_cast<float>(i));
}

void Studio::updateResiduals() {
  if (!display_.residual_heat || !views_.residuals_dirty || !document_) return;
  views_.residuals_dirty = false;
  Document& doc = *document_;
  const int frame = clock_.frame();
  const bool ready = hasSolve() && solve_->setup && solve_->targets && frame >= 0 &&
                     frame < solve_->targets->frameCount() && frame_weights_.rows() == doc.marker_weights.cols() &&
                     doc.marker_weights.rows() == solve_->setup->markerCount() &&
                     frame_weights_.cols() == solve_->setup->shapeCount();
  if (!ready) {
    views_.residuals.resize(0);
    views_.compare_residuals.resize(0);
    ++views_.residuals_revision;
    return;
  }
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  solve_->targets->frame(frame, t, present);
  // The weights on screen (the take solve, or the live re-solve), each region blended by the marker's m_k(q).
  const Eigen::MatrixXd W = frame_weights_.transpose().cast<double>();
  views_.residuals = engine::markerResiduals(solve_->setup->S, W, doc.marker_weights.cast<double>(), t, present.data());
  views_.region_fits = engine::regionFits(solve_->setup->S, W, doc.marker_weights.cast<double>(), t, present.data());
  views_.frame_fit = engine::meanRegionFit(views_.region_fits);
  // Side by side: the global pane's markers show the global solve's own fit, on the same scale.
  views_.compare_residuals.resize(0);
  const SolveResult* global = hasCompareSolve() ? &*views_.compare : nullptr;
  if (display_.side_by_side && global && global->setup && global->targets && frame < global->targets->frameCount() &&
      frame < global->frame_count && global->setup->markerCount() == solve_->setup->markerCount()) {
    Eigen::VectorXd tg;
    std::vector<std::uint8_t> present_g;
    global->targets->frame(frame, tg, present_g);
    const Eigen::MatrixXd Wg = global->weights.col(frame).cast<double>(); // #S by 1 region
    views_.compare_residuals = engine::markerResiduals(global->setup->S, Wg, global->setup->A, tg, present_g.data());
  }
  if (display_.heat_max_mm > 0.0f) {
    views_.heat_scale = display_.heat_max_mm;
  } else {
    // Automatic: the frame's 95th percentile, at least 0.5 mm so a well-fitting frame is not all red.
    std::vector<float> seen;
    for (Eigen::Index q = 0; q < views_.residuals.size(); ++q)
      if (!std::isnan(views_.residuals[q])) seen.push_back(views_.residuals[q]);
    float scale = 0.5f;
    if (!seen.empty()) {
      const size_t k = std::min(seen.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(seen.size())));
      std::nth_element(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(k), seen.end());
      scale = std::max(scale, seen[k]);
    }
    views_.heat_scale = scale;
  }
  ++views_.residuals_revision;
}

// [SECTION] Renderer caches of the views

void Studio::syncViewCaches() {
  Document& doc = *document_;
  RendererSync& sync = renderer_sync_;
  // Cells: when the markers moved (an edit, its undo, a replacement of the masks at another size) or for a new
  // document.
  sync.cells(renderer_, doc.markers_complete ? doc.cells : engine::MarkerCells{}, doc.revisions().markers);
  if (display_.marker_cells && doc.marker_weights.cols() > 0) {
    const int region = std::clamp(brush_.region, 0, static_cast<int>(doc.marker_weights.cols()) - 1);
    std::vector<float> values(static_cast<size_t>(doc.marker_weights.rows()));
    for (Eigen::Index q = 0; q < doc.marker_weights.rows(); ++q)
      values[static_cast<size_t>(q)] = doc.marker_weights(q, region);
    sync.cellValues(renderer_, std::move(values));
  }
  // Compare weights: the global solve's frame in every region row (r_k(v) sums to 1, so the blend is global).
  if (display_.side_by_side) {
    const int regions = doc.regionCount(), shapes = doc.rig.shapeCount(), frame = clock_.frame();
    const CompareWeightsRevision revision{views_.compare_revision, frame, regions};
    if (sync.compareWeightsStale(revision)) {
      views_.compare_weights.setZero(regions, shapes);
      if (hasCompareSolve() && views_.compare->shape_count == shapes && views_.compare->frame_count > 0) {
        const int f = std::clamp(frame, 0, views_.compare->frame_count - 1);
        for (int k = 0; k < regions; ++k)
          for (int i = 0; i < shapes; ++i)
            views_.compare_weights(k, i) = views_.compare->weights(i, f);
      }
      sync.compareWeights(renderer_, views_.compare_weights, revision);
      views_.residuals_dirty = true; // the global pane's heat follows its weights
    }
  }
  // Residuals follow the frame and the weights on screen.
  if (views_.heat_shown != display_.residual_heat || views_.heat_side_by_side != display_.side_by_side) {
    views_.heat_shown = display_.residual_heat;
    views_.heat_side_by_side = display_.side_by_side;
    views_.residuals_dirty = true;
  }
  if (views_.residual_frame != clock_.frame() || views_.residual_solves != views_.live_solves ||
      views_.residual_solve != (solve_ ? solve_->mask_revision + 1 : 0)) {
    views_.residual_frame = clock_.frame();
    views_.residual_solves = views_.live_solves;
    views_.residual_solve = solve_ ? solve_->mask_revision + 1 : 0;
    views_.residuals_dirty = true;
  }
  updateResiduals();
}

} // namespace studio
