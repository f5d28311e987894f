#include "region_names.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <set>

namespace engine::detail {
namespace {

const char* sideWord(FaceSide side) {
  return side == FaceSide::left ? "left" : side == FaceSide::right ? "right" : "";
}

} // namespace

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

} // namespace engine::detail
