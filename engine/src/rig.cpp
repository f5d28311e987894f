#include "engine/project/rig.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <set>
#include <thread>

#include "engine/project/paintable_faces.h"
#include "obj_mesh_parse.h"

namespace engine {
namespace {

std::string faceText(const Mesh& mesh, Eigen::Index t) {
  std::string text;
  for (int c = 0; c < 3; ++c) {
    if (c > 0) text += ' ';
    text += std::to_string(mesh.F(t, c) + 1) + "/" + (mesh.FUV(t, c) >= 0 ? std::to_string(mesh.FUV(t, c) + 1) : "-");
  }
  return text;
}

// Checks that `shape` has the neutral's vertex count, F and FUV. Message names what differs first.
Status compareTopology(const std::string& file, const Mesh& neutral, const Mesh& shape,
                       const detail::ObjParseExtras& extras) {
  if (shape.vertexCount() != neutral.vertexCount())
    return Status::failure(file, "has " + std::to_string(shape.vertexCount()) + " vertices, the neutral has " +
                                     std::to_string(neutral.vertexCount()));
  if (shape.faceCount() != neutral.faceCount())
    return Status::failure(file, "has " + std::to_string(shape.faceCount()) + " triangles, the neutral has " +
                                     std::to_string(neutral.faceCount()));
  for (Eigen::Index t = 0; t < shape.F.rows(); ++t) {
    if (shape.F.row(t) != neutral.F.row(t) || shape.FUV.row(t) != neutral.FUV.row(t)) {
      const int face = extras.triangle_face[static_cast<size_t>(t)];
      const int line = detail::objFaceLine(file, face);
      return Status::failure(file, "face " + std::to_string(face + 1) + " (triangle " + std::to_string(t) +
                                       (line > 0 ? ", line " + std::to_string(line) : std::string()) +
                                       ") differs from the neutral's: v/vt " + faceText(shape, t) + " vs " +
                                       faceText(neutral, t));
    }
  }
  return Status::success();
}

} // namespace

Status loadRig(const RigDescription& description, Rig& rig) {
  rig = Rig{};
  // Check the description itself before reading 60 MB of OBJ.
  std::set<std::string> names;
  for (size_t i = 0; i < description.shapes.size(); ++i) {
    const RigShapeSource& shape = description.shapes[i];
    if (shape.name.empty()) return Status::failure("", "shape " + std::to_string(i) + " has an empty name");
    if (!names.insert(shape.name).second)
      return Status::failure("", "shape " + std::to_string(i) + " is named '" + shape.name +
                                     "', like an earlier shape; shape names must be unique");
    if (shape.meshes.empty())
      return Status::failure("", "shape " + std::to_string(i) + " '" + shape.name + "' lists no mesh files");
  }

  Rig result;
  if (Status s = detail::parseObjMesh(description.neutral, {}, result.neutral, nullptr); !s) return s;
  const Mesh& neutral = result.neutral;

  // Paintable faces from the mask materials.
  result.mask_materials = description.mask_materials;
  if (Status s =
          paintableFaces(neutral, description.mask_materials, description.neutral.string(), result.paintable_faces);
      !s)
    return s;

  // Every distinct shape file once, in order of first mention (so the first error reported is deterministic).
  std::vector<std::filesystem::path> files;
  std::map<std::filesystem::path, size_t> file_index;
  for (const RigShapeSource& shape : description.shapes)
    for (const auto& path : shape.meshes)
      if (file_index.emplace(path, files.size()).second) files.push_back(path);

  // Read the shape files in parallel; each worker keeps only the positions once the topology matches.
  std::vector<Mesh::RowsX3f> positions(files.size());
  std::vector<Status> statuses(files.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    detail::ObjParseOptions options;
    options.require_uvs = false; // the FUV comparison with the neutral covers the UVs
    for (size_t i = next++; i < files.size(); i = next++) {
      Mesh mesh;
      detail::ObjParseExtras extras;
      statuses[i] = detail::parseObjMesh(files[i], options, mesh, &extras);
      // A dropped vertex usually also breaks a face index; the vertex count is the cause worth naming first.
      if (!statuses[i] && extras.vertex_count >= 0 && extras.vertex_count != neutral.vertexCount())
        statuses[i].message = "has " + std::to_string(extras.vertex_count) + " vertices, the neutral has " +
                              std::to_string(neutral.vertexCount()) + "; and " + statuses[i].message;
      if (statuses[i]) statuses[i] = compareTopology(files[i].string(), neutral, mesh, extras);
      if (statuses[i]) positions[i] = std::move(mesh.V);
    }
  };
  const size_t thread_count = std::min<size_t>(files.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (size_t t = 1; t < thread_count; ++t)
    threads.emplace_back(worker);
  worker();
  for (std::thread& thread : threads)
    thread.join();
  for (const Status& status : statuses)
    if (!status) return status;

  // Deltas: the sum of each listed mesh's offset from the neutral.
  for (const RigShapeSource& source : description.shapes) {
    RigShape shape;
    shape.name = source.name;
    shape.delta = Mesh::RowsX3f::Zero(neutral.vertexCount(), 3);
    for (const auto& path : source.meshes)
      shape.delta += positions[file_index.at(path)] - neutral.V;
    result.shapes.push_back(std::move(shape));
  }
  rig = std::move(result);
  return Status::success();
}

} // namespace engine
