#include "engine/project/take_lookup.h"

#include <algorithm>
#include <system_error>

namespace engine {
namespace fs = std::filesystem;
namespace {

bool isFile(const fs::path& path) {
  std::error_code error;
  return !path.empty() && fs::exists(path, error) && !fs::is_directory(path, error);
}

fs::path normalized(const fs::path& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  return (error ? path : absolute).lexically_normal();
}

// The indices of `known` whose file name (or, when none has it, stem) is `name`.
std::vector<int> takesNamed(const std::vector<fs::path>& known, const fs::path& name) {
  std::vector<int> by_file_name, by_stem;
  for (size_t i = 0; i < known.size(); ++i) {
    if (known[i].filename() == name) by_file_name.push_back(static_cast<int>(i));
    if (known[i].stem() == name) by_stem.push_back(static_cast<int>(i));
  }
  return by_file_name.empty() ? by_stem : by_file_name;
}

} // namespace

std::vector<fs::path> projectTakes(const Project& project) {
  std::vector<fs::path> takes = project.takes;
  const auto add = [&](const BasisFrames& frames) {
    if (!frames.from_rig && !frames.take.empty() && std::find(takes.begin(), takes.end(), frames.take) == takes.end())
      takes.push_back(frames.take);
  };
  add(project.basis_neutral);
  for (const auto& pose : project.basis_shapes)
    add(pose.second);
  return takes;
}

Status findTake(const Project& project, const std::vector<fs::path>& known, const std::string& given, TakeScope scope,
                const std::string& option, TakeLookup& found) {
  const fs::path path(given);
  const bool any_file = scope == TakeScope::any_file;
  const auto indexOf = [&](const fs::path& candidate) {
    const auto it = std::find_if(known.begin(), known.end(),
                                 [&](const fs::path& take) { return normalized(take) == normalized(candidate); });
    return it == known.end() ? -1 : static_cast<int>(it - known.begin());
  };
  if (any_file && isFile(path)) {
    found = {path, indexOf(path)};
    return Status::success();
  }
  const fs::path in_project_folder = project.file.parent_path() / path;
  for (const fs::path& candidate : {path, in_project_folder})
    if (const int index = indexOf(candidate); index >= 0) {
      found = {known[static_cast<size_t>(index)], index};
      return Status::success();
    }
  if (any_file && path.is_relative() && isFile(in_project_folder)) {
    found = {in_project_folder, -1};
    return Status::success();
  }
  const bool bare_name = !given.empty() && path.filename() == path;
  const std::vector<int> named = bare_name ? takesNamed(known, path) : std::vector<int>();
  if (named.size() == 1) {
    found = {known[static_cast<size_t>(named.front())], named.front()};
    return Status::success();
  }
  std::string listed;
  for (const fs::path& take : known)
    listed += (listed.empty() ? "" : ", ") + take.filename().string();
  std::string problem = option + " \"" + given + "\": ";
  if (named.size() > 1)
    problem += "several takes have that name, give its path";
  else
    problem += std::string(any_file ? "no such file, and not" : "not") + " one of the project's takes (" +
               (listed.empty() ? std::string("none") : listed) + ")";
  return Status::failure(project.file.string(), problem);
}

} // namespace engine
