#pragma once
// Which faces carry the paintable UV layout, from the rig's mask_materials (OBJ usemtl names).
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/project/mesh.h"

namespace engine {

// @param[in]  mesh       the neutral mesh (its materials and face_material)
// @param[in]  materials  usemtl names; empty = every face is paintable
// @param[in]  file       the mesh's file, for the message
// @param[out] out        #F flags
// @return ok, or an error naming the file and the first unknown material (and the materials the mesh has).
Status paintableFaces(const Mesh& mesh, const std::vector<std::string>& materials, const std::string& file,
                      std::vector<bool>& out);

} // namespace engine
