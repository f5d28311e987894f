#pragma once
// glTF 2.0 export of a localized rig with one solved take: the neutral mesh, one morph target per region and shape,
// and one animation of the morph weights. Blender, three.js, Unreal and every glTF viewer play it back as
//
//   position(v) = neutral(v) + sum_k sum_i w_k(i) * r_k(v) * delta_i(v)
//
// which is LocalizedBlend's formula: the region weights r_k(v) are baked into the targets, so any plain morph-target
// player reproduces the localized blend exactly (up to float rounding).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/take_weights.h"

namespace engine {

struct GltfExportOptions {
  // Rig units to metres, glTF's unit. Positions and deltas are converted in the data (the node keeps scale 1, so a
  // Blender import has its true size without an object scale). 0.01: the sample and the ICT rig are in centimetres.
  double metres_per_unit = 0.01;
};

// What writeGltf() wrote.
struct GltfExportInfo {
  int vertices = 0; // glTF vertices: one per distinct (position, UV) pair of the face corners
  int triangles = 0;
  int targets = 0;          // morph targets written: #regions * #shapes minus the all-zero ones
  int zero_targets = 0;     // region/shape pairs skipped because r_k(v) * delta_i(v) is zero at every vertex
  int unsolved_targets = 0; // region/shape pairs skipped because the region did not solve the shape (influence)
  int sparse_targets = 0;   // of `targets`, stored as sparse accessors (they move under a third of the vertices)
  int dense_targets = 0;    // of `targets`, stored densely
  int frames = 0;           // animation keys (one per take frame)
  std::uintmax_t bytes = 0; // bytes written: the .glb, or the .gltf plus its .bin
  std::vector<std::string> target_names; // `targets` names "<shape>.<region>", in target order
};

// Writes the rig and the take's weights as glTF 2.0, in the format of the extension of `path`:
// - ".glb": one binary file;
// - ".gltf": JSON, with its buffer in "<stem>.bin" beside it (as Blender's "glTF Separate" writes it).
//
// The file holds one scene with one node and its mesh: positions (metres), area-weighted normals, TEXCOORD_0 (glTF's
// v points down: v_gltf = 1 - v) and triangles. Positions with several UVs are split (gltfVertexSplit()). For each
// region k and shape i, the morph target "<shape>.<region>" has POSITION deltas r_k(v) * delta_i(v) (metres); targets
// that are zero everywhere are left out, targets that move fewer than a third of the vertices are sparse accessors.
// Targets have no NORMAL deltas (the players keep the neutral's normals). mesh.extras.targetNames names the targets.
// One animation (named after the take) keys the node's "weights" at every take frame, t = frame / rate seconds,
// LINEAR; the weight of target "<shape>.<region>" is w_k(i). asset.extras records the project, take, rate, first
// frame, solve mode, regions and metres_per_unit.
//
// Every file is written atomically: on failure the previous .glb (or .gltf) is untouched and nothing partial is left.
// @param[in] path     the .glb or .gltf file; its folder must exist
// @param[in] rig      the rig and r_k(v) (loadRegionRig() with the weights' solve mode)
// @param[in] weights  the solved take: same regions and shapes (names and order) as `rig`, >= 1 frame, rate > 0
// @param[in] options  units
// @param[out] info    what was written (optional)
// @return ok, or a Status naming the file: an unsupported extension, a rig without triangles or shapes, weights
//         that do not match the rig (counts or names), no frames, a bad rate, a non-finite weight or position, every
//         target zero (nothing to animate), or a write that failed (unwritable folder, disk full).
Status writeGltf(const std::filesystem::path& path, const RegionRig& rig, const TakeWeights& weights,
                 const GltfExportOptions& options = {}, GltfExportInfo* info = nullptr);

} // namespace engine
