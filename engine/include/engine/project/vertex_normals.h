#pragma once
// Area-weighted vertex normals, for shading in the studio and for glTF export.
#include "engine/project/mesh.h"

namespace engine {

// Per-vertex unit normals, weighted by face area.
//
// n(v) = normalize( sum over triangles t containing v of (p1 - p0) x (p2 - p0) ); the unnormalized cross product is
// twice the triangle's area times its unit normal, so larger faces count more.
//
// @param[in] V  #V by 3 positions (any units)
// @param[in] F  #F by 3 position indices into V, counter-clockwise seen from outside
// @return #V by 3 unit normals; a vertex that is in no triangle of non-zero area gets (0, 0, 1), so that the result
//         is always a valid unit vector (glTF requires it).
// Preconditions: every index in F is in [0, #V).
Mesh::RowsX3f vertexNormals(const Mesh::RowsX3f& V, const Mesh::RowsX3i& F);

} // namespace engine
