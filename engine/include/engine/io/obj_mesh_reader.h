#pragma once
// Reading a Wavefront OBJ into an engine::Mesh (positions, UVs and usemtl materials), via tinyobjloader.
#include <filesystem>

#include "engine/core/status.h"
#include "engine/project/mesh.h"

namespace engine {

// Reads a polygon mesh with a UV layout from an OBJ file and triangulates it.
//
// Polygons with n > 3 corners are split into the fan (0, j, j+1), j = 1..n-2, in file order, so a quad gives two
// triangles. Position and UV indices stay separate (a UV seam gives one position several UVs). The `usemtl` name in
// force for each face is kept: `out.materials` lists the names in order of first use and `out.face_material[f]`
// indexes it (-1 for faces before any `usemtl`). The MTL file itself is not read. Normals (`vn`) are ignored; see
// vertexNormals().
//
// @param[in]  path  OBJ file; every face corner must reference a position and a UV (`f v/vt ...` or `f v/vt/vn ...`);
//                   negative (relative) indices are resolved as the OBJ format says
// @param[out] out   V #V by 3, UV #UV by 2, F and FUV #triangles by 3, face_material #triangles, materials;
//                   left empty on failure
// @return ok, or a failure naming `path` and what is wrong: missing or unreadable file, no vertices or faces (not an
//         OBJ file), a face with fewer than 3 corners, a face corner without a UV (naming the face number and its
//         line), an index out of range (naming the face, the corner and the value).
Status readObjMesh(const std::filesystem::path& path, Mesh& out);

} // namespace engine
