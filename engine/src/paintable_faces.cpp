#include "engine/project/paintable_faces.h"

namespace engine {

Status paintableFaces(const Mesh& mesh, const std::vector<std::string>& materials, const std::string& file,
                      std::vector<bool>& out) {
  out.assign(static_cast<size_t>(mesh.faceCount()), materials.empty());
  for (const std::string& name : materials) {
    int index = -1;
    for (size_t m = 0; m < mesh.materials.size(); ++m)
      if (mesh.materials[m] == name) index = static_cast<int>(m);
    if (index < 0) {
      std::string known;
      for (const auto& m : mesh.materials)
        known += (known.empty() ? "" : ", ") + m;
      return Status::failure(file, "mask material \"" + name + "\" is not used by the mesh (it has: " +
                                       (known.empty() ? "no materials" : known) + ")");
    }
    for (size_t t = 0; t < out.size(); ++t)
      if (mesh.face_material[t] == index) out[t] = true;
  }
  return Status::success();
}

} // namespace engine
