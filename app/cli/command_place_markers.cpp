// mocapblend place-markers PROJECT [--landmarks FILE.json] [--out PROJECT2]
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "arguments.h"
#include "command.h"
#include "engine/input_file.h"
#include "engine/marker_placement.h"
#include "engine/obj_mesh_reader.h"
#include "engine/paintable_faces.h"
#include "engine/project.h"
#include "engine/retarget.h"

namespace cli {
namespace {

// Landmarks file: {"F01": 1234, "F07": 5678, ...}, face marker name -> neutral mesh vertex index (0-based).
engine::Status readLandmarks(const std::string& path, const engine::Project& project,
                             std::vector<std::pair<int, int>>& out) {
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
  if (!root.is_object())
    return engine::Status::failure(path, "expected an object of marker name: vertex index");
  for (auto it = root.begin(); it != root.end(); ++it) {
    int marker = -1;
    for (size_t q = 0; q < project.face_markers.size(); ++q)
      if (project.face_markers[q] == it.key()) marker = static_cast<int>(q);
    if (marker < 0) return engine::Status::failure(path, "\"" + it.key() + "\" is not a face marker of the project");
    // an index beyond int (18446744073709551615) is refused as written, not wrapped to -1
    const nlohmann::json& index = it.value();
    if (!index.is_number_integer() ||
        (index.is_number_unsigned() ? index.get<uint64_t>() > uint64_t(INT32_MAX)
                                    : index.get<int64_t>() < 0 || index.get<int64_t>() > INT32_MAX))
      return engine::Status::failure(path, "\"" + it.key() + "\": expected a vertex index (0 to 2147483647), got " +
                                               index.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    out.emplace_back(marker, static_cast<int>(index.get<int64_t>()));
  }
  if (out.size() < 3)
    return engine::Status::failure(path, "needs at least 3 landmarks, got " + std::to_string(out.size()));
  return engine::Status::success();
}

}  // namespace

int runPlaceMarkers(const Words& words) {
  Arguments args;
  if (!args.parse(words, {"--landmarks", "--out"}, {})) return fail("place-markers: " + args.error());
  if (args.help()) {
    std::fputs(
        "usage: mocapblend place-markers PROJECT [--landmarks FILE.json] [--out PROJECT2]\n"
        "\n"
        "Aligns the basis neutral frame's face markers to the neutral mesh (a similarity transform from\n"
        "landmarks, or from the markers' principal axes when none are given, refined by ICP), projects each\n"
        "marker to the closest paintable surface point, and writes that point's UV into the project\n"
        "(PROJECT itself, atomically, unless --out names another file).\n"
        "  --landmarks FILE.json   {\"<face marker>\": <vertex index>, ...}, at least 3 pairs\n",
        stdout);
    return 0;
  }
  if (args.positionals().size() != 1) return fail("place-markers: expected one PROJECT");
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  std::vector<std::pair<int, int>> landmarks;
  if (const auto path = args.value("--landmarks"))
    if (auto s = readLandmarks(*path, project, landmarks); !s) return fail(s);

  engine::Mesh mesh;
  if (auto s = engine::readObjMesh(project.rig.neutral, mesh); !s) return fail(s);
  std::vector<bool> paintable;
  if (auto s = engine::paintableFaces(mesh, project.rig.mask_materials, project.rig.neutral.string(), paintable); !s)
    return fail(s);
  engine::TakeCache cache;
  Eigen::MatrixXd S;
  engine::HeadStabilizer stabilizer;
  if (auto s = engine::buildBasis(project, cache, true, S, stabilizer); !s) return fail(s);
  const Eigen::Matrix3Xd markers = Eigen::Map<const Eigen::Matrix3Xd>(S.data(), 3, S.rows() / 3);

  engine::MarkerPlacement placement;
  if (auto s = engine::placeMarkers(mesh, paintable, markers, landmarks, placement); !s)
    return fail(project.file.string() + ": " + s.message);
  for (size_t q = 0; q < project.face_markers.size(); ++q)
    project.marker_uv[project.face_markers[q]] = placement.uv[q];
  const std::string out = args.value("--out").value_or(project.file.string());
  if (auto s = engine::writeProject(out, project); !s) return fail(s);
  std::printf("placed %zu markers (%s start, %d ICP iterations): scale %.6g, RMS distance to the surface %.4g\n",
              project.face_markers.size(), placement.used_landmarks ? "landmark" : "automatic", placement.iterations,
              placement.transform.scale, placement.rms);
  return 0;
}

}  // namespace cli
