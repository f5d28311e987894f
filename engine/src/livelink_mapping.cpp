#include "engine/export/livelink_mapping.h"

#include <cassert>
#include <cctype>

#include "engine/export/arkit_shapes.h"
#include "engine/mask/region_side.h"

namespace engine {
namespace {

std::string lower(std::string text) {
  for (auto& c : text)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

int findShape(const std::vector<std::string>& lowered, const std::vector<std::string>& candidates) {
  for (const auto& candidate : candidates)
    for (size_t i = 0; i < lowered.size(); ++i)
      if (lowered[i] == lower(candidate)) return static_cast<int>(i);
  return -1;
}

// The coefficients c_k over `regions` for `shape` (see the header).
std::vector<std::pair<int, double>> regionTerms(const TakeWeights& weights, const RegionRig* rig, int shape,
                                                const std::vector<int>& regions) {
  const int shapes = weights.shapeCount();
  std::vector<std::pair<int, double>> terms;
  std::vector<double> energy(regions.size(), 0.0);
  double total = 0.0;
  if (rig && regions.size() > 1) {
    const auto& delta = rig->rig.shapes[static_cast<size_t>(shape)].delta;
    for (Eigen::Index v = 0; v < delta.rows(); ++v) {
      const double d2 = delta.row(v).cast<double>().squaredNorm();
      if (d2 == 0.0) continue;
      double rho = 0.0;
      for (int k : regions)
        rho += rig->region_weights(v, k);
      for (size_t n = 0; n < regions.size(); ++n)
        energy[n] += rho * rig->region_weights(v, regions[n]) * d2;
      total += rho * rho * d2;
    }
  }
  for (size_t n = 0; n < regions.size(); ++n) {
    const double c = total > 0.0 ? energy[n] / total : 1.0 / static_cast<double>(regions.size());
    if (c != 0.0) terms.emplace_back(regions[n] * shapes + shape, c);
  }
  return terms;
}

} // namespace

LiveLinkMapping liveLinkMapping(const TakeWeights& weights, const RegionRig* rig) {
  assert(!rig || (rig->rig.shapeCount() == weights.shapeCount() && rig->regionCount() == weights.regionCount() &&
                  "the rig must be the weights' rig"));
  std::vector<std::string> lowered;
  for (const auto& name : weights.shape_names)
    lowered.push_back(lower(name));
  std::vector<int> all_regions, left_regions, right_regions;
  for (int k = 0; k < weights.regionCount(); ++k) {
    all_regions.push_back(k);
    const FaceSide side = regionSide(weights.region_names[static_cast<size_t>(k)]);
    if (side == FaceSide::left) left_regions.push_back(k);
    if (side == FaceSide::right) right_regions.push_back(k);
  }

  LiveLinkMapping mapping;
  std::vector<bool> used(static_cast<size_t>(weights.shapeCount()), false);
  bool noted_left = false, noted_right = false;
  for (const ArkitShape& arkit : arkitShapes()) {
    LiveLinkColumn column;
    int shape = findShape(lowered, {arkit.name});
    const std::vector<int>* regions = &all_regions;
    if (shape < 0 && arkit.side != FaceSide::none) {
      const bool left = arkit.side == FaceSide::left;
      shape = findShape(lowered, {arkit.base + (left ? "_L" : "_R"), arkit.base + (left ? "_Left" : "_Right")});
      if (shape < 0) {
        shape = findShape(lowered, {arkit.base});
        const std::vector<int>& side_regions = left ? left_regions : right_regions;
        if (shape >= 0 && weights.regionCount() > 1) {
          if (!side_regions.empty()) {
            regions = &side_regions;
          } else if (!(left ? noted_left : noted_right)) {
            (left ? noted_left : noted_right) = true;
            mapping.notes.push_back(std::string("no region name says ") + (left ? "left" : "right") + ", so the " +
                                    (left ? "Left" : "Right") + " columns of side-less shapes mix every region");
          }
        }
      }
    }
    if (shape >= 0) {
      column.shape = shape;
      column.terms = regionTerms(weights, rig, shape, *regions);
      used[static_cast<size_t>(shape)] = true;
    } else if (arkit.side == FaceSide::none) {
      // 4. a side-less ARKit shape the rig splits in two (ICT's browInnerUp_L / _R): the mean of both sides
      const int l = findShape(lowered, {arkit.name + "_L", arkit.name + "_Left"});
      const int r = findShape(lowered, {arkit.name + "_R", arkit.name + "_Right"});
      if (l >= 0 && r >= 0) {
        column.shape = l;
        for (int half : {l, r}) {
          for (auto [row, c] : regionTerms(weights, rig, half, all_regions))
            column.terms.emplace_back(row, 0.5 * c);
          used[static_cast<size_t>(half)] = true;
        }
      }
    }
    mapping.columns.push_back(std::move(column));
  }
  for (int i = 0; i < weights.shapeCount(); ++i)
    if (!used[static_cast<size_t>(i)]) mapping.unmatched_shapes.push_back(weights.shape_names[static_cast<size_t>(i)]);
  return mapping;
}

} // namespace engine
