#pragma once
// The per-region report (suggest-masks, the studio's suggestion window): the shapes each region solves, the markers it
// weights, and a warning where a region weights fewer markers than it solves shapes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/mask/mask_image.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"

namespace engine {

// A marker counts as weighted by a region when at least this share of its Voronoi cell is the region's.
constexpr double kWeightedMarkerShare = 0.1;

struct RegionReport {
  std::string region;
  std::vector<std::pair<std::string, double>> shapes; // the shapes it solves with their influence, largest first
  std::vector<std::string> markers;                   // the face markers it weights (m_k(q) >= kWeightedMarkerShare)
  double marker_weight = 0.0;                         // sum over all markers of m_k(q)
  bool markers_placed = false;                        // false: no marker UVs were given, `markers` is not known
  // "region \"mouth_left\" weights 3 markers but solves 7 shapes: ..."; empty when fine or markers are unknown
  std::string warning;
};

// @param[in] masks          normalized masks, one plane per entry of `sources`
// @param[in] sources        the regions' names and include/exclude lists (MaskSource::path is not read)
// @param[in] min_influence  as Project::min_influence
// @param[in] marker_names   the face markers, in the order of marker_uv's rows; may be empty
// @param[in] marker_uv      #markers by 2 UVs in [0, 1]
std::vector<RegionReport> regionReports(const Rig& rig, const VertexMaskSampling& sampling, const MaskImage& masks,
                                        const std::vector<MaskSource>& sources, double min_influence,
                                        const std::vector<std::string>& marker_names, const Mesh::RowsX2f& marker_uv);

// Two lines per region ("eye_left: solves eyeBlink 0.93, ..." / "  weights 12 markers: F1, F3, ..."), for printing.
std::vector<std::string> regionReportLines(const std::vector<RegionReport>& reports);

} // namespace engine
