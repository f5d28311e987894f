#pragma once
// Private: the OBJ parser behind readObjMesh(), with the options loadRig() needs for its shape meshes.
#include <filesystem>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"

namespace engine::detail {

struct ObjParseOptions {
  // Fail on a face corner without a UV. Shape meshes skip this: their FUV is compared with the neutral's instead,
  // and a corner without a UV (index -1) then shows up as a face that differs.
  bool require_uvs = true;
};

struct ObjParseExtras {
  std::vector<int> triangle_face; // #triangles: the 0-based OBJ face (`f` statement) each triangle came from
  int vertex_count = -1;          // `v` lines read; set even when the parse fails on a bad face (-1: not parsed)
};

// Parses `path` into `out` (see readObjMesh for the conventions). A corner without a UV gets FUV = -1 when
// `options.require_uvs` is false.
Status parseObjMesh(const std::filesystem::path& path, const ObjParseOptions& options, Mesh& out,
                    ObjParseExtras* extras);

// 1-based line number of the 0-based `face`-th `f` statement of `path`, or 0 when it cannot be found.
// Only used to build error messages, so it rescans the file.
int objFaceLine(const std::filesystem::path& path, int face);

} // namespace engine::detail
