#include "engine/io/obj_mesh_reader.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>

#include "engine/io/input_file.h"
#include "obj_mesh_parse.h"

namespace engine {
namespace detail {
namespace {

// What the tinyobjloader callbacks collect. The callbacks cannot stop the parse, so the first problem is kept in
// `error` and everything after it is ignored.
struct ObjCollector {
  const ObjParseOptions* options = nullptr;
  std::vector<float> positions; // x0 y0 z0 x1 ...
  std::vector<float> uvs;       // u0 v0 u1 ...
  std::vector<int> corners_v;   // 3 per triangle
  std::vector<int> corners_vt;  // 3 per triangle, -1 = no UV
  std::vector<int> triangle_material;
  std::vector<int> triangle_face;
  std::vector<std::string> materials;
  std::unordered_map<std::string, int> material_index;
  int current_material = -1;
  int face_count = 0; // `f` statements seen
  int error_face = -1;
  std::string error;
  std::vector<int> poly_v, poly_vt; // scratch, reused per face
};

// Resolves a raw OBJ index (1-based, negative = relative to the end, 0 = absent) against `count` elements so far.
// Returns -1 for an absent index and -2 for one out of range.
int resolveIndex(int raw, int count) {
  if (raw == 0) return -1;
  const long long resolved = raw > 0 ? static_cast<long long>(raw) - 1 : static_cast<long long>(count) + raw;
  if (resolved < 0 || resolved >= count) return -2;
  return static_cast<int>(resolved);
}

void onVertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z, tinyobj::real_t) {
  auto& c = *static_cast<ObjCollector*>(user);
  c.positions.insert(c.positions.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
}

void onTexcoord(void* user, tinyobj::real_t u, tinyobj::real_t v, tinyobj::real_t) {
  auto& c = *static_cast<ObjCollector*>(user);
  c.uvs.insert(c.uvs.end(), {static_cast<float>(u), static_cast<float>(v)});
}

void onUseMtl(void* user, const char* name, int) {
  auto& c = *static_cast<ObjCollector*>(user);
  const auto [it, inserted] = c.material_index.emplace(name, static_cast<int>(c.materials.size()));
  if (inserted) c.materials.emplace_back(name);
  c.current_material = it->second;
}

void onFace(void* user, tinyobj::index_t* indices, int count) {
  auto& c = *static_cast<ObjCollector*>(user);
  const int face = c.face_count++;
  if (!c.error.empty()) return;
  auto fail = [&](std::string what) {
    c.error = std::move(what);
    c.error_face = face;
  };
  if (count < 3) {
    fail("face " + std::to_string(face + 1) + " has " + std::to_string(count) + " corners, at least 3 are needed");
    return;
  }
  const int vertex_count = static_cast<int>(c.positions.size() / 3);
  const int uv_count = static_cast<int>(c.uvs.size() / 2);
  c.poly_v.resize(count);
  c.poly_vt.resize(count);
  for (int j = 0; j < count; ++j) {
    const int v = resolveIndex(indices[j].vertex_index, vertex_count);
    const int vt = resolveIndex(indices[j].texcoord_index, uv_count);
    // Built only on failure: this loop runs for every corner of every face.
    auto where = [&] { return "face " + std::to_string(face + 1) + " corner " + std::to_string(j + 1); };
    if (v < 0) {
      fail(where() + " has position index " + std::to_string(indices[j].vertex_index) + ", but " +
           std::to_string(vertex_count) + " positions are defined before it");
      return;
    }
    if (vt == -2) {
      fail(where() + " has UV index " + std::to_string(indices[j].texcoord_index) + ", but " +
           std::to_string(uv_count) + " UVs are defined before it");
      return;
    }
    if (vt == -1 && c.options->require_uvs) {
      fail(where() + " has no UV (expected `v/vt`); the mesh needs a UV layout");
      return;
    }
    c.poly_v[j] = v;
    c.poly_vt[j] = vt;
  }
  // Fan triangulation (0, j, j+1) keeps the winding of the polygon.
  for (int j = 1; j + 1 < count; ++j) {
    c.corners_v.insert(c.corners_v.end(), {c.poly_v[0], c.poly_v[j], c.poly_v[j + 1]});
    c.corners_vt.insert(c.corners_vt.end(), {c.poly_vt[0], c.poly_vt[j], c.poly_vt[j + 1]});
    c.triangle_material.push_back(c.current_material);
    c.triangle_face.push_back(face);
  }
}

} // namespace

int objFaceLine(const std::filesystem::path& path, int face) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int line_number = 0, seen = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || start + 1 >= line.size()) continue;
    if (line[start] == 'f' && (line[start + 1] == ' ' || line[start + 1] == '\t')) {
      if (seen == face) return line_number;
      ++seen;
    }
  }
  return 0;
}

