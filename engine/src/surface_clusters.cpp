#include "surface_clusters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "nearest_point_grid.h"

namespace engine::detail {
namespace {

constexpr int kRestarts = 4;
constexpr int kMaxIterations = 100;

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

} // namespace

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

std::vector<int> clusterMembers(const std::vector<int>& members, const Eigen::MatrixXf& profile,
                                const std::vector<uint8_t>& moved, int clusters, double compactness,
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
  const float position_weight = static_cast<float>(compactness) / std::max(radius, 1e-12f);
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

} // namespace engine::detail
