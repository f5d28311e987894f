#include "engine/io/obj_mesh_writer.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/io/atomic_file.h"

namespace engine {
namespace {

bool hasSpace(const std::string& name) {
  for (char c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') return true;
  return false;
}

// Checks everything that could make the file unreadable or wrong before a byte is written.
std::string validate(const Mesh& mesh, const Mesh::RowsX3f& V, const std::string& mtllib) {
  char buffer[256];
  if (V.rows() != mesh.V.rows()) {
    std::snprintf(buffer, sizeof buffer, "positions have %ld rows but the mesh has %ld vertices",
                  static_cast<long>(V.rows()), static_cast<long>(mesh.V.rows()));
    return buffer;
  }
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(V(v, k))) {
        std::snprintf(buffer, sizeof buffer, "vertex %ld has a non-finite coordinate %d: %g", static_cast<long>(v), k,
                      static_cast<double>(V(v, k)));
        return buffer;
      }
  for (Eigen::Index t = 0; t < mesh.UV.rows(); ++t)
    for (int k = 0; k < 2; ++k)
      if (!std::isfinite(mesh.UV(t, k))) {
        std::snprintf(buffer, sizeof buffer, "UV %ld has a non-finite coordinate %d: %g", static_cast<long>(t), k,
                      static_cast<double>(mesh.UV(t, k)));
        return buffer;
      }
  if (mesh.FUV.rows() != mesh.F.rows()) {
    std::snprintf(buffer, sizeof buffer, "F has %ld rows but FUV has %ld", static_cast<long>(mesh.F.rows()),
                  static_cast<long>(mesh.FUV.rows()));
    return buffer;
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= mesh.V.rows()) {
        std::snprintf(buffer, sizeof buffer, "face %ld corner %d has position index %d, not in [0, %ld)",
                      static_cast<long>(f), c, mesh.F(f, c), static_cast<long>(mesh.V.rows()));
        return buffer;
      }
      if (mesh.FUV(f, c) < 0 || mesh.FUV(f, c) >= mesh.UV.rows()) {
        std::snprintf(buffer, sizeof buffer, "face %ld corner %d has UV index %d, not in [0, %ld)",
                      static_cast<long>(f), c, mesh.FUV(f, c), static_cast<long>(mesh.UV.rows()));
        return buffer;
      }
    }
  if (!mesh.face_material.empty() && static_cast<Eigen::Index>(mesh.face_material.size()) != mesh.F.rows()) {
    std::snprintf(buffer, sizeof buffer, "face_material has %zu entries but the mesh has %ld faces",
                  mesh.face_material.size(), static_cast<long>(mesh.F.rows()));
    return buffer;
  }
  for (size_t m = 0; m < mesh.materials.size(); ++m)
    if (mesh.materials[m].empty() || hasSpace(mesh.materials[m]))
      return "material " + std::to_string(m) + " has an empty name or white space in it: '" + mesh.materials[m] + "'";
  bool named = false;
  for (size_t f = 0; f < mesh.face_material.size(); ++f) {
    const int m = mesh.face_material[f];
    if (m >= static_cast<int>(mesh.materials.size()) || m < -1)
      return "face " + std::to_string(f) + " has material index " + std::to_string(m) + ", not in [-1, " +
             std::to_string(mesh.materials.size()) + ")";
    if (m < 0 && named)
      return "face " + std::to_string(f) + " has no material but follows faces with one (OBJ cannot express that)";
    named = named || m >= 0;
  }
  if (hasSpace(mtllib)) return "the mtllib name has white space in it: '" + mtllib + "'";
  return "";
}

} // namespace

Status writeObjMesh(const std::filesystem::path& path, const Mesh& mesh, const Mesh::RowsX3f* positions,
                    const std::string& mtllib) {
  const Mesh::RowsX3f& V = positions ? *positions : mesh.V;
  if (std::string problem = validate(mesh, V, mtllib); !problem.empty()) return Status::failure(path.string(), problem);
  return writeFileAtomically(path, [&](std::ostream& out) -> std::string {
    // Format into one buffer per block of lines: far faster than formatted stream output.
    std::string text;
    char line[160];
    auto flush = [&]() {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    };
    std::snprintf(line, sizeof line, "# mocapblend: %ld vertices, %ld texture coordinates, %ld triangles\n",
                  static_cast<long>(V.rows()), static_cast<long>(mesh.UV.rows()), static_cast<long>(mesh.F.rows()));
    text += line;
    if (!mtllib.empty()) text += "mtllib " + mtllib + "\n";
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", static_cast<double>(V(v, 0)), static_cast<double>(V(v, 1)),
                    static_cast<double>(V(v, 2)));
      text += line;
      if (text.size() > (1u << 20)) flush();
    }
    for (Eigen::Index t = 0; t < mesh.UV.rows(); ++t) {
      std::snprintf(line, sizeof line, "vt %.9g %.9g\n", static_cast<double>(mesh.UV(t, 0)),
                    static_cast<double>(mesh.UV(t, 1)));
      text += line;
      if (text.size() > (1u << 20)) flush();
    }
    int current = -1;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      const int m = mesh.face_material.empty() ? -1 : mesh.face_material[f];
      if (m != current && m >= 0) text += "usemtl " + mesh.materials[m] + "\n";
      current = m;
      std::snprintf(line, sizeof line, "f %d/%d %d/%d %d/%d\n", mesh.F(f, 0) + 1, mesh.FUV(f, 0) + 1, mesh.F(f, 1) + 1,
                    mesh.FUV(f, 1) + 1, mesh.F(f, 2) + 1, mesh.FUV(f, 2) + 1);
      text += line;
      if (text.size() > (1u << 20)) flush();
    }
    flush();
    return std::string();
  });
}

} // namespace engine
