#include "engine/suggest/mask_suggestion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>

#include "engine/suggest/region_label_masks.h"
#include "region_names.h"
#include "surface_clusters.h"

namespace engine {
namespace {

using detail::Surface;

// With an odd count and a split, the cluster with the largest share of vertices this close to the mirror plane
// (relative to the half's width) stays whole across the middle.
constexpr double kMiddleBand = 0.15;

// #ids by #shapes |delta_i(v)|, and the same divided by each shape's largest value (0 for a shape that moves no
// paintable vertex).
void motionMagnitudes(const Rig& rig, const std::vector<int>& ids, Eigen::MatrixXf& raw, Eigen::MatrixXf& scaled) {
  raw.resize(static_cast<Eigen::Index>(ids.size()), rig.shapeCount());
  for (int i = 0; i < rig.shapeCount(); ++i)
    for (size_t r = 0; r < ids.size(); ++r)
      raw(static_cast<Eigen::Index>(r), i) = rig.shapes[static_cast<size_t>(i)].delta.row(ids[r]).norm();
  scaled = raw;
  for (int i = 0; i < rig.shapeCount(); ++i) {
    const float largest = raw.col(i).maxCoeff();
    scaled.col(i) = largest > 0.0f ? (raw.col(i) / largest).eval() : Eigen::VectorXf::Zero(raw.rows()).eval();
  }
}

// Which side is the performer's left: shapes whose names say a side vote with their motion.
void decideLeft(const Rig& rig, const Eigen::MatrixXf& raw, const std::vector<int>& ids, const MirrorPlane& plane,
                MaskSuggestion& out) {
  double vote = 0.0, total = 0.0;
  std::vector<std::string> voters;
  for (int i = 0; i < rig.shapeCount(); ++i) {
    const FaceSide side = regionSide(rig.shapes[static_cast<size_t>(i)].name);
    if (side == FaceSide::none) continue;
    const double sign = side == FaceSide::left ? 1.0 : -1.0;
    for (size_t r = 0; r < ids.size(); ++r) {
      const double m = raw(static_cast<Eigen::Index>(r), i);
      vote += sign * m * (plane.side(rig.neutral.V.row(ids[r]).cast<double>().transpose()) >= 0 ? 1.0 : -1.0);
      total += m;
    }
    if (voters.size() < 2) voters.push_back(rig.shapes[static_cast<size_t>(i)].name);
  }
  const Eigen::Vector3d& n = plane.normal;
  char axis[64];
  Eigen::Index largest = 0;
  n.cwiseAbs().maxCoeff(&largest);
  if (std::abs(n[largest]) > 0.95)
    std::snprintf(axis, sizeof axis, "+%c", "XYZ"[largest]);
  else
    std::snprintf(axis, sizeof axis, "(%.3f, %.3f, %.3f)", n.x(), n.y(), n.z());
  if (total > 0 && std::abs(vote) > 0.2 * total) {
    out.left_on_normal_side = vote > 0;
    out.left_evidence = "the shapes named left or right (" + voters[0] + (voters.size() > 1 ? ", " + voters[1] : "") +
                        ", ...) put the performer's left on the " + (vote > 0 ? "" : "opposite ") + "side of " + axis;
  } else {
    out.left_on_normal_side = true;
    out.left_evidence = std::string("no shape names a side; the performer's left is taken on the side of ") + axis +
                        " (Y up, Z forward)";
  }
}

// The clusters in order from the top of the face (highest mean v in UV) to the bottom.
std::vector<int> topToBottom(const std::vector<int>& label, int clusters, const std::vector<int>& ids,
                             const VertexMaskSampling& sampling) {
  std::vector<double> sum(static_cast<size_t>(clusters), 0.0);
  std::vector<int> count(static_cast<size_t>(clusters), 0);
  for (const int v : ids)
    if (const int c = label[static_cast<size_t>(v)]; c >= 0) {
      sum[static_cast<size_t>(c)] += sampling.uv(v, 1);
      ++count[static_cast<size_t>(c)];
    }
  std::vector<double> height(static_cast<size_t>(clusters));
  for (int c = 0; c < clusters; ++c)
    height[size_t(c)] = count[size_t(c)] ? sum[size_t(c)] / count[size_t(c)] : 0.0;
  std::vector<int> order(static_cast<size_t>(clusters));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return height[size_t(a)] > height[size_t(b)]; });
  return order;
}

