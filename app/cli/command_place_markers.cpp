// mocapblend place-markers PROJECT [--landmarks FILE.json] [--out PROJECT2]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "command.h"
#include "command_spec.h"
#include "engine/io/input_file.h"
#include "engine/io/obj_mesh_reader.h"
#include "engine/project/paintable_faces.h"
#include "engine/project/project.h"
#include "engine/project/project_marker_placement.h"

namespace cli {
namespace {

// Landmarks file: {"F01": 1234, "F07": 5678, ...}, marker name -> neutral mesh vertex index (0-based). A face marker
// becomes its index, a head marker (a landmarks file may be made for all of a capture's markers) #face markers + its
// index in the project's head markers; `head_names` lists those.
engine::Status readLandmarks(const std::string& path, const engine::Project& project,
                             std::vector<std::pair<int, int>>& out, std::vector<std::string>& head_names) {
  if (const engine::InputFile input = engine::inputFile(path); !input.error.empty())
    return engine::Status::failure(path, input.error);
  std::ifstream in(path);
  if (!in) return engine::Status::failure(path, "cannot open for reading: " + engine::systemReason());
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return engine::Status::failure(path, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) return engine::Status::failure(path, "expected an object of marker name: vertex index");
  const auto index = [](const std::vector<std::string>& names, const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  };
  for (auto it = root.begin(); it != root.end(); ++it) {
    int marker = index(project.face_markers, it.key());
    if (const int head = index(project.head_markers, it.key()); marker < 0 && head >= 0) {
      marker = static_cast<int>(project.face_markers.size()) + head;
      head_names.push_back(it.key());
    }
    if (marker < 0)
      return engine::Status::failure(path, "\"" + it.key() + "\" is not a face or head marker of the project");
    // an index beyond int (18446744073709551615) is refused as written, not wrapped to -1
    const nlohmann::json& vertex = it.value();
    if (!vertex.is_number_integer() ||
        (vertex.is_number_unsigned() ? vertex.get<uint64_t>() > uint64_t(INT32_MAX)
                                     : vertex.get<int64_t>() < 0 || vertex.get<int64_t>() > INT32_MAX))
      return engine::Status::failure(path, "\"" + it.key() + "\": expected a vertex index (0 to 2147483647), got " +
                                               vertex.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    out.emplace_back(marker, static_cast<int>(vertex.get<int64_t>()));
  }
  if (out.size() < 3)
    return engine::Status::failure(path, "needs at least 3 landmarks, got " + std::to_string(out.size()));
  return engine::Status::success();
}

int runPlaceMarkers(const Arguments& args) {
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  std::vector<std::pair<int, int>> landmarks;
  std::vector<std::string> head_landmarks;
  if (const auto path = args.value("--landmarks"))
    if (auto s = readLandmarks(*path, project, landmarks, head_landmarks); !s) return fail(s);

  engine::Mesh mesh;
  if (auto s = engine::readObjMesh(project.rig.neutral, mesh); !s) return fail(s);
  std::vector<bool> paintable;
  if (auto s = engine::paintableFaces(mesh, project.rig.mask_materials, project.rig.neutral.string(), paintable); !s)
    return fail(s);
  engine::MarkerPlacement placement;
  if (auto s = engine::placeProjectMarkers(project, mesh, paintable, landmarks, placement); !s) return fail(s);
  if (!head_landmarks.empty()) {
    std::string names;
    for (const auto& name : head_landmarks)
      names += (names.empty() ? "" : ", ") + name;
    std::printf("note: head markers among the landmarks (%s) help the start only; ICP and the UVs use the face "
                "markers\n",
                names.c_str());
  }
  // the same edit as the studio's Place markers (ProjectSession::applyMarkerPlacement), on the project alone
  if (auto s = engine::applyMarkerPlacement(project, project.face_markers, placement); !s) return fail(s);
  const std::string out = args.value("--out").value_or(project.file.string());
  if (auto s = engine::writeProject(out, project); !s) return fail(s);
  std::printf("placed %zu markers (%s start, %d ICP iterations): scale %.6g, RMS distance to the surface %.4g\n",
              project.face_markers.size(), placement.used_landmarks ? "landmark" : "automatic", placement.iterations,
              placement.transform.scale, placement.rms);
  return 0;
}

} // namespace

const CommandSpec kPlaceMarkers{
    .name = "place-markers",
    .synopsis = "place-markers PROJECT",
    .summary = "project marker positions onto the mesh and write their UVs",
    .usage = "usage: mocapblend place-markers PROJECT [--landmarks FILE.json] [--out PROJECT2]",
    .help = R"(Aligns the basis neutral frame's face markers to the neutral mesh (a similarity transform from
landmarks, or from the markers' principal axes when none are given, refined by ICP), projects each
marker to the closest paintable surface point, and writes that point's UV into the project
(PROJECT itself, atomically, unless --out names another file).
  --landmarks FILE.json   {"<marker>": <vertex index>, ...}, at least 3 pairs; head markers may be
                          named too: they help the similarity start, ICP and the UVs use the face markers
)",
    .positionals = {.label = "one PROJECT"},
    .with_value = {"--landmarks", "--out"},
    .run = runPlaceMarkers,
};

} // namespace cli
