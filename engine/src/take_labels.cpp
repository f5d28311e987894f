#include "take_labels.h"

#include <unordered_map>
#include <unordered_set>

namespace engine::detail {

LabelFixes fixLabels(std::vector<std::string>& labels) {
  LabelFixes fixes;
  std::unordered_set<std::string> seen;
  // The next suffix to try per repeated label: 20,000 copies of one label take linear time, not quadratic.
  std::unordered_map<std::string, int> next_suffix;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].empty()) {
      labels[i] = "uname*" + std::to_string(i + 1);
      ++fixes.unnamed;
    }
    if (seen.insert(labels[i]).second) continue;
    const std::string base = labels[i];
    int& k = next_suffix.try_emplace(base, 2).first->second;
    for (;; ++k) {
      labels[i] = base + "_" + std::to_string(k);
      if (seen.insert(labels[i]).second) break;
    }
    ++k;
    ++fixes.renamed;
  }
  return fixes;
}

std::string describeLabelFixes(const LabelFixes& fixes) {
  std::string text;
  if (fixes.unnamed > 0) text += std::to_string(fixes.unnamed) + " empty or missing label(s) named uname*<index>";
  if (fixes.renamed > 0) {
    if (!text.empty()) text += "; ";
    text += std::to_string(fixes.renamed) + " repeated label(s) renamed <label>_2, <label>_3, ...";
  }
  return text;
}

} // namespace engine::detail