// With an odd count and a split: the cluster with the largest share of its vertices near the mirror plane.
int middleCluster(const std::vector<int>& label, int clusters, const std::vector<int>& half, const MirrorPlane& plane,
                  const Mesh::RowsX3f& V) {
  double width = 0.0;
  for (const int v : half)
    width = std::max(width, plane.side(V.row(v).cast<double>().transpose()));
  int middle = 0;
  double best = -1.0;
  for (int c = 0; c < clusters; ++c) {
    int near = 0, count = 0;
    for (const int v : half)
      if (label[static_cast<size_t>(v)] == c) {
        ++count;
        near += plane.side(V.row(v).cast<double>().transpose()) < kMiddleBand * width;
      }
    const double share = count ? double(near) / count : 0.0;
    if (share > best) {
      best = share;
      middle = c;
    }
  }
  return middle;
}

} // namespace

const char* sideSplitName(SideSplit sides) {
  switch (sides) {
  case SideSplit::split:
    return "split";
  case SideSplit::none:
    return "none";
  default:
    return "auto";
  }
}

bool parseSideSplit(const std::string& text, SideSplit& out) {
  for (const SideSplit s : {SideSplit::automatic, SideSplit::split, SideSplit::none})
    if (text == sideSplitName(s)) {
      out = s;
      return true;
    }
  return false;
}

