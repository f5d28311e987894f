#pragma once
// Rig: a neutral mesh plus blendshape deltas, loaded from OBJ files that all share the neutral's topology.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"

namespace engine {

// One blendshape as described by the user: its name and the OBJ meshes it is made of.
struct RigShapeSource {
  std::string name;                          // unique, non-empty
  std::vector<std::filesystem::path> meshes; // >= 1 absolute meshes; the shape's delta is the sum of theirs
};

// What loadRig() reads.
struct RigDescription {
  std::filesystem::path neutral;           // the rest mesh; must have UVs on every face corner
  std::vector<RigShapeSource> shapes;      // in the order the rig will list them
  std::vector<std::string> mask_materials; // usemtl names of the paintable UV layout; empty = every face
};

// One blendshape of a loaded rig.
struct RigShape {
  std::string name;
  Mesh::RowsX3f delta; // #V by 3: shape position minus neutral position, same units as the neutral
};

struct Rig {
  Mesh neutral;
  std::vector<RigShape> shapes;
  std::vector<std::string> mask_materials; // as described (empty = every face is paintable)
  // #F (triangles of `neutral`): true where the triangle carries the paintable UV layout (its material is one of
  // `mask_materials`, or every triangle when that list is empty).
  std::vector<bool> paintable_faces;

  int vertexCount() const { return neutral.vertexCount(); }
  int shapeCount() const { return static_cast<int>(shapes.size()); }
  // Index of the shape called `name` in `shapes`, or -1.
  int shapeIndex(const std::string& name) const {
    for (size_t i = 0; i < shapes.size(); ++i)
      if (shapes[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

// Loads a rig: reads the neutral and every shape mesh, checks that they share the neutral's topology and builds the
// shape deltas.
//
// delta_i = sum over the meshes M of shape i of (V_M - V_neutral). With one mesh this is the usual shape - neutral;
// with two (say eyeBlink_L.obj and eyeBlink_R.obj) it builds a symmetric shape from a left/right-split rig.
//
// The neutral is read with readObjMesh() (UVs required). Shape meshes are read in parallel threads; a mesh listed by
// several shapes is read once. A shape mesh must have the neutral's vertex count and exactly the neutral's F and FUV
// (which also proves it has the same UVs indices, so its UVs are not checked again).
//
// @param[in]  description  files and options, see RigDescription
// @param[out] rig          the loaded rig; left empty on failure
// @return ok, or the first problem, naming the file: anything readObjMesh() reports; "has 26718 vertices, the neutral
//         has 26719"; "has N triangles, the neutral has M"; "face 12 (triangle 20) differs from the neutral's: ...";
//         an empty or duplicate shape name; a shape without meshes; a mask material that the neutral does not use.
Status loadRig(const RigDescription& description, Rig& rig);

} // namespace engine
