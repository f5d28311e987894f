#pragma once
// Importing a mask set (exportMaskSet()'s folder) into a project.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"

namespace engine {

struct MaskSetImport {
  std::vector<std::filesystem::path> written;  // the PNG files copied beside the project
  int previous_width = 0, previous_height = 0; // the project's masks before the import (0 when it had none)
  int width = 0, height = 0;                   // the imported set's size
};

// Replaces the project's masks with the set in `dir`: checks masks.json (readMaskSetManifest()) and that every PNG
// it names reads as a mask of the declared size, copies the PNGs byte for byte into the project's masks/ folder
// (as <region>.png; a name already taken by another file gets -1, -2, ... so no existing file is ever overwritten,
// and an identical file already there is reused), then rewrites the project with the new "masks" list, atomically
// (writeProject()). The set's size may differ from the project's old masks: the old masks are all replaced, and
// masks live in UV space, so nothing else depends on their resolution (`previous_*` reports the change).
// Colours in masks.json are presentation only; the project does not store them.
// @param[in]  project_file  the project to change
// @param[in]  dir           the mask set's folder
// @param[out] info          optional: what was written
// @return ok, or the first problem naming its file; on failure the project file is unchanged and the PNGs copied by
//         this call are removed.
Status importMaskSet(const std::filesystem::path& project_file, const std::filesystem::path& dir,
                     MaskSetImport* info = nullptr);

} // namespace engine