Status parseObjMesh(const std::filesystem::path& path, const ObjParseOptions& options, Mesh& out,
                    ObjParseExtras* extras) {
  out = Mesh{};
  const std::string name = path.string();
  // stat first: a folder or a FIFO is refused without opening it; the size bounds everything allocated below
  // (each vertex, UV and face corner takes at least two bytes of text, so the arrays stay a small multiple of it)
  const InputFile input = inputFile(path);
  if (!input.error.empty()) return Status::failure(name, input.error);
  constexpr uintmax_t kMaxObjBytes = uintmax_t(1) << 30;
  if (input.size > kMaxObjBytes)
    return Status::failure(name, "is " + std::to_string(input.size) + " bytes; an OBJ mesh is at most 1 GiB");
  // Reading the whole file first is faster than letting the parser pull characters from an ifstream.
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::failure(name, "cannot open for reading: " + systemReason());
    text.resize(static_cast<size_t>(input.size));
    if (!text.empty() && !in.read(text.data(), static_cast<std::streamsize>(text.size())))
      return Status::failure(name, "read failed: " + systemReason());
  }
  if (text.find('\0') != std::string::npos) return Status::failure(name, "is a binary file, not an OBJ text file");

  ObjCollector c;
  c.options = &options;
  // The ICT meshes have ~27k vertices and ~29k UVs; reserving by file size avoids most regrowth.
  c.positions.reserve(text.size() / 40 * 3);
  tinyobj::callback_t callbacks;
  callbacks.vertex_cb = onVertex;
  callbacks.texcoord_cb = onTexcoord;
  callbacks.index_cb = onFace;
  callbacks.usemtl_cb = onUseMtl;
  std::istringstream stream(std::move(text));
  std::string warn, err;
  if (!tinyobj::LoadObjWithCallback(stream, callbacks, &c, nullptr, &warn, &err))
    return Status::failure(name, "tinyobjloader failed: " + err);

  if (extras) extras->vertex_count = static_cast<int>(c.positions.size() / 3);
  if (!c.error.empty()) {
    const int line = objFaceLine(path, c.error_face);
    return Status::failure(name, c.error + (line > 0 ? " (line " + std::to_string(line) + ")" : ""));
  }
  if (c.positions.empty()) return Status::failure(name, "has no vertices (`v` lines): not an OBJ mesh");
  for (size_t i = 0; i < c.positions.size(); ++i)
    if (!std::isfinite(c.positions[i]))
      return Status::failure(name, "vertex " + std::to_string(i / 3 + 1) + " has a non-finite coordinate (" +
                                       std::to_string(c.positions[i]) + ")");
  for (size_t i = 0; i < c.uvs.size(); ++i)
    if (!std::isfinite(c.uvs[i]))
      return Status::failure(name, "UV " + std::to_string(i / 2 + 1) + " has a non-finite coordinate (" +
                                       std::to_string(c.uvs[i]) + ")");
  if (c.corners_v.empty()) return Status::failure(name, "has no faces (`f` lines): not an OBJ mesh");

  const Eigen::Index nv = static_cast<Eigen::Index>(c.positions.size() / 3);
  const Eigen::Index nuv = static_cast<Eigen::Index>(c.uvs.size() / 2);
  const Eigen::Index nf = static_cast<Eigen::Index>(c.corners_v.size() / 3);
  out.V = Eigen::Map<const Mesh::RowsX3f>(c.positions.data(), nv, 3);
  out.UV = Eigen::Map<const Mesh::RowsX2f>(c.uvs.data(), nuv, 2);
  out.F = Eigen::Map<const Mesh::RowsX3i>(c.corners_v.data(), nf, 3);
  out.FUV = Eigen::Map<const Mesh::RowsX3i>(c.corners_vt.data(), nf, 3);
  out.face_material = std::move(c.triangle_material);
  out.materials = std::move(c.materials);
  if (extras) extras->triangle_face = std::move(c.triangle_face);
  return Status::success();
}

} // namespace detail

Status readObjMesh(const std::filesystem::path& path, Mesh& out) {
  return detail::parseObjMesh(path, detail::ObjParseOptions{}, out, nullptr);
}

} // namespace engine
