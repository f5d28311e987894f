#pragma once
// Writing an engine::Mesh as a Wavefront OBJ (positions, UVs, triangles, usemtl runs).
#include <filesystem>
#include <string>

#include "engine/core/status.h"
#include "engine/project/mesh.h"

namespace engine {

// Writes a triangle mesh with its UV layout as an OBJ file, atomically (writeFileAtomically()).
//
// The file holds `v x y z` per position, `vt u v` per UV, and `f a/ta b/tb c/tc` per triangle (1-based, corner by
// corner with F and FUV), with a `usemtl <name>` line wherever face_material changes. Numbers are printed with
// %.9g, enough digits for every float to read back bit for bit. No normals are written. readObjMesh() of the
// result gives back V, UV, F, FUV and the material runs exactly.
//
// @param[in] path       destination; its folder must exist
// @param[in] mesh       V #V by 3, UV #UV by 2, F and FUV #F by 3, face_material #F (or empty: no materials),
//                       materials (names without white space)
// @param[in] positions  optional #V by 3 positions written instead of mesh.V (a blendshape with the mesh's
//                       topology); nullptr writes mesh.V
// @param[in] mtllib     optional MTL file name written as `mtllib <mtllib>` (empty: no mtllib line)
// @return ok, or a failure naming `path` and the problem: positions with the wrong row count, a non-finite
//         coordinate (naming the vertex and the value), an index out of range (naming the face, the corner and the
//         value), a bad material index or name, a face without material after faces with one (OBJ cannot say
//         that), or a write error; on failure the old file is untouched.
Status writeObjMesh(const std::filesystem::path& path, const Mesh& mesh, const Mesh::RowsX3f* positions = nullptr,
                    const std::string& mtllib = "");

} // namespace engine
