#pragma once
// RendererSync: the renderer holds caches of the studio's state - the rig, the mask texture, r_k(v), the current
// frame's weights, the region styles, the marker dots, the marker cells and their values, the side-by-side view's
// global weights. RendererSync remembers the revision of each source it last uploaded and, once a frame, uploads only
// the sources whose revision moved (and of the masks only the texels that changed). Change tracking is the sources'
// revisions, compared by value: the document's own (engine::SessionRevisions, ProjectSession::maskChangeSince) and,
// for what the studio alone holds (solves, styles, residuals, a marker drag), the studio's counters. A new document
// forgets them all.
//
// [SECTION] Revisions of the sources
// [SECTION] RendererSync
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "document.h"
#include "engine/core/status.h"
#include "engine/mask/marker_cells.h"
#include "render/renderer.h"

namespace studio {

// [SECTION] Revisions of the sources

// The mask texture's source: which image, and whether it is the one the last upload came from. (The document's own
// texels are followed by its revisions().masks and maskChangeSince(), a replacement of the image included.)
struct MaskTextureRevision {
  std::uint64_t preview = 0; // the previewed suggestion's generation; 0 = the document's own masks
  int regions = 0;           // planes of the texture (a region edit reallocates it)
  bool operator==(const MaskTextureRevision&) const = default;
};

// What the current frame's #K by #S weights are computed from.
struct FrameWeightsRevision {
  std::uint64_t solve = 0;        // the take solve on screen (bumped when one lands or is dropped)
  int live_solves = 0;            // the single-frame re-solves while painting
  std::uint64_t mask_weights = 0; // the document's revisions().mask_weights (the region count follows it)
  int frame = -1;                 // the clock's frame
  bool operator==(const FrameWeightsRevision&) const = default;
};

// What the region styles are made of.
struct RegionStylesRevision {
  std::uint64_t looks = 0;   // the regions' colours, visibility and solo (the Regions panel)
  std::uint64_t preview = 0; // a previewed suggestion is drawn in the palette's colours
  bool operator==(const RegionStylesRevision&) const = default;
};

// What the marker dots are drawn from.
struct MarkerDotsRevision {
  std::uint64_t markers = 0;      // the document's revisions().markers: the marker UVs after an edit or its undo
  std::uint64_t moves = 0;        // a marker dragged, not yet released as an edit, and the selection (MarkerTool)
  std::uint64_t mask_weights = 0; // revisions().mask_weights: m_k(q), which mixes the dots' colours
  RegionStylesRevision styles;
  std::uint64_t heat = 0; // the residuals recomputed
  bool heat_shown = false, heat_side_by_side = false;
  bool operator==(const MarkerDotsRevision&) const = default;
};

// What the side-by-side view's global weights (#K by #S) are computed from.
struct CompareWeightsRevision {
  std::uint64_t solve = 0; // the global solve (bumped when one lands or is dropped)
  int frame = -1;
  int regions = 0;
  bool operator==(const CompareWeightsRevision&) const = default;
};

// [SECTION] RendererSync

class RendererSync {
public:
  // The rig, once per document; another document forgets every other upload and revision seen. Call first.
  // @param[in] document  the document's generation (bumped at each open: a new session counts from 1 again)
  // @return ok, or the renderer's reason for refusing the rig (it is not offered again)
  engine::Status rig(render::Renderer& renderer, const Document& doc, std::uint64_t document);

  // The mask texture: the whole of `shown` when its revision moved, else the document's texels changed since the
  // last upload (doc.maskChangeSince(the masks revision uploaded)); while a preview is shown the document's changes
  // wait - they go up with the whole image when the preview ends.
  // @param[in] shown  the masks the views show (the document's, or a previewed suggestion's)
  void masks(render::Renderer& renderer, const engine::MaskImage& shown, const MaskTextureRevision& revision,
             const Document& doc);

  // r_k(v), #V by #K, at the document's revisions().mask_weights `revision`.
  void regionWeights(render::Renderer& renderer, const Eigen::MatrixXf& vertex_weights, std::uint64_t revision);

  // True when the frame's weights were last uploaded from other sources than `revision`.
  bool frameWeightsStale(const FrameWeightsRevision& revision) const;
  // @param[in] weights  #K by #S, computed from `revision`
  void frameWeights(render::Renderer& renderer, const Eigen::MatrixXf& weights, const FrameWeightsRevision& revision);

  // The region styles and the marker dots, made (by `make`) only when their revision moved.
  void regionStyles(render::Renderer& renderer, const RegionStylesRevision& revision,
                    const std::function<std::vector<render::RegionStyle>()>& make);
  void markerDots(render::Renderer& renderer, const MarkerDotsRevision& revision,
                  const std::function<std::vector<render::MarkerDot>()>& make);

  // The markers' cells, at the document's revisions().markers `revision`; new cells want their values anew.
  void cells(render::Renderer& renderer, const engine::MarkerCells& cells, std::uint64_t revision);
  // The cells' values (#markers): uploaded when they differ from the last ones.
  void cellValues(render::Renderer& renderer, std::vector<float> values);

  // True when the global weights were last uploaded from other sources than `revision`.
  bool compareWeightsStale(const CompareWeightsRevision& revision) const;
  // @param[in] weights  #K by #S, computed from `revision`
  void compareWeights(render::Renderer& renderer, const Eigen::MatrixXf& weights,
                      const CompareWeightsRevision& revision);

  // Forgets every upload: the next calls upload each source whole.
  void forget();

private:
  std::optional<std::uint64_t> rig_;
  std::optional<MaskTextureRevision> mask_texture_;
  std::uint64_t masks_ = 0; // the document's revisions().masks the texture holds (when it shows the document's)
  std::optional<std::uint64_t> region_weights_;
  std::optional<FrameWeightsRevision> frame_weights_;
  std::optional<RegionStylesRevision> styles_;
  std::optional<MarkerDotsRevision> markers_;
  std::optional<std::uint64_t> cells_;
  std::optional<std::vector<float>> cell_values_;
  std::optional<CompareWeightsRevision> compare_weights_;
};

} // namespace studio
