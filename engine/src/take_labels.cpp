#include "take_labels.h"

#include <unordered_set>

namespace engine::detail {

LabelFixes fixLabels(std::vector<std::string>& labels) {
  LabelFixes fixes;
  std::unordered_set<std::string> seen;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].empty()) {
      labels[i] = "uname*" + std::to_string(i + 1);
      ++fixes.unnamed;
    }
    if (seen.insert(labels[i]).second) continue;
    const std::string base = labels[i];
    for (int k = 2;; ++k) {
      labels[i] = base + "_" + std::to_string(k);
      if (seen.insert(labels[i]).second) break;
    }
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
