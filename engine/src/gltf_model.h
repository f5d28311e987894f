#pragma once
// The tinygltf model behind writeGltf(): built in memory, then serialized as .glb or .gltf + .bin.
#include "engine/export/gltf_tinygltf.h"
#include "engine/export/gltf_writer.h"

namespace engine {

// Builds the glTF document that writeGltf() documents, with all binary data in buffer 0 (no uri yet).
// @param[in]  rig, weights     as writeGltf() takes them, already validated (matching regions and shapes, >= 1 frame,
//                              rate > 0, finite values, at least one triangle)
// @param[in]  metres_per_unit  > 0
// @param[out] model            the document
// @param[out] info             counts (all but `bytes`)
void gltfModel(const RegionRig& rig, const TakeWeights& weights, double metres_per_unit, tinygltf::Model& model,
               GltfExportInfo& info);

} // namespace engine
