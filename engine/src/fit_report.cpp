#include "engine/solve/fit_report.h"

#include <cmath>
#include <cstdio>

namespace engine {

std::string fitReport(const RetargetSummary& summary, const std::vector<std::string>& region_names) {
  char number[32];
  std::snprintf(number, sizeof number, "%.3f", summary.mean_fit_rms);
  std::string text = std::string("fit ") + number + " mm";
  std::string counted, empty;
  int empty_count = 0;
  for (size_t k = 0; k < region_names.size() && k < summary.region_fit_rms.size(); ++k) {
    if (std::isnan(summary.region_fit_rms[k])) {
      if (!empty.empty()) empty += ", ";
      empty += region_names[k];
      ++empty_count;
      continue;
    }
    std::snprintf(number, sizeof number, " %.3f", summary.region_fit_rms[k]);
    if (!counted.empty()) counted += ", ";
    counted += region_names[k];
    counted += number;
  }
  if (region_names.size() > 1 && !counted.empty()) text += " (" + counted;
  if (!empty.empty()) {
    text += counted.empty() || region_names.size() <= 1 ? " (" : "; ";
    text += "not counted: ";
    text += empty;
    text += empty_count == 1 ? ", which weights no marker" : ", which weight no marker";
  }
  if ((region_names.size() > 1 && !counted.empty()) || !empty.empty()) text += ")";
  return text;
}

} // namespace engine
