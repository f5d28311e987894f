#include "engine/mask_suggestion.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "engine/region_label_masks.h"
#include "nearest_point_grid.h"

namespace engine {
namespace {

constexpr int kRestarts = 4;
constexpr int kMaxIterations = 100;
// With an odd count and a split, the cluster with the largest share of vertices this close to the mirror plane
// (relative to the half's width) stays whole across the middle.
constexpr double kMiddleBand = 0.15;

struct Surface {
  std::vector<int> ids;                     // paintable vertices, ascending
  std::vector<std::vector<int>> neighbours; // #V: edge neighbours along paintable triangles
};

Surface paintableSurface(const Rig& rig, const VertexMaskSampling& sampling) {
  Surface surface;
  for (int v = 0; v < rig.vertexCount(); ++v)
    if (sampling.paintable[static_cast<size_t>(v)]) surface.ids.push_back(v);
  surface.neighbours.resize(static_cast<size_t>(rig.vertexCount()));
  const Mesh& mesh = rig.neutral;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (!rig.paintable_faces.empty() && !rig.paintable_faces[static_cast<size_t>(f)]) continue;
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      surface.neighbours[static_cast<size_t>(a)].push_back(b);
      surface.neighbours[static_cast<size_t>(b)].push_back(a);
    }
  }
  for (auto& list : surface.neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return surface;
}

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

// k-means on the rows of X: k-means++ seeding from fixed seeds, the restart with the lowest inertia.
std::vector<int> kMeans(const Eigen::MatrixXf& X, int k) {
  const int n = static_cast<int>(X.rows());
  std::vector<int> best_label(static_cast<size_t>(n), 0);
  double best_inertia = std::numeric_limits<double>::infinity();
  for (int restart = 0; restart < kRestarts; ++restart) {
    std::mt19937 random(static_cast<uint32_t>(1 + restart));
    const auto uniform = [&] { return static_cast<double>(random()) / 4294967296.0; };
    Eigen::MatrixXf centres(k, X.cols());
    centres.row(0) = X.row(std::min(n - 1, static_cast<int>(uniform() * n)));
    Eigen::VectorXd nearest(n);
    for (int r = 0; r < n; ++r)
      nearest[r] = (X.row(r) - centres.row(0)).squaredNorm();
    for (int c = 1; c < k; ++c) {
      double pick = uniform() * nearest.sum();
      int chosen = n - 1;
      for (int r = 0; r < n; ++r) {
        pick -= nearest[r];
        if (pick < 0) {
          chosen = r;
          break;
        }
      }
      centres.row(c) = X.row(chosen);
      for (int r = 0; r < n; ++r)
        nearest[r] = std::min<double>(nearest[r], (X.row(r) - centres.row(c)).squaredNorm());
    }
    std::vector<int> label(static_cast<size_t>(n), -1);
    double inertia = 0.0;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
      bool changed = false;
      inertia = 0.0;
      for (int r = 0; r < n; ++r) {
        Eigen::Index c = 0;
        inertia += (centres.rowwise() - X.row(r)).rowwise().squaredNorm().minCoeff(&c);
        if (label[static_cast<size_t>(r)] != static_cast<int>(c)) {
          label[static_cast<size_t>(r)] = static_cast<int>(c);
          changed = true;
        }
      }
      if (!changed) break;
      Eigen::MatrixXf sum = Eigen::MatrixXf::Zero(k, X.cols());
      std::vector<int> count(static_cast<size_t>(k), 0);
      for (int r = 0; r < n; ++r) {
        sum.row(label[static_cast<size_t>(r)]) += X.row(r);
        ++count[static_cast<size_t>(label[static_cast<size_t>(r)])];
      }
      for (int c = 0; c < k; ++c)
        if (count[static_cast<size_t>(c)] > 0) centres.row(c) = sum.row(c) / static_cast<float>(count[size_t(c)]);
    }
    if (inertia < best_inertia) {
      best_inertia = inertia;
      best_label = label;
    }
  }
  return best_label;
}

