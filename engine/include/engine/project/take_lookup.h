#pragma once
// A take the user names, on the command line (`retarget --take`, `batch`'s TAKEs, `suggest-basis --take`) or in the
// studio (`--take`): a path, or the file name or stem of one of the project's takes. One set of rules everywhere, so
// `--take JawMoCap.trc` means the same take to every tool.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/project.h"

namespace engine {

// The takes a project names: its takes, then the takes its basis poses come from (a training take), each once.
// The studio's timeline lists them in this order.
std::vector<std::filesystem::path> projectTakes(const Project& project);

// Whether a named take must be one of the project's takes (the studio's timeline) or may be any take file.
enum class TakeScope { project_takes, any_file };

// Where a named take is.
struct TakeLookup {
  std::filesystem::path path; // the take file: as given when it exists as given, else the project take's path
  int index = -1;             // into `known`, or -1 for a file that is not one of them (TakeScope::any_file)
};

// Finds the take `given` names, in this order:
// 1. with TakeScope::any_file, a file that exists as given (relative to the working folder) is that take;
// 2. a path, absolute or relative to the working folder or the project's folder, of one of `known`;
// 3. with TakeScope::any_file, a file that exists relative to the project's folder;
// 4. a bare name: the one take of `known` with that file name ("JawMoCap.trc"), or else with that stem ("JawMoCap").
// @param[in]  project  the project (its file gives the folder)
// @param[in]  known    the takes a name may mean, usually projectTakes(project)
// @param[in]  given    the user's words; `option` ("--take") names them in errors
// @param[out] found    the take (unchanged on failure)
// @return ok, or a failure naming the project file: several takes have that name (give a path), or no take is
//         named so (the message lists the known takes' file names)
Status findTake(const Project& project, const std::vector<std::filesystem::path>& known, const std::string& given,
                TakeScope scope, const std::string& option, TakeLookup& found);

} // namespace engine