Status suggestMasks(const Rig& rig, const VertexMaskSampling& sampling, const MaskSuggestionOptions& options,
                    MaskSuggestion& out) {
  out = MaskSuggestion{};
  const int K = options.regions;
  if (K < 1 || K > kMaxSuggestedRegions)
    return Status::failure("", "the number of regions must be from 1 to " + std::to_string(kMaxSuggestedRegions) +
                                   ", not " + std::to_string(K));
  if (options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384)
    return Status::failure("", "the mask size must be from 1 to 16384 texels a side, not " +
                                   std::to_string(options.width) + "x" + std::to_string(options.height));
  if (!(options.feather >= 0.0 && options.feather <= 1.0))
    return Status::failure("", "the feather must be from 0 to 1 (a share of the UV layout's size)");
  const Surface surface = detail::paintableSurface(rig, sampling);
  if (surface.ids.size() < 3) return Status::failure("", "the rig has no paintable surface (no paintable triangle)");
  const Mesh::RowsX3f& V = rig.neutral.V;
  Eigen::MatrixXf raw, scaled;
  motionMagnitudes(rig, surface.ids, raw, scaled);
  std::vector<uint8_t> moved(surface.ids.size(), 0);
  for (size_t r = 0; r < surface.ids.size(); ++r)
    moved[r] = rig.shapeCount() > 0 && scaled.row(static_cast<Eigen::Index>(r)).maxCoeff() >= options.min_motion;
  if (K > 1 && std::find(moved.begin(), moved.end(), 1) == moved.end())
    return Status::failure("", "no shape of the rig moves its paintable surface");

  out.mirror = findMirrorPlane(V, surface.ids);
  decideLeft(rig, raw, surface.ids, out.mirror, out);
  out.split = K > 1 && (options.sides == SideSplit::split || (options.sides == SideSplit::automatic && K % 2 == 0));
  const FaceSide positive = out.left_on_normal_side ? FaceSide::left : FaceSide::right;
  const FaceSide negative = out.left_on_normal_side ? FaceSide::right : FaceSide::left;
  std::vector<int> row_of(static_cast<size_t>(V.rows()), -1);
  for (size_t r = 0; r < surface.ids.size(); ++r)
    row_of[static_cast<size_t>(surface.ids[r])] = static_cast<int>(r);

  std::vector<int>& region = out.vertex_region;
  region.assign(static_cast<size_t>(V.rows()), -1);
  std::vector<std::vector<int>> groups; // regions named alike (a left/right pair), see nameRegions()
  if (K == 1) {
    for (const int v : surface.ids)
      region[static_cast<size_t>(v)] = 0;
    groups.push_back({0});
    out.regions.push_back({"", FaceSide::none, "", 0});
  } else if (out.split) {
    // fold: the normal's side, each vertex with its partner's motion added
    std::vector<int> half, other;
    for (const int v : surface.ids)
      (out.mirror.side(V.row(v).cast<double>().transpose()) >= 0 ? half : other).push_back(v);
    const std::vector<int> partner = mirrorPartners(V, out.mirror, half, surface.ids);
    Eigen::MatrixXf folded(static_cast<Eigen::Index>(half.size()), scaled.cols());
    std::vector<uint8_t> half_moved(half.size());
    for (size_t j = 0; j < half.size(); ++j) {
      const int r = row_of[static_cast<size_t>(half[j])], q = row_of[static_cast<size_t>(partner[j])];
      folded.row(static_cast<Eigen::Index>(j)) = scaled.row(r) + scaled.row(q);
      half_moved[j] = moved[static_cast<size_t>(r)] || moved[static_cast<size_t>(q)];
    }
    const int clusters = (K + 1) / 2;
    Status status;
    std::vector<int> label =
        detail::clusterMembers(half, folded, half_moved, clusters, options.compactness, surface, V, status);
    if (!status) return status;
    const int middle = K % 2 == 1 ? middleCluster(label, clusters, half, out.mirror, V) : -1;
    // the other side copies its partner's cluster
    const std::vector<int> other_partner = mirrorPartners(V, out.mirror, other, half);
    std::vector<int> mirrored(static_cast<size_t>(V.rows()), -1);
    for (size_t j = 0; j < other.size(); ++j)
      mirrored[static_cast<size_t>(other[j])] = label[static_cast<size_t>(other_partner[j])];
    // regions: clusters top to bottom, each a left/right pair (the middle one whole)
    std::vector<int> positive_region(static_cast<size_t>(clusters)), negative_region(static_cast<size_t>(clusters));
    for (const int c : topToBottom(label, clusters, half, sampling)) {
      if (c == middle) {
        positive_region[size_t(c)] = negative_region[size_t(c)] = static_cast<int>(out.regions.size());
        groups.push_back({static_cast<int>(out.regions.size())});
        out.regions.push_back({"", FaceSide::none, "", 0});
        continue;
      }
      groups.emplace_back();
      for (const bool is_left : {true, false}) { // left before right
        const bool on_positive = is_left == out.left_on_normal_side;
        (on_positive ? positive_region : negative_region)[size_t(c)] = static_cast<int>(out.regions.size());
        groups.back().push_back(static_cast<int>(out.regions.size()));
        out.regions.push_back({"", on_positive ? positive : negative, "", 0});
      }
    }
    for (const int v : half)
      region[static_cast<size_t>(v)] = positive_region[static_cast<size_t>(label[static_cast<size_t>(v)])];
    for (const int v : other)
      region[static_cast<size_t>(v)] = negative_region[static_cast<size_t>(mirrored[static_cast<size_t>(v)])];
  } else {
    Status status;
    std::vector<int> label =
        detail::clusterMembers(surface.ids, scaled, moved, K, options.compactness, surface, V, status);
    if (!status) return status;
    std::vector<int> index(static_cast<size_t>(K));
    for (const int c : topToBottom(label, K, surface.ids, sampling)) {
      index[static_cast<size_t>(c)] = static_cast<int>(out.regions.size());
      // a region with four fifths of its vertices on one side is named for that side
      int on_positive = 0, count = 0;
      for (const int v : surface.ids)
        if (label[static_cast<size_t>(v)] == c) {
          ++count;
          on_positive += out.mirror.side(V.row(v).cast<double>().transpose()) >= 0;
        }
      FaceSide side = FaceSide::none;
      if (count > 0 && on_positive * 5 >= count * 4) side = positive;
      if (count > 0 && (count - on_positive) * 5 >= count * 4) side = negative;
      groups.push_back({static_cast<int>(out.regions.size())});
      out.regions.push_back({"", side, "", 0});
    }
    for (const int v : surface.ids)
      region[static_cast<size_t>(v)] = index[static_cast<size_t>(label[static_cast<size_t>(v)])];
  }

  for (const int v : surface.ids)
    ++out.regions[static_cast<size_t>(region[static_cast<size_t>(v)])].vertices;
  for (size_t k = 0; k < out.regions.size(); ++k)
    if (out.regions[k].vertices == 0) out.notes.push_back("region " + std::to_string(k + 1) + " came out empty");
  detail::nameRegions(raw, surface.ids, region, rig, groups, out.regions);
  for (int v = 0; v < rig.vertexCount(); ++v)
    if (region[static_cast<size_t>(v)] < 0) {
      const int source = sampling.source[static_cast<size_t>(v)];
      region[static_cast<size_t>(v)] = source >= 0 ? region[static_cast<size_t>(source)] : 0;
    }

  // feather: a share of the larger side of the paintable layout's UV bounding box
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  const Mesh& mesh = rig.neutral;
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (rig.paintable_faces.empty() || rig.paintable_faces[static_cast<size_t>(f)])
      for (int c = 0; c < 3; ++c) {
        lo = lo.cwiseMin(mesh.UV.row(mesh.FUV(f, c)).transpose());
        hi = hi.cwiseMax(mesh.UV.row(mesh.FUV(f, c)).transpose());
      }
  const double extent = std::clamp(double((hi - lo).maxCoeff()), 0.0, 1.0);
  out.masks = regionLabelMasks(mesh, rig.paintable_faces, region, static_cast<int>(out.regions.size()), options.width,
                               options.height, options.feather * extent * options.width);
  return Status::success();
}

} // namespace engine