// Within `members` (flags in_set), each label keeps only its largest connected piece along the edges; the vertices
// of the other pieces become unlabelled (-1).
void keepLargestPieces(std::vector<int>& label, const std::vector<int>& members, const std::vector<uint8_t>& in_set,
                       const Surface& surface) {
  std::vector<int> piece(label.size(), -1);
  std::vector<int> piece_size, piece_label;
  std::vector<int> stack;
  for (const int start : members) {
    if (label[static_cast<size_t>(start)] < 0 || piece[static_cast<size_t>(start)] >= 0) continue;
    const int id = static_cast<int>(piece_size.size());
    piece_size.push_back(0);
    piece_label.push_back(label[static_cast<size_t>(start)]);
    stack.assign(1, start);
    piece[static_cast<size_t>(start)] = id;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      ++piece_size[static_cast<size_t>(id)];
      for (const int w : surface.neighbours[static_cast<size_t>(v)])
        if (in_set[static_cast<size_t>(w)] && piece[static_cast<size_t>(w)] < 0 &&
            label[static_cast<size_t>(w)] == label[static_cast<size_t>(start)]) {
          piece[static_cast<size_t>(w)] = id;
          stack.push_back(w);
        }
    }
  }
  std::map<int, int> largest; // label -> its largest piece
  for (size_t p = 0; p < piece_size.size(); ++p) {
    auto [it, inserted] = largest.emplace(piece_label[p], static_cast<int>(p));
    if (!inserted && piece_size[p] > piece_size[static_cast<size_t>(it->second)]) it->second = static_cast<int>(p);
  }
  for (const int v : members)
    if (label[static_cast<size_t>(v)] >= 0 && largest[label[static_cast<size_t>(v)]] != piece[static_cast<size_t>(v)])
      label[static_cast<size_t>(v)] = -1;
}

// Unlabelled members take the label nearest along the edges (breadth first from every labelled member); members no
// edge path reaches take the nearest labelled member in 3D.
void fillAlongSurface(std::vector<int>& label, const std::vector<int>& members, const std::vector<uint8_t>& in_set,
                      const Surface& surface, const Mesh::RowsX3f& V) {
  std::vector<int> queue, labelled;
  for (const int v : members)
    if (label[static_cast<size_t>(v)] >= 0) queue.push_back(v);
  labelled = queue;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    for (const int w : surface.neighbours[static_cast<size_t>(v)])
      if (in_set[static_cast<size_t>(w)] && label[static_cast<size_t>(w)] < 0) {
        label[static_cast<size_t>(w)] = label[static_cast<size_t>(v)];
        queue.push_back(w);
      }
  }
  if (labelled.empty()) return;
  const detail::NearestPointGrid grid(V, labelled);
  for (const int v : members)
    if (label[static_cast<size_t>(v)] < 0) label[static_cast<size_t>(v)] = label[size_t(grid.nearest(V.row(v)))];
}

// Clusters the moved members by their profiles (rows of `profile`, one per member) and position, then makes each
// cluster one connected piece and gives every member a cluster. @return #V labels (-1 outside members).
std::vector<int> clusterMembers(const std::vector<int>& members, const Eigen::MatrixXf& profile,
                                const std::vector<uint8_t>& moved, int clusters, const MaskSuggestionOptions& options,
                                const Surface& surface, const Mesh::RowsX3f& V, Status& status) {
  std::vector<int> label(static_cast<size_t>(V.rows()), -1);
  std::vector<int> rows;
  for (size_t r = 0; r < members.size(); ++r)
    if (moved[r]) rows.push_back(static_cast<int>(r));
  if (static_cast<int>(rows.size()) < clusters) {
    status = Status::failure("", "only " + std::to_string(rows.size()) + " paintable vertices move under the rig's " +
                                     "shapes, too few for " + std::to_string(clusters) + " clusters");
    return label;
  }
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const int v : members)
    centroid += V.row(v).transpose();
  centroid /= static_cast<float>(members.size());
  double spread = 0.0;
  for (const int v : members)
    spread += (V.row(v).transpose() - centroid).squaredNorm();
  const float radius = static_cast<float>(std::sqrt(spread / static_cast<double>(members.size())));
  const float position_weight = static_cast<float>(options.compactness) / std::max(radius, 1e-12f);
  Eigen::MatrixXf X(static_cast<Eigen::Index>(rows.size()), profile.cols() + 3);
  for (size_t j = 0; j < rows.size(); ++j) {
    const Eigen::RowVectorXf p = profile.row(rows[j]);
    X.row(static_cast<Eigen::Index>(j)) << p / std::max(p.norm(), 1e-12f),
        (V.row(members[static_cast<size_t>(rows[j])]) - centroid.transpose()) * position_weight;
  }
  const std::vector<int> cluster = kMeans(X, clusters);
  for (size_t j = 0; j < rows.size(); ++j)
    label[static_cast<size_t>(members[static_cast<size_t>(rows[j])])] = cluster[j];
  std::vector<uint8_t> in_set(static_cast<size_t>(V.rows()), 0);
  for (const int v : members)
    in_set[static_cast<size_t>(v)] = 1;
  // unmoved vertices first, so that they can bridge two moved patches of one cluster (both brows of an unsplit
  // face); then one piece per cluster, and the dropped pieces go to their neighbours
  fillAlongSurface(label, members, in_set, surface, V);
  keepLargestPieces(label, members, in_set, surface);
  fillAlongSurface(label, members, in_set, surface, V);
  return label;
}

