#pragma once
// Private: marker label clean-up shared by the take readers.
#include <string>
#include <vector>

namespace engine::detail {

struct LabelFixes {
  int unnamed = 0; // empty labels named "uname*<index+1>" (BTK's convention, index 0-based)
  int renamed = 0; // repeats of an earlier label renamed "<label>_2", "<label>_3", ...
};

// Names empty labels and makes repeated labels unique, in file order, so that every marker can be found by label.
LabelFixes fixLabels(std::vector<std::string>& labels);

// The sentence describing `fixes` for a reader's warnings, or "" when nothing was changed.
std::string describeLabelFixes(const LabelFixes& fixes);

} // namespace engine::detail
