#include "engine/suggest/region_report.h"

#include <algorithm>
#include <cstdio>

#include "engine/mask/marker_region_weights.h"
#include "engine/mask/region_influence.h"

namespace engine {

std::vector<RegionReport> regionReports(const Rig& rig, const VertexMaskSampling& sampling, const MaskImage& masks,
                                        const std::vector<MaskSource>& sources, double min_influence,
                                        const std::vector<std::string>& marker_names, const Mesh::RowsX2f& marker_uv) {
  const RegionInfluence influence =
      regionInfluence(rig, sampling, vertexRegionWeights(sampling, masks), min_influence, sources);
  const bool placed = !marker_names.empty() && marker_uv.rows() == static_cast<Eigen::Index>(marker_names.size());
  const Eigen::MatrixXf weights = placed ? markerRegionWeights(rig, masks, marker_uv) : Eigen::MatrixXf();
  std::vector<RegionReport> reports;
  for (int k = 0; k < masks.regions; ++k) {
    RegionReport report;
    report.region = sources[static_cast<size_t>(k)].region;
    for (int i = 0; i < rig.shapeCount(); ++i)
      if (influence.solved(i, k))
        report.shapes.emplace_back(rig.shapes[static_cast<size_t>(i)].name, influence.influence(k, i));
    std::stable_sort(report.shapes.begin(), report.shapes.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    report.markers_placed = placed;
    if (placed) {
      for (Eigen::Index q = 0; q < weights.rows(); ++q) {
        report.marker_weight += weights(q, k);
        if (weights(q, k) >= kWeightedMarkerShare) report.markers.push_back(marker_names[static_cast<size_t>(q)]);
      }
      if (report.markers.size() < report.shapes.size())
        report.warning = "region \"" + report.region + "\" weights " + std::to_string(report.markers.size()) +
                         " marker" + (report.markers.size() == 1 ? "" : "s") + " but solves " +
                         std::to_string(report.shapes.size()) +
                         " shapes: its weights may be poorly determined (grow the region, or exclude shapes)";
    }
    reports.push_back(std::move(report));
  }
  return reports;
}

std::vector<std::string> regionReportLines(const std::vector<RegionReport>& reports) {
  std::vector<std::string> lines;
  for (const RegionReport& r : reports) {
    std::string shapes;
    for (const auto& [name, value] : r.shapes) {
      char text[128];
      std::snprintf(text, sizeof text, "%s%s %.2f", shapes.empty() ? "" : ", ", name.c_str(), value);
      shapes += text;
    }
    lines.push_back(r.region + ": solves " + std::to_string(r.shapes.size()) + " shape" +
                    (r.shapes.size() == 1 ? "" : "s") + (shapes.empty() ? "" : " (" + shapes + ")"));
    if (!r.markers_placed) {
      lines.push_back("  markers: not placed yet (run place-markers)");
      continue;
    }
    std::string markers;
    for (const auto& m : r.markers)
      markers += (markers.empty() ? "" : ", ") + m;
    char weight[64];
    std::snprintf(weight, sizeof weight, " (sum of weights %.1f)", r.marker_weight);
    lines.push_back("  weights " + std::to_string(r.markers.size()) + " marker" + (r.markers.size() == 1 ? "" : "s") +
                    weight + (markers.empty() ? "" : ": " + markers));
  }
  return lines;
}

} // namespace engine