// The part of the face a shape moves, from its name; else the name itself without side words.
std::string facePart(const std::string& shape) {
  std::string lower;
  for (char c : shape)
    lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  static const std::pair<const char*, std::vector<const char*>> kParts[] = {
      {"brow", {"brow"}},
      {"cheek", {"cheek"}},
      {"nose", {"nose", "sneer", "nostril"}},
      {"eye", {"eye", "blink", "squint", "lid", "look"}},
      {"jaw", {"jaw", "chin"}},
      {"mouth",
       {"mouth", "lip", "smile", "frown", "pucker", "funnel", "dimple", "press", "stretch", "roll", "shrug", "tongue"}},
  };
  for (const auto& [part, words] : kParts)
    for (const char* word : words)
      if (lower.find(word) != std::string::npos) return part;
  std::string name;
  for (char c : lower)
    name.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  for (const char* suffix : {"_left", "_right", "_l", "_r", "left", "right"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      name.resize(name.size() - s.size());
      break;
    }
  }
  return name.empty() ? "region" : name;
}

const char* sideWord(FaceSide side) {
  return side == FaceSide::left ? "left" : side == FaceSide::right ? "right" : "";
}

// Names the regions after the face part whose shapes have the largest share of their motion in them. Regions of one
// group (a left/right pair) share the part and differ by side; names are unique (a group whose best part is taken
// gets its next best, or a number). A group that covers a whole side is "face".
void nameRegions(const Eigen::MatrixXf& raw, const std::vector<int>& ids, const std::vector<int>& vertex_region,
                 const Rig& rig, const std::vector<std::vector<int>>& groups, std::vector<SuggestedRegion>& regions) {
  const int K = static_cast<int>(regions.size());
  Eigen::MatrixXd share = Eigen::MatrixXd::Zero(K, rig.shapeCount()); // share of shape i's motion in region k
  for (size_t r = 0; r < ids.size(); ++r)
    share.row(vertex_region[static_cast<size_t>(ids[r])]) += raw.row(static_cast<Eigen::Index>(r)).cast<double>();
  for (int i = 0; i < rig.shapeCount(); ++i) {
    const double total = share.col(i).sum();
    if (total > 0) share.col(i) /= total;
  }
  for (int k = 0; k < K; ++k) {
    Eigen::Index top = 0;
    if (rig.shapeCount() == 0) continue;
    share.row(k).maxCoeff(&top);
    regions[static_cast<size_t>(k)].top_shape = rig.shapes[static_cast<size_t>(top)].name;
  }
  std::vector<std::string> part_of, parts;
  for (const auto& shape : rig.shapes) {
    part_of.push_back(facePart(shape.name));
    if (std::find(parts.begin(), parts.end(), part_of.back()) == parts.end()) parts.push_back(part_of.back());
  }
  // A part scores (sum of its shapes' shares in the group)^2 / its shape count: how much of the part's motion the
  // group holds times how much of the group's motion is the part's (the group's total is the same for every part),
  // so that a part with many shapes each reaching a little into the group (the mouth into the eyes) does not win.
  const int G = static_cast<int>(groups.size());
  Eigen::MatrixXd score = Eigen::MatrixXd::Zero(G, static_cast<Eigen::Index>(parts.size()));
  Eigen::VectorXd part_shapes = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parts.size()));
  for (int i = 0; i < rig.shapeCount(); ++i) {
    if (share.col(i).sum() <= 0) continue; // moves no paintable vertex
    const auto p = std::find(parts.begin(), parts.end(), part_of[static_cast<size_t>(i)]) - parts.begin();
    part_shapes[p] += 1.0;
    for (int g = 0; g < G; ++g)
      for (const int k : groups[static_cast<size_t>(g)])
        score(g, p) += share(k, i);
  }
  for (Eigen::Index p = 0; p < score.cols(); ++p)
    score.col(p) = part_shapes[p] > 0 ? (score.col(p).array().square() / part_shapes[p]).matrix().eval()
                                      : Eigen::VectorXd::Zero(G).eval();
  // the most clear-cut groups choose first
  std::vector<int> order(static_cast<size_t>(G));
  std::iota(order.begin(), order.end(), 0);
  const auto best = [&](int g) { return parts.empty() ? 0.0 : score.row(g).maxCoeff(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return best(a) > best(b); });
  std::set<std::string> taken;
  for (const int g : order) {
    std::vector<int> ranked(parts.size());
    std::iota(ranked.begin(), ranked.end(), 0);
    std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) { return score(g, a) > score(g, b); });
    const auto fullName = [&](int k, const std::string& part) {
      const FaceSide side = regions[static_cast<size_t>(k)].side;
      return side == FaceSide::none ? part : part + "_" + sideWord(side);
    };
    const auto free = [&](const std::string& part) {
      for (const int k : groups[static_cast<size_t>(g)])
        if (taken.count(fullName(k, part))) return false;
      return true;
    };
    std::string part;
    if (G == 1 || (G == 2 && groups[0].size() == 1 && groups[1].size() == 1 && regions.size() == 2 &&
                   regions[0].side != FaceSide::none && regions[1].side != FaceSide::none))
      part = "face";
    for (size_t j = 0; part.empty() && j < ranked.size(); ++j)
      if (score(g, ranked[j]) > 0 && free(parts[static_cast<size_t>(ranked[j])]))
        part = parts[static_cast<size_t>(ranked[j])];
    const std::string base = ranked.empty() ? "region" : parts[static_cast<size_t>(ranked[0])];
    for (int n = 2; part.empty() || !free(part); ++n)
      part = base + "_" + std::to_string(n);
    for (const int k : groups[static_cast<size_t>(g)]) {
      SuggestedRegion& region = regions[static_cast<size_t>(k)];
      region.name = fullName(k, part);
      taken.insert(region.name);
    }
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
  const Surface surface = paintableSurface(rig, sampling);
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
  const auto meanV = [&](const std::vector<int>& label, int c) {
    double sum = 0;
    int count = 0;
    for (const int v : surface.ids)
      if (label[static_cast<size_t>(v)] == c) {
        sum += sampling.uv(v, 1);
        ++count;
      }
    return count ? sum / count : 0.0;
  };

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
    std::vector<int> label = clusterMembers(half, folded, half_moved, clusters, options, surface, V, status);
    if (!status) return status;
    int middle = -1;
    if (K % 2 == 1) {
      double width = 0.0;
      for (const int v : half)
        width = std::max(width, out.mirror.side(V.row(v).cast<double>().transpose()));
      double best = -1.0;
      for (int c = 0; c < clusters; ++c) {
        int near = 0, count = 0;
        for (const int v : half)
          if (label[static_cast<size_t>(v)] == c) {
            ++count;
            near += out.mirror.side(V.row(v).cast<double>().transpose()) < kMiddleBand * width;
          }
        const double share = count ? double(near) / count : 0.0;
        if (share > best) {
          best = share;
          middle = c;
        }
      }
    }
    // the other side copies its partner's cluster
    const std::vector<int> other_partner = mirrorPartners(V, out.mirror, other, half);
    std::vector<int> mirrored(static_cast<size_t>(V.rows()), -1);
    for (size_t j = 0; j < other.size(); ++j)
      mirrored[static_cast<size_t>(other[j])] = label[static_cast<size_t>(other_partner[j])];
    // regions: clusters top to bottom, each a left/right pair (the middle one whole)
    std::vector<int> order(static_cast<size_t>(clusters));
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> height(static_cast<size_t>(clusters));
    for (int c = 0; c < clusters; ++c)
      height[static_cast<size_t>(c)] = meanV(label, c);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return height[size_t(a)] > height[size_t(b)]; });
    std::vector<int> positive_region(static_cast<size_t>(clusters)), negative_region(static_cast<size_t>(clusters));
    for (const int c : order) {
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
    std::vector<int> label = clusterMembers(surface.ids, scaled, moved, K, options, surface, V, status);
    if (!status) return status;
    std::vector<int> order(static_cast<size_t>(K));
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> height(static_cast<size_t>(K));
    for (int c = 0; c < K; ++c)
      height[static_cast<size_t>(c)] = meanV(label, c);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return height[size_t(a)] > height[size_t(b)]; });
    std::vector<int> index(static_cast<size_t>(K));
    for (const int c : order) {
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
  nameRegions(raw, surface.ids, region, rig, groups, out.regions);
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
